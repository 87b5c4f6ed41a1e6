// Tests for src/script/js/rewrite.js and src/script/js/operators.js.
// acorn and the two files are evaluated as plain scripts in one vm context, the way
// JavaScriptCore evaluates them in the host.
import test from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import vm from "node:vm";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const ACORN = "/usr/share/nodejs/acorn/dist/acorn.js";
const acornSrc = fs.readFileSync(ACORN, "utf8");
const rewriteSrc = fs.readFileSync(path.join(root, "src/script/js/rewrite.js"), "utf8");
const operatorsSrc = fs.readFileSync(path.join(root, "src/script/js/operators.js"), "utf8");

const PRELUDE = `
var __decoBudget = 1e9;
function __decoRunaway(line) { throw new Error("runaway loop at t.js:" + line); }
function Vec(x, y) { this.x = x; this.y = y; }
Vec.prototype.__add = function (b) { return new Vec(this.x + b.x, this.y + b.y); };
Vec.prototype.__sub = function (b) { return new Vec(this.x - b.x, this.y - b.y); };
Vec.prototype.__mul = function (s) { return new Vec(this.x * s, this.y * s); };
Vec.prototype.__rmul = function (s) { return new Vec(s * this.x, s * this.y); };
Vec.prototype.__div = function (s) { return new Vec(this.x / s, this.y / s); };
Vec.prototype.__neg = function () { return new Vec(-this.x, -this.y); };
Vec.prototype.__eq = function (b) { return b instanceof Vec && b.x === this.x && b.y === this.y; };
Vec.prototype.toString = function () { return "(" + this.x + "," + this.y + ")"; };
var __decoTopLevelReturn = Object.freeze({});  // as src/script/js/errors.js defines it
var __decoThrows = [];  // errors.js's __decoAt remembers the position; here every one is kept
function __decoAt(value, file, line, column) { __decoThrows.push([value, file, line, column]); return value; }
`;

function makeCtx() {
  const ctx = vm.createContext({});
  vm.runInContext(acornSrc, ctx, { filename: "acorn.js" });
  vm.runInContext(rewriteSrc, ctx, { filename: "rewrite.js" });
  vm.runInContext(operatorsSrc, ctx, { filename: "operators.js" });
  vm.runInContext(PRELUDE, ctx, { filename: "prelude.js" });
  return ctx;
}
const ctx = makeCtx();

function rewrite(src, file = "t.js") {
  return ctx.decoRewrite(src, file);
}
// Run code as a function body, so that `return` gives the test its value: the source is
// wrapped in a function before the rewrite (a return at the top level of a file is rewritten
// to a throw, see "top-level return" below), keeping line numbers; the wrapper only adds
// columns on line 1.
const WRAP = "(function(){";
function run(src, file = "t.js") {
  const { code } = rewrite(WRAP + src + "\n})()", file);
  return vm.runInContext(code, ctx, { filename: file });
}
// Run rewritten code as a whole file the way the host does (ScriptRuntime::evaluate): in a
// fresh context, where the sentinel thrown by a top-level return ends the file normally.
// Returns the context, so the test can look at the file's globals.
function runFile(src, file = "top.js") {
  const c = makeCtx();
  const { code } = c.decoRewrite(src, file);
  try {
    vm.runInContext(code, c, { filename: file });
  } catch (e) {
    if (e !== c.__decoTopLevelReturn) throw e;
  }
  return c;
}
// Run the original (unrewritten) code the same way, to compare behaviour.
function runPlain(src, file = "plain.js") {
  return vm.runInContext(WRAP + src + "\n})()", ctx, { filename: file });
}
function same(src) {
  assert.equal(run(src), runPlain(src), src);
}

