#!/usr/bin/env node
// The baseline of bench/growth: the binary tree of the paper's Listing 1 (scriptals/paper/tree-unpruned.js)
// written in plain JavaScript and run under node, with the same work on the JS side as OpenDeco
// does it:
// - Frame2 is OpenDeco's own src/script/js/frame.js, loaded into a node:vm context.
// - The module list as src/engine/engine.cpp keeps it: entries in list order; modules added
//   during a pass wait in `appended` and join the end of the list when the pass ends; a produce
//   pass calls each module whose produce is enabled and that was not born in this step; its
//   return value (kDontCallAgain here) turns produce off; every pass ends with a rebuild of the
//   order.
// - A render pass every step, calling each module's render the way src/script/js/engine.js's
//   __decoRender does (frame check, pushMatrix + multMatrix(frame), render, popMatrix, the
//   call-again check of the result); RenderAPI.Line() writes its command into a Float64Array
//   command buffer of 65536 doubles exactly as src/script/js/render_api.js does (opcode and
//   operands, the finite check, reserve/flush). A flush only counts the doubles and resets the
//   buffer: there is no C++ consumer here, which is the point of the comparison.
//
// Usage: node tree.mjs GENERATIONS
// Prints one line per step, the same fields as bench/scriptals/timing.js:
//   bench-pass step=K produce_ms=P render_ms=R
// (fractional milliseconds, from performance.now()), and a final line
//   bench-check modules=M doubles=D rss_kb=R
// with the module count, the doubles written into the command stream in the last step, and the
// resident memory after it.

"use strict";

import fs from "node:fs";
import vm from "node:vm";

const generations = Number(process.argv[2] ?? 16);
if (!Number.isInteger(generations) || generations < 0) {
  console.error("usage: node tree.mjs GENERATIONS");
  process.exit(2);
}

const kCallAgain = 1;
const kDontCallAgain = 0;

// ---- Frame2: OpenDeco's own src/script/js/frame.js, loaded into node ----
// The same source deco runs, so both sides do the same frame arithmetic.
const prelude = vm.createContext({});
for (const file of ["vector.js", "frame.js"])
  vm.runInContext(fs.readFileSync(new URL(`../../src/script/js/${file}`, import.meta.url), "utf8"), prelude);
const { Frame2 } = prelude;

function isObject(v) {
  return typeof v === "object" && v !== null;
}

// A field test, as render_api.js does it.
function isFrame(v) {
  return isObject(v) && typeof v.rx === "number";
}

// ---- RenderAPI command buffer (src/script/js/render_api.js) ----
const OP_LINE = 1, OP_MULT = 7, OP_PUSH = 9, OP_POP = 10, OP_LINE_2D = 25, OP_MULT_2D = 26;
const cmd = new Float64Array(1 << 16);
const capacity = cmd.length;
let head = 0;
let flushedDoubles = 0;

function flush() {
  flushedDoubles += head;
  head = 0;
}
function reserve(n) {
  if (head + n > capacity) flush();
  return head;
}
function bad(method) {
  throw new TypeError("RenderAPI." + method + ": a coordinate is NaN, infinite or missing");
}
function emitLine(ax, ay, az, bx, by, bz) {
  if (Object.is(az, 0) && Object.is(bz, 0)) return emitLine2D(ax, ay, bx, by);  // both +0: the planar form
  if (!isFinite(ax + ay + az + bx + by + bz)) bad("Line");
  const i = reserve(7);
  cmd[i] = OP_LINE; cmd[i + 1] = ax; cmd[i + 2] = ay; cmd[i + 3] = az;
  cmd[i + 4] = bx; cmd[i + 5] = by; cmd[i + 6] = bz;
  head = i + 7;
}
function emitLine2D(ax, ay, bx, by) {
  if (!isFinite(ax + ay + bx + by)) bad("Line");
  const i = reserve(5);
  cmd[i] = OP_LINE_2D; cmd[i + 1] = ax; cmd[i + 2] = ay; cmd[i + 3] = bx; cmd[i + 4] = by;
  head = i + 5;
}
function emitMatrix(rx, ry, rz, hx, hy, hz, ux, uy, uz, tx, ty, tz, method) {
  if (!isFinite(rx + ry + rz + hx + hy + hz + ux + uy + uz + tx + ty + tz)) bad(method);
  const i = reserve(13);
  cmd[i] = OP_MULT;
  cmd[i + 1] = rx; cmd[i + 2] = ry; cmd[i + 3] = rz;
  cmd[i + 4] = hx; cmd[i + 5] = hy; cmd[i + 6] = hz;
  cmd[i + 7] = ux; cmd[i + 8] = uy; cmd[i + 9] = uz;
  cmd[i + 10] = tx; cmd[i + 11] = ty; cmd[i + 12] = tz;
  head = i + 13;
}
// As render_api.js: a frame whose z parts are the identity's (+0, up (0, 0, 1)) in the planar form.
function emitFrame(f, method) {
  if (f.uz === 1 && Object.is(f.rz, 0) && Object.is(f.hz, 0) && Object.is(f.ux, 0) && Object.is(f.uy, 0) && Object.is(f.pz, 0))
    return emitFrame2D(f.rx, f.ry, f.hx, f.hy, f.px, f.py, method);
  emitMatrix(f.rx, f.ry, f.rz, f.hx, f.hy, f.hz, f.ux, f.uy, f.uz, f.px, f.py, f.pz, method);
}
function emitFrame2D(rx, ry, hx, hy, tx, ty, method) {
  if (!isFinite(rx + ry + hx + hy + tx + ty)) bad(method);
  const i = reserve(7);
  cmd[i] = OP_MULT_2D;
  cmd[i + 1] = rx; cmd[i + 2] = ry; cmd[i + 3] = hx; cmd[i + 4] = hy; cmd[i + 5] = tx; cmd[i + 6] = ty;
  head = i + 7;
}
function emitSimple(op) {
  const i = reserve(1);
  cmd[i] = op;
  head = i + 1;
}

