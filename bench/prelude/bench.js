// bench.js — the micro-benchmarks of bench/prelude/micro.cpp, evaluated after the prelude.
//
// Each benchmark is a loop body timed twice: as a scriptal (the source goes through the real
// operator rewrite, decoRewrite, so `a + b` becomes `__op.add(a, b)`; the loop-budget checks the
// rewrite inserts are stripped unless `budget` is set, so that the number is the prelude's cost)
// and as plain JavaScript doing the same work without the prelude (`plain`, or the same source
// not rewritten). Every variant is compiled from its own source text, so no two share a code
// block (JSC keeps type profiles per code block).

// ---- Plain-JS twins: the same work written directly, for the baseline ---------------------------
function P2(x, y) { this.x = x; this.y = y; }
P2.prototype.add = function (b) { return new P2(this.x + b.x, this.y + b.y); };
P2.prototype.mul = function (s) { return new P2(this.x * s, this.y * s); };
function P3(x, y, z) { this.x = x; this.y = y; this.z = z; }
P3.prototype.add = function (b) { return new P3(this.x + b.x, this.y + b.y, this.z + b.z); };
P3.prototype.sub = function (b) { return new P3(this.x - b.x, this.y - b.y, this.z - b.z); };
P3.prototype.mul = function (s) { return new P3(this.x * s, this.y * s, this.z * s); };
P3.prototype.div = function (s) { return new P3(this.x / s, this.y / s, this.z / s); };
P3.prototype.neg = function () { return new P3(-this.x, -this.y, -this.z); };
P3.prototype.eq = function (b) { return this.x === b.x && this.y === b.y && this.z === b.z; };
P3.prototype.dot = function (b) { return this.x * b.x + this.y * b.y + this.z * b.z; };
P3.prototype.length = function () { return Math.sqrt(this.x * this.x + this.y * this.y + this.z * this.z); };

function PF(o) {
  this.rx = o.rx; this.ry = o.ry; this.rz = o.rz;
  this.hx = o.hx; this.hy = o.hy; this.hz = o.hz;
  this.ux = o.ux; this.uy = o.uy; this.uz = o.uz;
  this.px = o.px; this.py = o.py; this.pz = o.pz;
}
var PF_IDENTITY = { rx: 1, ry: 0, rz: 0, hx: 0, hy: 1, hz: 0, ux: 0, uy: 0, uz: 1, px: 0, py: 0, pz: 0 };
PF.prototype.advance = function (d) {
  this.px += this.hx * d; this.py += this.hy * d; this.pz += this.hz * d;
  return this;
};
PF.prototype.rotateDeg = function (deg) {
  var r = deg * (Math.PI / 180), c = Math.cos(r), s = Math.sin(r);
  var rx = this.rx, ry = this.ry, rz = this.rz, hx = this.hx, hy = this.hy, hz = this.hz;
  this.rx = rx * c + hx * s; this.ry = ry * c + hy * s; this.rz = rz * c + hz * s;
  this.hx = hx * c - rx * s; this.hy = hy * c - ry * s; this.hz = hz * c - rz * s;
  return this;
};
PF.prototype.applyToPoint = function (v) {
  return new P2(this.rx * v.x + this.hx * v.y + this.px, this.ry * v.x + this.hy * v.y + this.py);
};

var plainCmd = new Float64Array(65536), plainHead = new Int32Array(2);
function plainLine(ax, ay, az, bx, by, bz) {
  if (!isFinite(ax + ay + az + bx + by + bz)) throw new TypeError("NaN");
  var i = plainHead[0];
  if (i + 7 > 65536) { plainHead[0] = 0; i = 0; }
  plainCmd[i] = 1; plainCmd[i + 1] = ax; plainCmd[i + 2] = ay; plainCmd[i + 3] = az;
  plainCmd[i + 4] = bx; plainCmd[i + 5] = by; plainCmd[i + 6] = bz;
  plainHead[0] = i + 7;
}

// ---- The benchmarks ------------------------------------------------------------------------------
// name, iterations per run, setup, body, result; plain: {setup, body, result} where it differs.
var __benches = [];
function B(name, n, setup, body, result, plain, extra) {
  var b = { name: name, n: n, setup: setup, body: body, result: result, plain: plain || null, id: __benches.length };
  for (var k in extra || {}) b[k] = extra[k];
  __benches.push(b);
}