test("globals: only decoRewrite, decoOriginalPosition, __op are added", () => {
  const c = vm.createContext({});
  vm.runInContext(acornSrc, c);
  const before = new Set(Object.getOwnPropertyNames(c));
  vm.runInContext(rewriteSrc, c);
  vm.runInContext(operatorsSrc, c);
  const added = Object.getOwnPropertyNames(c).filter((k) => !before.has(k)).sort();
  assert.deepEqual(added, ["__op", "decoOriginalPosition", "decoRewrite"]);
});

test("numbers", () => {
  assert.equal(run("var a = 7, b = 2; return a + b * 3 - a / b;"), 7 + 2 * 3 - 7 / 2);
  assert.equal(run("var a = 5; return -a + -1 - -a;"), -5 + -1 - -5);
  assert.equal(run("var a = 1, b = 1; return [a == b, a != b, a === b, 0.1 + 0.2].join();"),
    "true,false,true,0.30000000000000004");
  assert.equal(run("var x = 10; x -= 3; x *= 2; x /= 7; x += 0.5; return x;"), 2.5);
});

test("strings, mixing, objects with valueOf/toString, Dates, arrays", () => {
  same('return "a" + 1;');
  same('var a = "a"; return a + 1 + 2;');
  same('var a = 1; return a + 2 + "b" + a;');
  same('var s = "x"; s += 1; s += null; s += undefined; return s;');
  same('var o = { valueOf: function () { return 41; } }; return o + 1;');
  same('var o = { toString: function () { return "T"; } }; var s = "x"; return s + o;');
  same('var o = { valueOf: function () { return 3; } }; return [o * 2, o - 1, o / 3, -o].join();');
  same('var d = new Date(0); var e = new Date(1000); return [e - d, typeof (d + 1), d == 0].join();');
  same('var a = [1, 2], b = [3]; return a + b;');
  same('var a = [5]; return [a * 2, a - 1, -a, a == 5, a == "5"].join();');
  same('var u; return [u + 1, null + 1, true + 1, u - 1, null * 3].join();');
  same('var s = "+"; return s + "a+b" + "-" + s;');
});

test("BigInt", () => {
  assert.equal(run("var a = 1n, b = 2n; return String(a + b * 3n - b / 2n);"), "6");
  assert.equal(run("var a = 5n; return String(-a);"), "-5");
  assert.equal(run("return String(1n + 2n);"), "3");
  assert.equal(run("var a = 2n; a *= 4n; a -= 1n; return String(a);"), "7");
  assert.throws(() => run("var a = 1n; return a + 1;"), /BigInt|mix/);
});

test("== and != coercion match JavaScript", () => {
  const cases = ["null == undefined", '"1" == 1', '0 == ""', "NaN == NaN", "null == 0",
    "undefined != null", '"a" != "a"', "[] == false", "({}) == '[object Object]'"];
  for (const c of cases) {
    const src = "var n = null, u = undefined, s1 = '1', one = 1, z = 0, e = '';\n" +
      "return [" + c + ", n == u, s1 == one, z == e, n != u, s1 != one].join();";
    same(src);
  }
  const { code } = rewrite("a == b; a != b; a === b; a !== b;");
  assert.match(code, /__op\.eq\(a , b\)/);
  assert.match(code, /__op\.ne\(a , b\)/);
  assert.match(code, /a === b; a !== b;/);
});

test("vector protocol", () => {
  const r = run(`
    var v1 = new Vec(1, 2), v2 = new Vec(3, 5);
    var out = [];
    out.push(String(v1 + v2));
    out.push(String(v2 - v1));
    out.push(String(v1 * 2));
    out.push(String(2 * v1));
    out.push(String(3/8 * v2));
    out.push(String(-v1));
    out.push(v1 == new Vec(1, 2), v1 == v2, v1 != v2, v1 != new Vec(1, 2));
    var v = new Vec(4, 6); v /= 2; out.push(String(v));
    v += v1; out.push(String(v));
    v -= v1; v *= 3; out.push(String(v));
    out.push("v=" + v1);
    return out.join(" ");`);
  assert.equal(r, "(4,7) (2,3) (2,4) (2,4) (1.125,1.875) (-1,-2) true false true false (2,3) (3,5) (6,9) v=(1,2)");
});

