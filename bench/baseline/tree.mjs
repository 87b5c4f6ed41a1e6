#!/usr/bin/env node
// The baseline of bench/growth: the binary tree of the paper's Listing 1 (bench/scriptals/tree.js)
// written in plain JavaScript and run under node, with the same work on the JS side as OpenDeco
// does it:
// - Frame2 as in src/script/js/frame.js (as of commit 8b6d81c; keep it in step): 12 own numbers
//   (right, heading, up, position columns of an affine 4x4 matrix) assigned in the constructor
//   body, the copy constructor with its field check, advance, and rotateDeg as
//   multiplyInto(this, this, rotationInto(scratch, degrees, 0, 0, 1)) (Rodrigues, cos/sin each
//   call).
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
//   bench-check modules=M doubles=D
// with the module count and the doubles written into the command stream in the last step.

"use strict";

const generations = Number(process.argv[2] ?? 16);
if (!Number.isInteger(generations) || generations < 0) {
  console.error("usage: node tree.mjs GENERATIONS");
  process.exit(2);
}

const kCallAgain = 1;
const kDontCallAgain = 0;

// ---- Frame2 (src/script/js/frame.js) ----
const radiansPerDegree = Math.PI / 180;

function isObject(v) {
  return typeof v === "object" && v !== null;
}

function identity(f) {
  f.rx = 1; f.ry = 0; f.rz = 0;
  f.hx = 0; f.hy = 1; f.hz = 0;
  f.ux = 0; f.uy = 0; f.uz = 1;
  f.px = 0; f.py = 0; f.pz = 0;
  return f;
}

// A field test, as frame.js and render_api.js do it.
function isFrame(v) {
  return isObject(v) && typeof v.rx === "number";
}

function multiplyInto(out, a, b) {
  const rx = a.rx * b.rx + a.hx * b.ry + a.ux * b.rz;
  const ry = a.ry * b.rx + a.hy * b.ry + a.uy * b.rz;
  const rz = a.rz * b.rx + a.hz * b.ry + a.uz * b.rz;
  const hx = a.rx * b.hx + a.hx * b.hy + a.ux * b.hz;
  const hy = a.ry * b.hx + a.hy * b.hy + a.uy * b.hz;
  const hz = a.rz * b.hx + a.hz * b.hy + a.uz * b.hz;
  const ux = a.rx * b.ux + a.hx * b.uy + a.ux * b.uz;
  const uy = a.ry * b.ux + a.hy * b.uy + a.uy * b.uz;
  const uz = a.rz * b.ux + a.hz * b.uy + a.uz * b.uz;
  const px = a.rx * b.px + a.hx * b.py + a.ux * b.pz + a.px;
  const py = a.ry * b.px + a.hy * b.py + a.uy * b.pz + a.py;
  const pz = a.rz * b.px + a.hz * b.py + a.uz * b.pz + a.pz;
  out.rx = rx; out.ry = ry; out.rz = rz;
  out.hx = hx; out.hy = hy; out.hz = hz;
  out.ux = ux; out.uy = uy; out.uz = uz;
  out.px = px; out.py = py; out.pz = pz;
  return out;
}

function rotationInto(f, degrees, x, y, z) {
  const l = Math.sqrt(x * x + y * y + z * z);
  if (l > 0) {
    x /= l;
    y /= l;
    z /= l;
  }
  const r = degrees * radiansPerDegree;
  const c = Math.cos(r);
  const s = Math.sin(r);
  const t = 1 - c;
  f.rx = t * x * x + c; f.ry = t * x * y + s * z; f.rz = t * x * z - s * y;
  f.hx = t * x * y - s * z; f.hy = t * y * y + c; f.hz = t * y * z + s * x;
  f.ux = t * x * z + s * y; f.uy = t * y * z - s * x; f.uz = t * z * z + c;
  f.px = 0; f.py = 0; f.pz = 0;
  return f;
}

function turnLocally(f, degrees, x, y, z) {
  return multiplyInto(f, f, rotationInto(scratchA, degrees, x, y, z));
}

const frameMethods = {
  advance(distance) {
    this.px = this.px + this.hx * distance;
    this.py = this.py + this.hy * distance;
    this.pz = this.pz + this.hz * distance;
    return this;
  },
  rotateDeg(degrees, point, axis) {
    if (point === undefined) return turnLocally(this, degrees, 0, 0, 1);
    throw new TypeError("baseline: rotateDeg about a point is not used by the tree");
  },
};
function hidden(value) {
  return { value, writable: true, configurable: true };
}
const shared = Object.create(Object.prototype);
for (const key of Object.keys(frameMethods)) Object.defineProperty(shared, key, hidden(frameMethods[key]));

// Frame2 and Frame3: one constructor body (new F() the identity, new F(frame) a copy) with the
// 12 fields assigned in the body, as frameType() in frame.js builds them.
const identityFrame = Object.freeze(identity({}));
function frameType(name) {
  const Frame = function (frame) {
    const o = frame === undefined || frame === null ? identityFrame : frame;
    if (typeof o.rx !== "number") throw new TypeError(`new ${name}(frame): the argument is not a frame`);
    this.rx = o.rx; this.ry = o.ry; this.rz = o.rz;
    this.hx = o.hx; this.hy = o.hy; this.hz = o.hz;
    this.ux = o.ux; this.uy = o.uy; this.uz = o.uz;
    this.px = o.px; this.py = o.py; this.pz = o.pz;
  };
  Object.defineProperty(Frame, "name", { value: name });
  Frame.prototype = Object.create(shared, { constructor: hidden(Frame) });
  return Frame;
}
const Frame2 = frameType("Frame2");
const Frame3 = frameType("Frame3");
const scratchA = new Frame3();

// ---- RenderAPI command buffer (src/script/js/render_api.js) ----
const OP_LINE = 1, OP_MULT = 7, OP_PUSH = 9, OP_POP = 10;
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
  if (!isFinite(ax + ay + az + bx + by + bz)) bad("Line");
  const i = reserve(7);
  cmd[i] = OP_LINE; cmd[i + 1] = ax; cmd[i + 2] = ay; cmd[i + 3] = az;
  cmd[i + 4] = bx; cmd[i + 5] = by; cmd[i + 6] = bz;
  head = i + 7;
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
function emitFrame(f, method) {
  emitMatrix(f.rx, f.ry, f.rz, f.hx, f.hy, f.hz, f.ux, f.uy, f.uz, f.px, f.py, f.pz, method);
}
function emitSimple(op) {
  const i = reserve(1);
  cmd[i] = op;
  head = i + 1;
}

function RenderAPIObject() {}
RenderAPIObject.prototype.Line = function (a, b, c, d, e, f) {
  const n = arguments.length;
  if (n === 0) return emitLine(0, 0, 0, 0, 1, 0);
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
lines.push(`bench-check modules=${live} doubles=${flushedDoubles}`);
process.stdout.write(lines.join("\n") + "\n");
void kCallAgain;