// Numbers through __op (plain: the same source, not rewritten).
B("num: a = a + i * 2  (2 ops)", 1e7, "var a = 0;", "a = a + i * 2;", "a");
B("num: a = a * 0.5 - i / 3  (3 ops)", 1e7, "var a = 0;", "a = a * 0.5 - i / 3;", "a");
B("num: a += -b  (2 ops)", 1e7, "var a = 0, b = 0;", "b = i; a += -b;", "a");
B("num: if (i % 7 == k) c++  (1 op)", 1e7, "var c = 0, k = 3;", "if (i % 7 == k) c++;", "c");
B("num, top level: a = a + i * 2  (2 ops)", 1e7, "var a = 0;", "a = a + i * 2;", "a", null, { global: true });
B("num, top level: a = a * 0.5 - i / 3  (3 ops)", 1e7, "var a = 0;", "a = a * 0.5 - i / 3;", "a", null, { global: true });
B("num: a = a + i * 2 incl. loop budget", 1e7, "var a = 0;", "a = a + i * 2;", "a", null, { budget: true });

// Vectors.
B("vec3: w = w + v * 2", 5e6, "var v = new Vector3(1, 2, 3), w = new Vector3();", "w = w + v * 2;", "w.x + w.y + w.z",
  { setup: "var v = new P3(1, 2, 3), w = new P3(0, 0, 0);", body: "w = w.add(v.mul(2));" });
B("vec2: w = w + v * 2", 5e6, "var v = new Vector2(1, 2), w = new Vector2();", "w = w + v * 2;", "w.x + w.y",
  { setup: "var v = new P2(1, 2), w = new P2(0, 0);", body: "w = w.add(v.mul(2));" });
B("vec3: w = w - v / 2", 5e6, "var v = new Vector3(1, 2, 3), w = new Vector3();", "w = w - v / 2;", "w.x + w.y + w.z",
  { setup: "var v = new P3(1, 2, 3), w = new P3(0, 0, 0);", body: "w = w.sub(v.div(2));" });
B("vec3: w = 2 * v + w  (__rmul)", 5e6, "var v = new Vector3(1, 2, 3), w = new Vector3();", "w = 2 * v + w;", "w.x + w.y + w.z",
  { setup: "var v = new P3(1, 2, 3), w = new P3(0, 0, 0);", body: "w = v.mul(2).add(w);" });
B("vec3: w = -v", 5e6, "var v = new Vector3(1, 2, 3), w;", "w = -v;", "w.x + w.y + w.z",
  { setup: "var v = new P3(1, 2, 3), w;", body: "w = v.neg();" });
B("vec3: v == w", 5e6, "var v = new Vector3(1, 2, 3), w = new Vector3(1, 2, 3), c = 0;", "if (v == w) c++;", "c",
  { setup: "var v = new P3(1, 2, 3), w = new P3(1, 2, 3), c = 0;", body: "if (v.eq(w)) c++;" });
B("vec3: s += v.dot(w)", 5e6, "var v = new Vector3(1, 2, 3), w = new Vector3(3, 2, 1), s = 0;", "s += v.dot(w);", "s",
  { setup: "var v = new P3(1, 2, 3), w = new P3(3, 2, 1), s = 0;", body: "s += v.dot(w);" });
B("vec3: s += v.length()", 5e6, "var v = new Vector3(1, 2, 3), s = 0;", "s += v.length();", "s",
  { setup: "var v = new P3(1, 2, 3), s = 0;", body: "s += v.length();" });
B("vec3: new Vector3(i, 1, 2)", 5e6, "var v;", "v = new Vector3(i, 1, 2);", "v.x",
  { setup: "var v;", body: "v = new P3(i, 1, 2);" });
B("vec2+vec3 mixed: w = u + w", 5e6, "var u = new Vector2(1, 2), w = new Vector3();", "w = u + w;", "w.x + w.y + w.z",
  { setup: "var u = new P3(1, 2, 0), w = new P3(0, 0, 0);", body: "w = u.add(w);" });

// Frames (plain: PF, a 12-field object with the same methods written directly).
B("Frame2: g = new Frame2(f); g.advance(1); g.rotateDeg(-25)", 5e6,
  "var f = new Frame2(), g;", "g = new Frame2(f); g.advance(1.0); g.rotateDeg(-25);", "g.px + g.hx",
  { setup: "var f = new PF(PF_IDENTITY), g;", body: "g = new PF(f); g.advance(1.0); g.rotateDeg(-25);" });