test("untouched operators", () => {
  const { code } = rewrite("a % b; a ** b; a & b; a | b; a ^ b; a << b; a < b; a > b; a && b; a || b; a ?? b; +a; ++a; a--; !a; ~a; a %= b; a **= b; a <<= b; a ||= b;");
  assert.equal(code, "a % b; a ** b; a & b; a | b; a ^ b; a << b; a < b; a > b; a && b; a || b; a ?? b; +a; ++a; a--; !a; ~a; a %= b; a **= b; a <<= b; a ||= b;");
  assert.equal(rewrite("x = -1; y = -1.5e3; z = -2n;").code, "x = -1; y = -1.5e3; z = -2n;");
});

test("x += y evaluates each operand once", () => {
  assert.equal(run(`
    var n = 0; function y() { n++; return 5; }
    var x = 1; x += y(); return [x, n].join();`), "6,1");
});

test("member target o.p += 1 with counting getter/setter", () => {
  assert.equal(run(`
    var gets = 0, sets = 0, objs = 0, v = 10;
    var o = { get p() { gets++; return v; }, set p(x) { sets++; v = x; } };
    function obj() { objs++; return o; }
    o.p += 1;
    obj().p *= 2;
    var z = (obj().p -= 2);
    (o).p /= 4;
    return [v, gets, sets, objs, z].join();`), "5,4,4,2,20");
});

test("index target a[i()] *= 2 calls i once", () => {
  assert.equal(run(`
    var calls = 0, a = [1, 2, 3];
    function i() { calls++; return 1; }
    a[i()] *= 2;
    a[i()] += 10;
    var aCalls = 0; function arr() { aCalls++; return a; }
    arr()[i()] -= 1;
    return [a.join("|"), calls, aCalls].join();`), "1|13|3,3,1");
});

test("nested compound a[i()] += (b[j()] -= 1)", () => {
  assert.equal(run(`
    var a = [10, 20], b = [5, 6], ic = 0, jc = 0;
    function i() { ic++; return 1; } function j() { jc++; return 0; }
    var r = a[i()] += (b[j()] -= 1);
    return [a.join("|"), b.join("|"), ic, jc, r].join();`), "10|24,4|6,1,1,24");
});

test("a compound assignment through temporaries after a line without a semicolon (ASI)", () => {
  // Listing 4's Comp: `f[0] = new Face(...)` then `this.pos.x += ...` on the next line. The
  // rewritten statement must not start with "(", or the line before would call its value.
  const code = `
    function Face(n) { this.n = n }
    var o = {pos: {x: 1}}, f = [], k = 1
    f[0] = new Face(1)
    o.pos.x += 2
    f[1] = new Face(2)
    f[k++] -= 1
    return [o.pos.x, f[0].n, f[1], k].join()`;
  assert.equal(run(code), "3,1,NaN,2");
  assert.doesNotMatch(rewrite(code).code, /\)\s*\n\s*\(/);
});

test("value of a compound expression", () => {
  same("var x = 2, y = 3; var z = (x += y); return [x, z].join();");
  same("var o = {p: 1}; var z = (o.p *= 7); return [o.p, z].join();");
  same("var a = [1], k = 0; var z = (a[k] -= 4); return [a[0], z].join();");
  same("var s = 'a'; return (s += 'b') + (s += 'c');");
  same("var x = 1; var f = () => x += 2; return [f(), f(), x].join();");
  same("var x = 0; for (var i = 0; i < 4; i += 1) x += i; return x;");
});

