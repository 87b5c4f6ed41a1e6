// Differential check for performance work on the prelude: runs the same random operations on
// two versions of operators.js, vector.js, frame.js and render_api.js (each loaded into its
// own node:vm context, as tests/script/prelude.test.mjs does) and requires bit-identical
// results — every number compared with Object.is (so -0 and NaN count), the same result
// types and keys, the same thrown error types and messages, the same command stream.
//
//   node bench/prelude/equivalence.mjs BEFORE_DIR [AFTER_DIR] [--cases N] [--seed S]
//
// AFTER_DIR defaults to src/script/js. bench/prelude/run --before does not call this; run it
// by hand after changing the prelude (a git revision can be unpacked with `git show`).
import { readFileSync } from "node:fs";
import vm from "node:vm";

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const v = args[i + 1];
  args.splice(i, 2);
  return v;
};
const cases = Number(option("--cases", 20000));
let seed = Number(option("--seed", 12345)) >>> 0;
if (args.length < 1) {
  console.error("usage: node bench/prelude/equivalence.mjs BEFORE_DIR [AFTER_DIR] [--cases N] [--seed S]");
  process.exit(2);
}
const root = new URL("../../", import.meta.url);
const dirs = [args[0], args[1] ?? new URL("src/script/js", root).pathname];

function load(dir) {
  const context = vm.createContext({});
  vm.runInContext(
    "var __decoCmd = new Float64Array(4096), __decoCmdHead = new Int32Array(2), __decoCmdStrings = [];" +
      "var __native = { flushes: 0, flush() { this.flushes++; __decoCmdHead[0] = 0; __decoCmdHead[1] = 0; }," +
      "  currentFrame() { return [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]; } };" +
      "var kRenderAPIname = 4; var Engine = { __idOf(v) { return 77; } };" +
      "function __decoConstant(v, m) { if (typeof v === 'number') return v; throw new TypeError(m + ': ' + v); }",
    context,
  );
  for (const name of ["operators.js", "vector.js", "frame.js", "render_api.js"])
    vm.runInContext(readFileSync(`${dir}/${name}`, "utf8"), context, { filename: `${dir}/${name}` });
  return context;
}
const ctx = dirs.map(load);

// xorshift32, so a failing case can be replayed with --seed.
function rand() {
  seed ^= seed << 13;
  seed >>>= 0;
  seed ^= seed >>> 17;
  seed ^= seed << 5;
  seed >>>= 0;
  return seed / 4294967296;
}
const pick = (a) => a[Math.floor(rand() * a.length)];

const specials = [0, -0, 1, -1, 0.5, 2, NaN, Infinity, -Infinity, 1e-310, 1e308, 90, 180, -90, 270, 45];
function number() {
  const r = rand();
  if (r < 0.25) return pick(specials);
  if (r < 0.35) return Math.floor(rand() * 720 - 360);
  return (rand() - 0.5) * 20;
}
function comps(n) {
  return Array.from({ length: n }, number);
}

// A recipe is a description of a value that each context builds on its own.
function vectorRecipe() {
  const r = rand();
  if (r < 0.3) return { v: 2, c: comps(2) };
  if (r < 0.75) return { v: 3, c: comps(3) };
  if (r < 0.9) return { v: 4, c: comps(4) };
  return { plain: rand() < 0.5 ? { x: number(), y: number() } : { x: number(), y: number(), z: number() } };
}
function frameOp() {
  const ops = [
    () => ["translate", ...argsXYZ()],
    () => ["advance", number()],
    () => ["rotateDeg", number()],
    () => ["rotateDeg", number(), vectorRecipe()],
    () => ["rotateDeg", number(), vectorRecipe(), vectorRecipe()],
    () => ["rotatePitch", number()],
    () => ["rotateYaw", number()],
    () => ["rotateRoll", number()],
    () => ["rotateTowards", vectorRecipe(), number()],
    () => ["setPosition", ...argsXYZ()],
    () => ["setHeading", ...argsXYZ()],
    () => ["setUp", ...argsXYZ()],
    () => ["setRight", ...argsXYZ()],
    () => ["setSize", ...argsXYZ()],
    () => ["setSize", number()],
    () => ["addToHeading", ...argsXYZ().slice(0, 2)],
    () => ["reset"],
  ];
  return pick(ops)();
}
function argsXYZ() {
  const r = rand();
  if (r < 0.4) return [vectorRecipe()];
  if (r < 0.7) return comps(3);
  return comps(2);
}
function frameRecipe() {
  const ops = [];
  const n = Math.floor(rand() * 6);
  for (let i = 0; i < n; i++) ops.push(frameOp());
  // Sometimes start from 12 arbitrary numbers (signed zeros, infinities, NaN included).
  const raw = rand() < 0.25 ? comps(12) : null;
  return { f: rand() < 0.5 ? 2 : 3, raw, ops };
}
function valueRecipe() {
  const r = rand();
  if (r < 0.25) return number();
  if (r < 0.7) return vectorRecipe();
  if (r < 0.8) return frameRecipe();
  return pick(["abc", "", undefined, null, true, "2", { x: 1 }, [1, 2]]);
}