function RenderAPIObject() {}
RenderAPIObject.prototype.Line = function (a, b, c, d, e, f) {
  const n = arguments.length;
  if (n === 0) return emitLine2D(0, 0, 0, 1);
  if (n === 1) {
    if (!isFrame(a)) throw new TypeError("RenderAPI.Line(frame): the argument is not a frame");
    return emitLine(a.px, a.py, a.pz, a.px + a.hx, a.py + a.hy, a.pz + a.hz);
  }
  throw new TypeError("baseline: only Line() and Line(frame) are used by the tree");
};
const RenderAPI = new RenderAPIObject();

// ---- The engine: module list and passes (src/engine/engine.cpp, src/script/js/engine.js) ----
let step = 0;
let order = [];
let appended = [];
let inPass = false;
let live = 0;

function callAgain(r) {
  if (r === undefined || r === 1 || r === true) return true;
  if (r === 0 || r === false) return false;
  throw new Error("a module method returned something other than kCallAgain, kDontCallAgain or nothing");
}

const Engine = {
  addModule(m) {
    if (!isObject(m)) throw new TypeError("Engine.addModule: expected a module object");
    const entry = {
      module: m,
      removed: false,
      hasProduce: typeof m.produce === "function",
      hasRender: typeof m.render === "function",
      callProduce: typeof m.produce === "function",
      callRender: true,
      bornStep: step,
      producedStep: -1,
    };
    ++live;
    (inPass ? appended : order).push(entry);
    return m;
  },
};

function rebuildOrder() {
  const next = [];
  for (const e of order) if (!e.removed) next.push(e);
  for (const e of appended) if (!e.removed) next.push(e);
  appended = [];
  order = next;
}

function producePass() {
  inPass = true;
  for (const e of order) {
    if (e.removed || !e.callProduce || e.bornStep === step || e.producedStep === step) continue;
    e.producedStep = step;
    const r = callAgain(e.module.produce(Engine));
    if (!e.removed) e.callProduce = r;
  }
  inPass = false;
  rebuildOrder();
}

function renderPass() {
  inPass = true;
  for (const e of order) {
    if (e.removed || !e.hasRender) continue;
    if (!(e.callRender || e.producedStep === step)) continue;  // no saved calls to replay here
    const m = e.module;
    const f = m.frame;
    const framed = isFrame(f);
    if (framed) {
      emitSimple(OP_PUSH);
      emitFrame(f, "frame");
    }
    const r = m.render(RenderAPI);
    if (framed) emitSimple(OP_POP);
    e.callRender = callAgain(r);
  }
  flush();
  inPass = false;
  rebuildOrder();
}

// ---- The model: Listing 1 ----
function ModuleLine(frame) {
  this.frame = frame;
}

ModuleLine.prototype.produce = function (engine) {
  // branch 1
  const newframe1 = new Frame2(this.frame);
  newframe1.advance(1.0);
  newframe1.rotateDeg(-25);
  engine.addModule(new ModuleLine(newframe1));

  // branch 2
  const newframe2 = new Frame2(this.frame);
  newframe2.advance(1.0);
  newframe2.rotateDeg(35);
  engine.addModule(new ModuleLine(newframe2));

  return kDontCallAgain;
};

ModuleLine.prototype.render = function (renderapi) {
  renderapi.Line();
};

Engine.addModule(new ModuleLine(new Frame2()));

const lines = [];
for (let k = 1; k <= generations; ++k) {
  ++step;
  const t0 = performance.now();
  producePass();
  const t1 = performance.now();
  flushedDoubles = 0;
  renderPass();
  const t2 = performance.now();
  lines.push(`bench-pass step=${k} produce_ms=${(t1 - t0).toFixed(3)} render_ms=${(t2 - t1).toFixed(3)}`);
}
lines.push(`bench-check modules=${live} doubles=${flushedDoubles} rss_kb=${Math.round(process.memoryUsage().rss / 1024)}`);
process.stdout.write(lines.join("\n") + "\n");
void kCallAgain;