test("compound assignment in strict, class, default params, arrows, getters", () => {
  assert.equal(run(`
    "use strict";
    var calls = 0; function k() { calls++; return "p"; }
    class A {
      f = this[k()] = 1;
      g = (this[k()] += 2);
      static s = 0;
      static { var o = {q: 1}; this.s += 5; ({o}).o[k()] = 0; }
      m(d = (this[k()] *= 10)) { return d; }
      get q() { return this.p; }
    }
    var a = new A();
    var m = a.m();
    var o = {x: 1}, inc = (t) => (t[k()] = 0, o.x += 1);
    inc({});
    return [a.p, a.g, m, A.s, o.x, a.q, calls].join();`), "30,3,30,5,2,30,5");
  // super property compound
  assert.equal(run(`
    class B { constructor() { this._x = 1; } get x() { return this._x; } set x(v) { this._x = v; } }
    class C extends B { bump() { super.x += 4; return super.x; } bumpK(k) { super[k] *= 3; super[String(k)] -= 1; return this._x; } }
    var c = new C(); return [c.bump(), c.bumpK("x")].join();`), "5,14");
});

test("private fields and optional chaining, typeof, delete, in, spread, destructuring", () => {
  same(`class P { #v = 2; inc(n) { this.#v += n; return this.#v * 2; } } return new P().inc(3);`);
  same(`var o = {a: {b: 2}}; var n = null; return [o?.a?.b + 1, n?.x, typeof (o.a.b - 1), delete o.a.b, "a" in o].join();`);
  same(`var a = [1, 2, 3]; function f(x, y, z) { return x + y * z; } return f(...a) + Math.max(...a.map(x => -x));`);
  same(`var {a, b: [c, d = 4 + 1] = [], ...rest} = {a: 1, b: [2], e: 9}; return [a + c, d, rest.e - 1].join();`);
  same(`var x; [x = 1 + 1] = []; var {y = x * 3} = {}; return x + y;`);
  same(`lab: for (var i = 0; i < 3; i++) { for (var j = 0; j < 3; j++) { if (j == 1) continue lab; if (i == 2) break lab; } } return i + j;`);
});

test("template literals: ${} rewritten, raw text not", () => {
  const src = "var a = 1, b = 2; return `a+b=${a + b} - ${a - b} ${`${a * b}`} x*y/z`;";
  const { code } = rewrite(src);
  assert.match(code, /`a\+b=\$\{__op\.add\(a , b\)\} - \$\{__op\.sub\(a , b\)\} \$\{`\$\{__op\.mul\(a , b\)\}`\} x\*y\/z`/);
  same(src);
  same("function tag(s, x) { return s.raw.join('|') + x; } var a = 3; return tag`1+${a - 1}+2`;");
});