function build(c, r) {
  if (r === null || typeof r !== "object") return r;
  if (Array.isArray(r)) return vm.runInContext("[]", c).concat(r);
  if (r.v) return new c[`Vector${r.v}`](...r.c);
  if (r.plain) return Object.assign(vm.runInContext("({})", c), r.plain);
  if (r.f) {
    const f = new c[`Frame${r.f}`]();
    if (r.raw) ["rx", "ry", "rz", "hx", "hy", "hz", "ux", "uy", "uz", "px", "py", "pz"].forEach((k, i) => { f[k] = r.raw[i]; });
    for (const op of r.ops) apply(c, f, op);
    return f;
  }
  return Object.assign(vm.runInContext("({})", c), r);
}
function apply(c, f, [name, ...rest]) {
  return f[name](...rest.map((a) => build(c, a)));
}

// Comparable form of a result: numbers keep -0 and NaN apart.
function form(v, seen = new Set()) {
  if (typeof v === "number") return Object.is(v, -0) ? "-0" : Number.isFinite(v) ? v : String(v);
  if (v === null || typeof v !== "object") return typeof v === "string" ? `s:${v}` : v;
  if (seen.has(v)) return "<cycle>";
  seen.add(v);
  const out = { type: v.constructor?.name, keys: {} };
  for (const k of Object.keys(v)) out.keys[k] = form(v[k], seen);
  return out;
}
function run(c, fn) {
  try {
    return { ok: form(fn(c)) };
  } catch (e) {
    return { error: `${e?.constructor?.name}: ${e?.message}` };
  }
}

const vectorOps = ["__add", "__sub", "__mul", "__rmul", "__div", "__eq", "dot", "cross"];
const unaryVectorOps = ["__neg", "length", "lengthSquared", "normalize", "toString"];
const opNames = ["add", "sub", "mul", "div", "eq", "ne"];
const frameQueries = ["position", "heading", "up", "right", "size", "copy", "inverse", "toString"];
const frameCalls = ["applyToPoint", "applyToVector", "toLocalCoords", "__mul", "__eq", "multiply"];
const renderCalls = [
  () => ["Line"],
  () => ["Line", frameRecipe()],
  () => ["Line", vectorRecipe()],
  () => ["Line", pick([frameRecipe(), vectorRecipe()]), pick([frameRecipe(), vectorRecipe()])],
  () => ["Line", ...comps(4)],
  () => ["Line", ...comps(6)],
  () => ["Line", ...comps(3)],
  () => ["Circle"],
  () => ["Circle", number()],
  () => ["Circle", pick([frameRecipe(), vectorRecipe()]), number()],
  () => ["Circle", ...comps(4)],
  () => ["Point", vectorRecipe()],
  () => ["Point", ...comps(3)],
  () => ["Point", ...comps(2)],
  () => ["Polygon", [vectorRecipe(), vectorRecipe(), frameRecipe()]],
  () => ["Arc", number(), number()],
  () => ["Bezier", frameRecipe(), frameRecipe()],
  () => ["Bezier", vectorRecipe(), vectorRecipe(), vectorRecipe(), vectorRecipe(), number(), number()],
  () => ["translate", ...argsXYZ()],
  () => ["translateRel", ...argsXYZ()],
  () => ["scale", ...argsXYZ()],
  () => ["scale", number()],
  () => ["rotate", number()],
  () => ["rotate", number(), ...comps(3)],
  () => ["setFrame", frameRecipe()],
  () => ["getFrame"],
  () => ["loadIdentity"],
  () => ["pushMatrix"],
  () => ["popMatrix"],
  () => ["Color", ...comps(3)],
  () => ["Color", vectorRecipe()],
  () => ["Color", pick([0, 1, 2]), ...comps(3), number()],
  () => ["Color", pick([0, 1]), vectorRecipe(), number()],
  () => ["lineWidth", number()],
  () => ["setParameter", pick([1, 2, "x"]), pick([1, true, undefined, {}])],
  () => ["getParameter", pick([4, 5])],
  () => ["instantiate", pick(["a", "b", 1])],
  () => ["endInstantiate"],
  () => ["instanceExists", pick(["a", "b"])],
  () => ["defineInstance", pick(["a", "c"])],
  () => ["drawInstance", pick(["a", "c", "z"])],
  () => ["deleteInstance", pick(["a", "c"])],
];