B("Frame3: g = new Frame3(f); g.advance(1); g.rotateDeg(35)", 5e6,
  "var f = new Frame3(), g;", "g = new Frame3(f); g.advance(1.0); g.rotateDeg(35);", "g.px + g.hx",
  { setup: "var f = new PF(PF_IDENTITY), g;", body: "g = new PF(f); g.advance(1.0); g.rotateDeg(35);" });
B("Frame2: f.rotateDeg(1)  (in place)", 5e6, "var f = new Frame2();", "f.rotateDeg(1);", "f.hx",
  { setup: "var f = new PF(PF_IDENTITY);", body: "f.rotateDeg(1);" });
B("Frame2: f.rotatePitch(1)", 5e6, "var f = new Frame2();", "f.rotatePitch(1);", "f.hx");
B("Frame2: f.translate(1, 2)", 5e6, "var f = new Frame2();", "f.translate(1, 2);", "f.px");
B("Frame2: p = f * v", 5e6, "var f = new Frame2().rotateDeg(30), v = new Vector2(1, 2), p;", "p = f * v;", "p.x",
  { setup: "var f = new PF(PF_IDENTITY).rotateDeg(30), v = new P2(1, 2), p;", body: "p = f.applyToPoint(v);" });
B("Frame2: p = f.position()", 5e6, "var f = new Frame2().advance(2), p;", "p = f.position();", "p.y",
  { setup: "var f = new PF(PF_IDENTITY).advance(2), p;", body: "p = new P2(f.px, f.py);" });
B("Frame2: h = f.heading()", 5e6, "var f = new Frame2().rotateDeg(20), h;", "h = f.heading();", "h.y");
B("Frame3: c = a * b", 5e6, "var a = new Frame3().rotateDeg(30), b = new Frame3().advance(1), c;", "c = a * b;", "c.py");
B("Frame2: f.setSize(2)", 5e6, "var f = new Frame2().rotateDeg(30);", "f.setSize(2);", "f.hx");
B("Frame2: q = f.toLocalCoords(v)", 2e6, "var f = new Frame2().rotateDeg(30).advance(2), v = new Vector2(1, 2), q;", "q = f.toLocalCoords(v);", "q.x");
B("Frame2: f.rotateDeg(1, p)  (about a point)", 2e6, "var f = new Frame2(), p = new Vector2(1, 0);", "f.rotateDeg(1, p);", "f.px");

// RenderAPI (plain: plainLine, the same encoding written directly).
B("RenderAPI.Line()", 5e6, "var r = RenderAPI;", "r.Line();", "__decoCmdHead[0]",
  { setup: "", body: "plainLine(0, 0, 0, 0, 1, 0);", result: "plainHead[0]" });
B("RenderAPI.Line(frame)", 5e6, "var r = RenderAPI, f = new Frame2().rotateDeg(10);", "r.Line(f);", "__decoCmdHead[0]",
  { setup: "var f = new PF(PF_IDENTITY).rotateDeg(10);", body: "plainLine(f.px, f.py, f.pz, f.px + f.hx, f.py + f.hy, f.pz + f.hz);", result: "plainHead[0]" });
B("RenderAPI.Line(v, w)", 5e6, "var r = RenderAPI, v = new Vector2(1, 2), w = new Vector3(3, 4, 5);", "r.Line(v, w);", "__decoCmdHead[0]",
  { setup: "var v = new P2(1, 2), w = new P3(3, 4, 5);", body: "plainLine(v.x, v.y, 0, w.x, w.y, w.z);", result: "plainHead[0]" });
B("RenderAPI.Line(x1, y1, x2, y2)", 5e6, "var r = RenderAPI;", "r.Line(i, 1, 2, 3);", "__decoCmdHead[0]",
  { setup: "", body: "plainLine(i, 1, 0, 2, 3, 0);", result: "plainHead[0]" });
B("RenderAPI.Circle(p, r)", 5e6, "var r = RenderAPI, p = new Vector2(1, 2);", "r.Circle(p, 3);", "__decoCmdHead[0]");
B("RenderAPI.Color(r, g, b)", 5e6, "var r = RenderAPI;", "r.Color(0.5, 0.25, 1);", "__decoCmdHead[0]");
// An environment object (environment.js makes them so) is a RenderAPI of another sink: a
// change of sink costs a marker in the stream.
B("environment: e.Line()", 5e6, "var e = new __decoRenderAPIObject(1);", "e.Line();", "__decoCmdHead[0]",
  { setup: "", body: "plainLine(0, 0, 0, 0, 1, 0);", result: "plainHead[0]" });