test("comments, regex literals and strings untouched", () => {
  const src = [
    "var a = 1, b = 2; // a + b - c",
    "/* x * y / z == w */ var r = /a+b/, s = /-/g, t = 'a+b-c', u = \"x==y\";",
    "var q = a /* + */ + b // - ",
    "  - a;",
    "return [r.test('aab'), 'x-y'.replace(s, '+'), t, u, q].join(' ');",
  ].join("\n");
  const { code } = rewrite(src);
  const lines = code.split("\n");
  assert.ok(lines[0].endsWith("// a + b - c"));
  assert.ok(lines[1].startsWith("/* x * y / z == w */ var r = /a+b/, s = /-/g, t = 'a+b-c', u = \"x==y\";"));
  assert.match(lines[2], /\/\* \+ \*\//);
  assert.match(lines[2], /\/\/ - $/);
  assert.equal(run(src), "true x+y a+b-c x==y 2");
});

test("a throw passes its value through __decoAt with the statement's position", () => {
  const src = "var caught;\ntry {\n  if (1) throw 42, 43\n} catch (e) { caught = e }\n" +
              "try { (function () { throw { code: 7 } })() } catch (e) { caught += e.code }\nreturn caught";
  ctx.__decoThrows = [];
  assert.equal(run(src), 50);  // `throw 42, 43` throws 43: the whole expression, as before
  assert.deepEqual(ctx.__decoThrows.map((t) => [typeof t[0] === "object" ? "object" : t[0], t[1], t[2], t[3]]),
                   [[43, "t.js", 3, 10], ["object", "t.js", 5, 22]]);
});

test("line numbers preserved and mapped back", () => {
  const src = [
    "var a = 1,",                                         // 1
    "    b = a +",                                         // 2
    "        2 * -a;",                                     // 3
    "var o = {p: 1}; o",                                   // 4
    "  .p += a /* multi",                                  // 5
    "  line comment */ - b;",                              // 6
    "function f(x) {",                                     // 7
    "  var t = `${x + 1}",                                 // 8
    "  ${x - 1}`; return t",                               // 9
    "}",                                                   // 10
    "var arr = [1, 2]; arr[f(0).length - 3] -= a + b; var q = a + b * a + b; throw new Error('boom');", // 11
  ].join("\n");
  const { code, map } = rewrite(src);
  const gl = code.split(/\r\n?|\n|\u2028|\u2029/);
  const ol = src.split("\n");
  assert.equal(gl.length, ol.length);
  assert.equal(map.length, ol.length);
  // every original token stays on its line: compare the token sequences per line
  const toks = (s) => {
    const out = [];
    const t = ctx.acorn.tokenizer(s, { ecmaVersion: "latest", locations: true, allowReturnOutsideFunction: true });
    for (const tok of t) out.push(tok.loc.start.line + ":" + s.slice(tok.start, tok.end));
    return out;
  };
  const genToks = new Set(toks(code));
  for (const ot of toks(src)) {
    if (/^\d+:(\+|-|\*|\/|==|!=|\+=|-=|\*=|\/=|\(|\)|\[|\])$/.test(ot)) continue; // replaced punctuation
    assert.ok(genToks.has(ot), "token kept on its line: " + ot);
  }
  // every position of unchanged text maps exactly
  for (let i = 0; i < gl.length; i++) {
    for (const word of ["var", "arr", "throw", "Error", "multi", "function", "return", "'boom'"]) {
      let gi = gl[i].indexOf(word);
      if (gi < 0) continue;
      const pos = ctx.decoOriginalPosition(map, i + 1, gi + 1);
      assert.equal(pos.line, i + 1);
      assert.equal(ol[i].slice(pos.column - 1, pos.column - 1 + word.length), word);
    }
  }
  // the error thrown on line 11: read line/column from the stack and map back
  let err;
  try { vm.runInContext(code, ctx, { filename: "lines.js" }); } catch (e) { err = e; }
  assert.ok(err && /boom/.test(err.message));
  const m = /lines\.js:(\d+):(\d+)/.exec(err.stack);
  assert.ok(m, err.stack);
  assert.equal(Number(m[1]), 11);
  const pos = ctx.decoOriginalPosition(map, Number(m[1]), Number(m[2]));
  assert.equal(pos.line, 11);
  assert.equal(pos.column, ol[10].indexOf("new Error") + 1);
  assert.notEqual(Number(m[2]), pos.column); // the column really shifted
});

test("decoOriginalPosition: columns after and inside inserted text", () => {
  const src = "var a = 1, b = 2;\nvar c = a + b; var d = 3;\nvar e = 4;";
  const { code, map } = rewrite(src);
  const l2 = code.split("\n")[1];
  assert.equal(l2, "var c = __op.add(a , b); var d = 3;");
  assert.equal(map[0], null);
  assert.equal(map[2], null);
  // "var d" after the inserted call
  const gd = l2.indexOf("var d") + 1, od = "var c = a + b; var d = 3;".indexOf("var d") + 1;
  assert.deepEqual({ ...ctx.decoOriginalPosition(map, 2, gd) }, { line: 2, column: od });
  // "b" inside the call maps to the original "b"
  assert.deepEqual({ ...ctx.decoOriginalPosition(map, 2, l2.indexOf("b)") + 1) }, { line: 2, column: 13 });
  // inside "__op.add(" -> start of the original expression "a + b"
  assert.deepEqual({ ...ctx.decoOriginalPosition(map, 2, l2.indexOf("__op") + 4) }, { line: 2, column: 9 });
  // the ")" closing the call -> start of the expression too
  assert.deepEqual({ ...ctx.decoOriginalPosition(map, 2, l2.indexOf(")") + 1) }, { line: 2, column: 9 });
  // identity lines
  assert.deepEqual({ ...ctx.decoOriginalPosition(map, 3, 5) }, { line: 3, column: 5 });
  // multi-line operand: second line of a copied comment keeps its column
  const src2 = "x = a + /* one\n two */ b * c;";
  const r2 = rewrite(src2);
  const l = r2.code.split("\n")[1];
  assert.deepEqual({ ...ctx.decoOriginalPosition(r2.map, 2, l.indexOf("two") + 1) }, { line: 2, column: 2 });
  assert.deepEqual({ ...ctx.decoOriginalPosition(r2.map, 2, l.indexOf("c") + 1) }, { line: 2, column: 13 });
});

test("syntax error message format", () => {
  let err;
  try { rewrite("var a = 1;\nvar b = (2 + ;\n", "scriptals/bad.js"); } catch (e) { err = e; }
  assert.ok(err instanceof vm.runInContext("SyntaxError", ctx));
  assert.equal(err.message, "scriptals/bad.js:2:14: Unexpected token");
  assert.equal(err.decoFile, "scriptals/bad.js");
  assert.equal(err.decoLine, 2);
  assert.equal(err.decoColumn, 14);
  try { rewrite("\n\n  for (", "x.js"); } catch (e) { err = e; }
  assert.match(err.message, /^x\.js:3:8: /);
});

test("runaway budget stops every loop kind and recursion", () => {
  const loops = {
    while: "while (true) {}",
    whileNoBlock: "while (true) x++;",
    doWhile: "do {} while (true);",
    doWhileNoBlock: "do x++; while (true)",
    for: "for (;;) {}",
    forNoBlock: "for (;;) ;",
    forIn: "for (var k in o) { x += o[k]; }",
    forInNoBlock: "for (var k in o) x += o[k];",
    forOf: "var a = [1]; for (var v of a) a.push(v);",
    recursion: "function f() { return f() + 1; } f();",
    arrowRecursion: "var g = () => g() + 1; g();",
    method: "var o = { m() { return this.m(); } }; o.m();",
  };
  for (const [name, body] of Object.entries(loops)) {
    // line 1 builds an object with 5000 keys (for the for-in cases), then sets the budget
    const src = "var x = 0, o = {}; for (var i = 0; i < 5000; i++) o['k' + i] = i; __decoBudget = 1000;\n\n" + body;
    const { code } = rewrite(src);
    vm.runInContext("__decoBudget = 1e9;", ctx);
    assert.throws(() => vm.runInContext(code, ctx, { filename: name + ".js" }),
      (e) => e.message === "runaway loop at t.js:3", name);
  }
  vm.runInContext("__decoBudget = 1e9;", ctx);
  // budget is charged per iteration / call
  vm.runInContext("__decoBudget = 100;", ctx);
  vm.runInContext(rewrite("for (var i = 0; i < 50; i++) {} function f() {} f(); f();").code, ctx);
  assert.equal(vm.runInContext("__decoBudget", ctx), 100 - 50 - 2);
  vm.runInContext("__decoBudget = 1e9;", ctx);
});

test('"use strict" functions keep strictness, sloppy code stays sloppy', () => {
  assert.equal(run(`
    function s(a) { "use strict"; var r = a + 1; return this === undefined && r; }
    function t() { return this !== undefined; }
    function u() { 'use strict'
      return this }
    return [s(1), t(), u()].join();`), "2,true,");
  const { code } = rewrite('function s() { "use strict"; return 1 + x; }');
  assert.match(code, /^function s\(\) \{ "use strict";/);
  // a whole strict program
  assert.throws(() => run('"use strict"\nundeclared = 1 + 1;'), /undeclared/);
  assert.equal(run('"use strict"\nvar a = [1]; var k = 0; a[k++] += 1; return a[0] + k;'), 3);
});

test("expression-bodied arrows", () => {
  same("var f = x => x * 2, g = (a, b = a + 1) => ({s: a + b}), h = async () => 1 + 1; return [f(3), g(1).s, typeof h].join();");
  same("var f = x =>\n  x + 1; return f(1);");
  same("var f = x => (x, x + 1); return f(1);");
  same("var k = 0, a = [1, 2]; var f = () => a[k++] *= 5; f(); f(); return a.join() + k;");
  const { code } = rewrite("var f = x =>\n  x + 1;");
  assert.equal(code.split("\n")[1], "  {if (--__decoBudget < 0) __decoRunaway(1);return __op.add(x , 1)};");
});

test("top-level return and function declarations in blocks (sloppy)", () => {
  same("if (true) { function inner() { return 'in' + 1; } } return inner();");
  same("{ function g() { return 2 * 3; } } return g() + (typeof arguments);");
  same("function a() { return arguments.length + arguments[0]; } return a(5, 6);");
  same("var x = 1; if (x == 1) return 'early'; return 'late';");
  same("var o = {}; with (o) { } return 1;");
});

test("top-level return ends the file; its globals stay globals", () => {
  const c = runFile([
    "var a = 1, v = new Vec(1, 2), w;",
    "if (a == 1) return w = v + v;",
    "a = 2;",
    "function later() { return 'hoisted'; }",
  ].join("\n"));
  assert.equal(c.a, 1);
  assert.equal(c.w.toString(), "(2,4)");   // the argument is evaluated, operators rewritten
  assert.equal(c.later(), "hoisted");
  // the rewrite keeps the statement on its line and leaves everything else alone
  assert.equal(rewrite("return;").code, "throw __decoTopLevelReturn;");
  assert.equal(rewrite("if (x) return f(1)\nvar y;").code, "if (x) throw (f(1), __decoTopLevelReturn)\nvar y;");
  assert.equal(rewrite("if (x) {return}").code, "if (x) {throw __decoTopLevelReturn}");
  assert.equal(rewrite("if (x) y(); else return;").code, "if (x) y(); else throw __decoTopLevelReturn;");
  assert.equal(rewrite("return (\n  1)").code, "throw (\n  (1, __decoTopLevelReturn))");
  assert.equal(rewrite("return(1)").code, "throw((1, __decoTopLevelReturn))");
  // a line break after `return` ends the statement: the next line is not its argument
  assert.equal(runFile("var n = 0;\nreturn\nn = 1;").n, 0);
});

test("top-level return: argument evaluated once, inside blocks, loops, switch, labels", () => {
  assert.equal(runFile("var n = 0; function f() { n++; } return f();").n, 1);
  assert.equal(runFile("for (var i = 0; i < 10; i++) { if (i == 3) return; }").i, 3);
  assert.equal(runFile("var k = 0; while (true) return; k = 1;").k, 0);
  assert.equal(runFile("var s = 0; switch (2) { case 2: s = 2; return; case 3: s = 3; } s = 4;").s, 2);
  assert.equal(runFile("var l = 0; out: { do { l++; return; } while (l < 5); } l = 9;").l, 1);
  assert.equal(runFile("var o = {a: 1}, seen = 0; with (o) { for (var p in o) { seen++; return; } }").seen, 1);
});

test("top-level return: returns inside functions are untouched", () => {
  const src = [
    "function f() { return 1 + 1; }",
    "var g = () => { return 3; }, h = x => x, o = { m() { return 4; }, get p() { return 5; } };",
    "class C { m() { return 6; } static s() { return 7; } }",
    "var r = [f(), g(), h(8), o.m(), o.p, new C().m(), C.s()].join();",
    "return;",
    "r = 'not reached';",
  ].join("\n");
  assert.equal(runFile(src).r, "2,3,8,4,5,6,7");
  assert.doesNotMatch(rewrite(src.split("\n").slice(0, 3).join("\n")).code, /__decoTopLevelReturn/);
});

test("top-level return inside try: catch does not swallow it, finally runs", () => {
  const c = runFile([
    "var log = [];",
    "try { log.push('try'); return; } catch (e) { log.push('caught'); } finally { log.push('finally'); }",
    "log.push('after');",
  ].join("\n"));
  assert.deepEqual([...c.log], ["try", "finally"]);
  assert.deepEqual([...runFile("var log = []; try { return; } catch { log.push('c'); } log.push('a');").log], []);
  assert.deepEqual([...runFile("var log = []; try { try { return; } finally { log.push('f'); } } catch (e) { log.push('c'); }").log], ["f"]);
  // a catch whose block cannot return is left as it was, and still catches
  const plain = "var caught = 0; try { null.x; } catch (e) { caught = 1; }";
  assert.equal(rewrite(plain).code, plain);
  assert.equal(runFile(plain).caught, 1);
  assert.equal(rewrite("try { return; } catch (e) { }").code,
    "try { throw __decoTopLevelReturn; } catch (e) {if (e === __decoTopLevelReturn) throw e; }");
  assert.equal(rewrite("try { return } catch{}").code,
    "try { throw __decoTopLevelReturn } catch (__deco_e){if (__deco_e === __decoTopLevelReturn) throw __deco_e;}");
  // inside a function a try is a plain try
  const inFn = "function f() { try { return 1; } catch (e) { return 2; } }";
  assert.equal(rewrite(inFn).code.replace(/if \(--__decoBudget < 0\) __decoRunaway\(1\);/, ""), inFn);
});

test("hashbang, empty program, comments only", () => {
  assert.equal(rewrite("").code, "");
  assert.equal(rewrite("// only\n").code, "// only\n");
  assert.equal(rewrite("#!/usr/bin/env deco\nvar a = b + c;").code, "#!/usr/bin/env deco\nvar a = __op.add(b , c);");
});

test("CRLF and unicode line separators keep line numbers", () => {
  const src = "var a = 1;\r\nvar b = a + 1;\u2028var c = b * 2;\rreturn c - 1;";
  const { code, map } = rewrite(src);
  assert.equal(code.split(/\r\n?|\n|\u2028|\u2029/).length, 4);
  assert.equal(map.length, 4);
  assert.equal(run(src), 3);
});

test("performance: rewrite acorn.js itself", (t) => {
  const t0 = performance.now();
  const { code, map } = rewrite(acornSrc, "acorn.js");
  const ms = performance.now() - t0;
  t.diagnostic(`rewrite of acorn.js (${acornSrc.length} chars): ${ms.toFixed(1)} ms`);
  console.log(`# rewrite of acorn.js (${acornSrc.length} chars): ${ms.toFixed(1)} ms`);
  assert.equal(code.split(/\r\n?|\n|\u2028|\u2029/).length, acornSrc.split(/\r\n?|\n|\u2028|\u2029/).length);
  assert.equal(map.length, acornSrc.split("\n").length);
  // the rewritten acorn still works, and parses itself like the original
  const c2 = vm.createContext({});
  vm.runInContext(PRELUDE, c2);
  vm.runInContext(operatorsSrc, c2);
  vm.runInContext(code, c2, { filename: "acorn-rewritten.js" });
  const small = "var a = b + c * d; function f(x) { return x -= 1; }";
  assert.equal(JSON.stringify(c2.acorn.parse(small, { ecmaVersion: "latest" })),
    JSON.stringify(ctx.acorn.parse(small, { ecmaVersion: "latest" })));
});
