// The baseline of bench/lsystem/run: the paper's Listing 2 grammar (scriptals/paper/lsystem.js),
//   axiom F A(0);  A(n) -> [ -(25) F A(n+1) ] +(35) F A(n+1)
// on the npm package `lindenmayer` with one object per symbol ({symbol, n} / {symbol, angle}),
// iterated N times (argv[2], default 17). Prints one line per iteration:
//   lindenmayer-pass step=K symbols=S ms=WALL cpu_ms=CPU
import LSystem from "lindenmayer";

const n = Number(process.argv[2] ?? 17);
const lsystem = new LSystem({
  axiom: [{ symbol: "F" }, { symbol: "A", n: 0 }],
  productions: {
    A: ({ part }) => [
      { symbol: "[" }, { symbol: "-", angle: 25 }, { symbol: "F" }, { symbol: "A", n: part.n + 1 }, { symbol: "]" },
      { symbol: "+", angle: 35 }, { symbol: "F" }, { symbol: "A", n: part.n + 1 },
    ],
  },
});
for (let step = 1; step <= n; ++step) {
  const cpu = process.cpuUsage(), t0 = process.hrtime.bigint();
  const symbols = lsystem.iterate(1).length;
  const ms = Number(process.hrtime.bigint() - t0) / 1e6, used = process.cpuUsage(cpu);
  console.log(`lindenmayer-pass step=${step} symbols=${symbols} ms=${ms.toFixed(3)} cpu_ms=${((used.user + used.system) / 1e3).toFixed(3)}`);
}