B("RenderAPI and environment alternating: r.Line(); e.Line()", 2e6,
  "var r = RenderAPI, e = new __decoRenderAPIObject(1);", "r.Line(); e.Line();", "__decoCmdHead[0]",
  { setup: "", body: "plainLine(0, 0, 0, 0, 1, 0); plainLine(0, 0, 0, 0, 1, 0);", result: "plainHead[0]" });

// The same operations a few calls down, as in a scriptal: the engine's batch loops (engine.js)
// call m.produce(Engine) directly and m.render(api) through a helper, and a scriptal's methods
// call its own helpers (JSC inlines at most four calls deep).
B("vec3 in a helper 1 call down: w = step(w, v)", 5e6, "var v = new Vector3(1, 2, 3), w = new Vector3();", "w = step$(w, v);",
  "w.x + w.y + w.z",
  { pre: "function step$(w, v) { return w.add(v.mul(2)); }", setup: "var v = new P3(1, 2, 3), w = new P3(0, 0, 0);" },
  { pre: "function step$(w, v) { return w + v * 2; }" });
B("vec3 in a helper 2 calls down: w = step(w, v)", 5e6, "var v = new Vector3(1, 2, 3), w = new Vector3();", "w = outer$(w, v);",
  "w.x + w.y + w.z",
  { pre: "function step$(w, v) { return w.add(v.mul(2)); } function outer$(w, v) { return step$(w, v); }",
    setup: "var v = new P3(1, 2, 3), w = new P3(0, 0, 0);" },
  { pre: "function step$(w, v) { return w + v * 2; } function outer$(w, v) { return step$(w, v); }" });
B("produce() in a batch loop: copy, advance, rotateDeg", 5e6, "var m = new Mod$(new Frame2()), g;", "g = m.produce();",
  "g.px + g.hx",
  { pre: "function Mod$(f) { this.f = f; } Mod$.prototype.produce = function () { var g = new PF(this.f); g.advance(1.0); g.rotateDeg(-25); return g; };",
    setup: "var m = new Mod$(new PF(PF_IDENTITY)), g;" },
  { pre: "function Mod$(f) { this.f = f; } Mod$.prototype.produce = function () { var g = new Frame2(this.f); g.advance(1.0); g.rotateDeg(-25); return g; };" });
B("render() in a batch loop: api.Line()", 5e6, "var m = new Mod$(), r = RenderAPI;", "renderOne$(m, r);", "__decoCmdHead[0]",
  { pre: "function Mod$() {} Mod$.prototype.render = function (api) { plainLine(0, 0, 0, 0, 1, 0); };" +
         "function renderOne$(m, api) { return m.render(api); }", result: "plainHead[0]" },
  { pre: "function Mod$() {} Mod$.prototype.render = function (api) { api.Line(); };" +
         "function renderOne$(m, api) { return m.render(api); }" });
B("render() in a batch loop, framed: apply f, api.Line(), pop", 5e6, "var m = new Mod$(new Frame2().rotateDeg(10)), r = RenderAPI;",
  "renderOne$(m, r);", "__decoCmdHead[0]", null,
  { pre: "function Mod$(f) { this.frame = f; } Mod$.prototype.render = function (api) { api.Line(); };" +
         "function renderOne$(m, api) { __decoApplyFrame(m.frame); m.render(api); __decoPopFrame(); }" });

B("__decoApplyFrame(f); __decoPopFrame()", 5e6, "var f = new Frame2().rotateDeg(10);", "__decoApplyFrame(f); __decoPopFrame();", "__decoCmdHead[0]");

// ---- Driver --------------------------------------------------------------------------------------
var __benchSink = 0;
var __benchFn;
var __budgetLine = /if \(--__decoBudget < 0\) __decoRunaway\(\d+\);/g;

