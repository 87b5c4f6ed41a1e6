// bench/loop/native-calls.js: what a call from a scriptal into deco-core costs, for bench/loop's
// README ("Where the goal stands": a native Topology would be reached by such calls). Times
// 600,000 Engine.getParameter calls (a JS wrapper and one native call each), about as many as
// the Topology calls of the torus's step 2, against the same loop without the call.
//
//   build/deco run bench/loop/native-calls.js --steps 0 -o /tmp/native-calls.svg
var n = 600000, hits = 0, i;
var t0 = Date.now();
for (i = 0; i < n; i++) hits += Engine.getParameter(kApplyFrame) ? 1 : 0;
var t1 = Date.now();
for (i = 0; i < n; i++) hits += (i & 1023) > 5000 ? 1 : 0;
var t2 = Date.now();
Engine.message(n + " native calls: " + (t1 - t0) + " ms (" + ((t1 - t0) * 1000 / n).toFixed(3) + " us each); the loop alone " +
               (t2 - t1) + " ms (" + hits + " hits)");