function renderState(c) {
  const head = c.__decoCmdHead;
  return {
    head: [head[0], head[1]],
    cmd: Array.from(c.__decoCmd.subarray(0, head[0]), (x) => form(x)),
    strings: Array.from(c.__decoCmdStrings.slice(0, head[1])),
    flushes: c.__native.flushes,
  };
}

let failures = 0;
for (let i = 0; i < cases; i++) {
  const caseSeed = seed;
  const kind = rand();
  let job;
  if (kind < 0.2) {
    const [op, a, b] = [pick(vectorOps), vectorRecipe(), valueRecipe()];
    job = { what: `vector ${op}`, a, b, fn: (c) => build(c, a)[op](build(c, b)) };
  } else if (kind < 0.27) {
    const [op, a] = [pick(unaryVectorOps), vectorRecipe()];
    job = { what: `vector ${op}`, a, fn: (c) => { const v = build(c, a); const r = v[op](); return [r, v]; } };
  } else if (kind < 0.3) {
    const cs = comps(Math.floor(rand() * 5));
    const arg = rand() < 0.3 ? [valueRecipe()] : cs;
    const d = pick([2, 3, 4]);
    job = { what: `new Vector${d}`, arg, fn: (c) => new c[`Vector${d}`](...arg.map((x) => build(c, x))) };
  } else if (kind < 0.45) {
    const [op, a, b] = [pick(opNames), valueRecipe(), valueRecipe()];
    job = { what: `__op.${op}`, a, b, fn: (c) => c.__op[op](build(c, a), build(c, b)) };
  } else if (kind < 0.5) {
    const a = valueRecipe();
    job = { what: "__op.neg", a, fn: (c) => c.__op.neg(build(c, a)) };
  } else if (kind < 0.65) {
    const [f, op] = [frameRecipe(), frameOp()];
    job = { what: `frame ${op[0]}`, f, op, fn: (c) => { const g = build(c, f); const r = apply(c, g, op); return [r === g, g]; } };
  } else if (kind < 0.72) {
    const [f, q] = [frameRecipe(), pick(frameQueries)];
    job = { what: `frame ${q}`, f, fn: (c) => { const g = build(c, f); return [g[q](), g]; } };
  } else if (kind < 0.8) {
    const [f, q, b] = [frameRecipe(), pick(frameCalls), pick([vectorRecipe(), frameRecipe(), valueRecipe()])];
    const spread = rand() < 0.3 && b && b.c;
    job = { what: `frame ${q}`, f, b, fn: (c) => { const g = build(c, f); return [spread ? g[q](...b.c) : g[q](build(c, b)), g]; } };
  } else if (kind < 0.83) {
    const [d, src] = [pick([2, 3]), pick([undefined, null, frameRecipe(), vectorRecipe(), 5, "x"])];
    job = { what: `new Frame${d}(...)`, src, fn: (c) => new c[`Frame${d}`](build(c, src)) };
  } else {
    const calls = Array.from({ length: 1 + Math.floor(rand() * 4) }, () => pick(renderCalls)());
    job = {
      what: `RenderAPI ${calls.map((x) => x[0]).join(",")}`, calls,
      fn: (c) => {
        const results = calls.map(([name, ...rest]) => {
          try {
            return form(c.RenderAPI[name](...rest.map((a) => build(c, a))));
          } catch (e) {
            return `${e?.constructor?.name}: ${e?.message}`;
          }
        });
        return [results, renderState(c)];
      },
    };
  }
  const [a, b] = ctx.map((c) => JSON.stringify(run(c, job.fn)));
  if (a !== b) {
    failures++;
    if (failures <= 10) {
      console.log(`MISMATCH (case ${i}, --seed ${caseSeed}): ${job.what}`);
      console.log("  input:  " + JSON.stringify({ ...job, fn: undefined }, (k, v) => (typeof v === "number" && !Number.isFinite(v) ? String(v) : Object.is(v, -0) ? "-0" : v)));
      console.log("  before: " + a.slice(0, 600));
      console.log("  after:  " + b.slice(0, 600));
    }
  }
}
console.log(failures ? `${failures} of ${cases} cases differ` : `all ${cases} cases identical`);
process.exit(failures ? 1 : 0);