// A function (n) -> result running the loop n times. With `global`, the loop is top-level code
// over global variables, as in a scriptal's file body: each call evaluates the program anew.
// `pre` is global code (helper functions) evaluated first, `$` in it and in setup and body
// standing for a suffix of the variant, so that the two variants' helpers do not collide.
function __benchCompile(setup, body, result, rewrite, keepBudget, global, pre, suffix) {
  if (pre) {
    var code = pre.replace(/\$/g, suffix);
    if (rewrite) code = decoRewrite(code, "bench-pre").code.replace(__budgetLine, "");
    (0, eval)(code);
    setup = setup.replace(/\$/g, suffix);
    body = body.replace(/\$/g, suffix);
  }
  var src = global
    ? setup + "\nvar __t0 = __now();\nfor (var i = 0; i < __benchN; i++) { " + body + " }\n" +
      "__benchT = __now() - __t0;\n__benchSink += " + result + ";"
    : "__benchFn = function (n) { " + setup + "\nfor (var i = 0; i < n; i++) { " + body + " }\nreturn " + result + "; };";
  if (rewrite) {
    src = decoRewrite(src, "bench").code;
    if (!keepBudget) src = src.replace(__budgetLine, "");
  }
  if (!global) {
    (0, eval)(src);
    return __benchFn;
  }
  return function (n) {
    __benchN = n;
    (0, eval)(src);
    __benchTimed = __benchT;
    return 0;
  };
}
var __benchN = 0, __benchT = 0, __benchTimed = -1;

function __benchSelect(filter) {
  return __benches.filter(function (b) { return b.name.indexOf(filter) >= 0; });
}

// Benchmarks that write commands drain the buffer every 1024 iterations, as the host does after
// each module's render; without that the buffer fills every few thousand calls, and whether the
// JIT has seen that rare flush before it compiles decides between two quite different codes.
var __drainPrelude = " if ((i & 1023) === 0) __decoCmdHead[0] = 0;";
var __drainPlain = " if ((i & 1023) === 0) plainHead[0] = 0;";

function __benchPrepare(b) {
  if (b.fn) return;
  var drains = /RenderAPI|__deco|render/.test(b.setup + b.body + (b.pre || ""));
  b.fn = __benchCompile(b.setup, b.body + (drains ? __drainPrelude : ""), b.result, true, b.budget, b.global, b.pre, "_s" + b.id);
  var p = b.plain;
  if (p || !/Vector|Frame|RenderAPI|__deco/.test(b.setup + b.body))
    b.plainFn = __benchCompile(p && p.setup !== undefined ? p.setup : b.setup,
                               (p && p.body !== undefined ? p.body : b.body) + (drains ? __drainPlain : ""),
                               p && p.result !== undefined ? p.result : b.result, false, false, b.global,
                               p && p.pre !== undefined ? p.pre : b.pre, "_p" + b.id);
}

// Minimum ns per iteration over `runs` timed calls, after warm-up calls: at least 250 ms of wall
// time and until four calls in a row did not improve on the best (on a loaded machine the
// concurrent JIT may take a while to deliver the top tier), at most 3 s.
function __benchTime(fn, n, runs) {
  var start = Date.now(), calls = 0, stale = 0, warmBest = Infinity;
  while (calls < 3 || (Date.now() - start < 250 || stale < 4) && Date.now() - start < 3000) {
    var w0 = __now();
    __benchSink += fn(n >> 2);
    var w = __benchTimed >= 0 ? __benchTimed : __now() - w0;
    __benchTimed = -1;
    if (w < warmBest * 0.98) { warmBest = w; stale = 0; } else stale++;
    calls++;
  }
  var best = Infinity;
  for (var r = 0; r < runs; r++) {
    __benchTimed = -1;
    var t0 = __now();
    __benchSink += fn(n);
    var t = ((__benchTimed >= 0 ? __benchTimed : __now() - t0)) / n;
    if (t < best) best = t;
  }
  return best;
}

function __benchWarmAll(list) {
  for (var k = 0; k < list.length; k++) {
    var b = list[k];
    __benchPrepare(b);
    __benchSink += b.fn(b.n >> 2);
    if (b.plainFn) __benchSink += b.plainFn(b.n >> 2);
  }
}

function __benchRun(b, runs) {
  __benchPrepare(b);
  var t = __benchTime(b.fn, b.n, runs);
  var p = b.plainFn ? __benchTime(b.plainFn, b.n, runs) : NaN;
  return b.name + "\t" + t.toFixed(2) + "\t" + (p === p ? p.toFixed(2) : "-");
}
