#!/usr/bin/env node
// bench/loop/fused.mjs — for `bench/loop/run --ceiling`: writes a copy of
// scriptals/paper/loop-subdivision.js whose four vector formulas are written out per component,
// the same operations in the same order (so the OBJ is byte-identical, and loop_bench checks the
// mesh against the native ones as usual). What the fastest rewrite of vector expressions could
// give: no Vector3 temporaries, no operator calls.
//
//   node bench/loop/fused.mjs SCRIPTAL COPY
//
// Exits 2 if the scriptal no longer has one of the formulas as written here.
import fs from "node:fs";

const [scriptal, copy] = process.argv.slice(2);
if (!scriptal || !copy) {
  process.stderr.write("usage: node bench/loop/fused.mjs SCRIPTAL COPY\n");
  process.exit(2);
}

// Each formula as the scriptal writes it, and per component.
const formulas = [
  [
    "pos = 3/4 * this.pos + 1/8 * (sharp[0].pos + sharp[1].pos);",
    "var P = this.pos, A = sharp[0].pos, B = sharp[1].pos;\n" +
      "    pos = new Vector3(3/4 * P.x + 1/8 * (A.x + B.x), 3/4 * P.y + 1/8 * (A.y + B.y), 3/4 * P.z + 1/8 * (A.z + B.z));",
  ],
  [
    "var w = loopWeight(n), sum = new Vector3(0, 0, 0);\n" +
      "    for (i = 0; i < n; i++) sum += neighbors[i].pos;\n" +
      "    pos = (1 - n * w) * this.pos + w * sum;",
    "var w = loopWeight(n), sx = 0, sy = 0, sz = 0;\n" +
      "    for (i = 0; i < n; i++) { var N = neighbors[i].pos; sx = sx + N.x; sy = sy + N.y; sz = sz + N.z; }\n" +
      "    var k = 1 - n * w, P = this.pos;\n" +
      "    pos = new Vector3(k * P.x + w * sx, k * P.y + w * sy, k * P.z + w * sz);",
  ],
  [
    "vpos = 1/2 * (this.pos + q.pos);",
    "var P = this.pos, Q = q.pos;\n" +
      "      vpos = new Vector3(1/2 * (P.x + Q.x), 1/2 * (P.y + Q.y), 1/2 * (P.z + Q.z));",
  ],
  [
    "vpos = 3/8 * (this.pos + q.pos) + 1/8 * (r.pos + s.pos);",
    "var P = this.pos, Q = q.pos, R = r.pos, S = s.pos;\n" +
      "      vpos = new Vector3(3/8 * (P.x + Q.x) + 1/8 * (R.x + S.x), 3/8 * (P.y + Q.y) + 1/8 * (R.y + S.y),\n" +
      "                         3/8 * (P.z + Q.z) + 1/8 * (R.z + S.z));",
  ],
];

let text = fs.readFileSync(scriptal, "utf8");
for (const [written, perComponent] of formulas) {
  if (text.split(written).length !== 2) {
    process.stderr.write(`fused.mjs: ${scriptal} does not have this formula once: ${written.split("\n")[0]}\n`);
    process.exit(2);
  }
  text = text.replace(written, () => perComponent);
}
fs.writeFileSync(copy, text);
