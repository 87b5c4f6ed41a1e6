// rewrite.js — load-time operator rewrite for OpenDeco scriptals.
//
// Runs inside JavaScriptCore after acorn (Debian node-acorn, dist/acorn.js) has been evaluated in
// the same global object, so the global `acorn` exists. Plain ES2020 script, no host APIs.
// Defines exactly two globals:
//
//   decoRewrite(source, fileName) -> { code, map }
//     Parses `source` (script mode, top-level return allowed, hashbang allowed) and returns code
//     in which
//       a + b, a - b, a * b, a / b   ->  __op.add(a , b), __op.sub, __op.mul, __op.div
//       a == b, a != b               ->  __op.eq(a , b), __op.ne(a , b)
//       -x  (x not a numeric literal) -> __op.neg(x)
//       x += y                        ->  x = __op.add(x, y)            (same for -= *= /=)
//       o.p += y                      ->  o.p = __op.add(o.p, y)        (o an identifier/this/super)
//       e.p += y                      ->  (__deco_t1 = e, __deco_t1.p = __op.add(__deco_t1.p, y))
//       e[k()] += y                   ->  (__deco_t1 = e, __deco_t2 = k(),
//                                          __deco_t1[__deco_t2] = __op.add(__deco_t1[__deco_t2], y))
//     `o.p` / `o[k]` with o an identifier, `this` or `super` and k an identifier or literal are
//     re-read by name instead of through temporaries (same evaluation order; the only difference
//     is that an identifier key's ToPropertyKey runs for the read and again for the write).
//     Operators whose dispatch could only fall through to plain JS are left alone: + - / with a
//     primitive-valued left operand (literal, template literal, typeof/void/!), * == != with
//     primitive-valued operands on both sides.
//     Every loop body and function body starts with
//       if (--__decoBudget < 0) __decoRunaway(LINE);
//     (LINE = 1-based line of the loop / function in the original source). Non-block loop bodies
//     are wrapped in { }, expression-bodied arrows become `=> { ...; return expr}`.
//     Temporaries `__deco_tN` are declared with one `var` at the top of the enclosing function
//     body (after its directive prologue), static block, or program. Where no var scope exists
//     (parameter default values, class field initializers) a compound assignment that needs
//     temporaries is wrapped in an arrow IIFE `(() => {var __deco_t1; return (...); })()`.
//     A `return` outside every function (shipped scriptals use it to stop evaluating the file)
//       return;          ->  throw __decoTopLevelReturn;
//       return expr;     ->  throw (expr, __decoTopLevelReturn);
//     The host defines the sentinel (errors.js) and treats it as normal completion of the file,
//     so the file's globals stay globals. A top-level `try` whose block holds such a return
//     gets `if (e === __decoTopLevelReturn) throw e;` at the start of its catch block (a
//     parameterless `catch {` gets the parameter `(__deco_e)`), so the catch does not swallow
//     the return; a catch with a destructuring parameter is left alone.
//     `throw X` -> `throw __decoAt((X), "file", LINE, COL)` (the throw statement's position; the
//     host's errors.js defines __decoAt, which returns X unchanged).
//     Every original token stays on its original line; nothing is inserted across lines and no
//     line terminator is added or removed, so line numbers are unchanged (columns shift).
//     On a syntax error throws SyntaxError("file:line:col: message") with decoFile, decoLine,
//     decoColumn (1-based).
//
//   decoOriginalPosition(map, line, column) -> { line, column }
//     Maps a 1-based position in the generated code to the 1-based position in the original.
//
// Map format: an Array with one entry per generated line (index = line - 1).
//   null / undefined    the generated line is byte-identical to the original line of the same
//                       number (identity mapping).
//   [g0, l0, c0, k0, g1, l1, c1, k1, ...]
//                       a flat list of segments sorted by g: segment i starts at 0-based column
//                       g of the generated line and maps to original 1-based line l and 0-based
//                       column c. k = 0: copied original text (offsets inside the segment map
//                       one-to-one); k = 1: inserted text (every column in it maps to (l, c), the
//                       start of the original expression / statement it was generated for).
function decoRewrite(source, fileName) {
  "use strict";
  var src = String(source);
  var n = src.length;
  var ast;
  try {
    ast = acorn.parse(src, {
      ecmaVersion: "latest", sourceType: "script", allowReturnOutsideFunction: true,
      allowHashBang: true, locations: true
    });
  } catch (e) {
    if (e && e.loc && typeof e.loc.line === "number") {
      var line = e.loc.line, col = e.loc.column + 1;
      var msg = String(e.message).replace(/\s*\(\d+:\d+\)$/, "");
      var err = new SyntaxError(fileName + ":" + line + ":" + col + ": " + msg);
      err.decoFile = fileName;
      err.decoLine = line;
      err.decoColumn = col;
      throw err;
    }
    throw e;
  }

  var BIN = Object.create(null);
  BIN["+"] = "add"; BIN["-"] = "sub"; BIN["*"] = "mul"; BIN["/"] = "div";
  BIN["=="] = "eq"; BIN["!="] = "ne";
  var CMP = Object.create(null);
  CMP["+="] = "add"; CMP["-="] = "sub"; CMP["*="] = "mul"; CMP["/="] = "div";
  var TMP = "__deco_t";
  var STOP = "__decoTopLevelReturn";
  var fnDepth = 0;      // number of enclosing functions of the node being walked
  var topReturns = 0;   // top-level returns rewritten so far
  var statementExpression = null;   // the expression of the innermost expression statement
  var OTHER_WS = /[\s\uFEFF]/;

  // ---- output pieces (in source order) -------------------------------------------------------
  var parts = [];   // text of each piece
  var porig = [];   // copy: original start offset; insert: original offset it stands for
  var pins = [];    // 0 = copied source text, 1 = inserted text (never contains a line break)
  var lastCh = -1;    // char code of the last character emitted so far
  var lastEnd = -1;   // original end offset of the last piece if it was a copy, else -1
  function isIdentCh(c) {
    return (c >= 97 && c <= 122) || (c >= 65 && c <= 90) || (c >= 48 && c <= 57) ||
      c === 95 || c === 36 || c === 92 || c > 127;
  }
  // keep two identifier-like tokens that became adjacent (`return"x"==y` -> `return __op.eq(`)
  function sep(c, contiguous) {
    if (!contiguous && isIdentCh(lastCh) && isIdentCh(c)) {
      parts.push(" "); porig.push(parts.length > 1 ? porig[parts.length - 2] : 0); pins.push(1);
    }
  }
  function copy(s, e) {
    if (e > s) {
      sep(src.charCodeAt(s), s === lastEnd);
      parts.push(src.slice(s, e)); porig.push(s); pins.push(0);
      lastCh = src.charCodeAt(e - 1);
      lastEnd = e;
    }
  }
  function ins(t, at) {
    if (t.length > 0) {
      sep(t.charCodeAt(0), false);
      lastCh = t.charCodeAt(t.length - 1);
      lastEnd = -1;
    }
    parts.push(t); porig.push(at); pins.push(1);
    return parts.length - 1;
  }

  // ---- scanning helpers for the gaps between AST nodes ---------------------------------------
  // Gaps hold only whitespace, comments and punctuation, so a character scan is enough.
  function skipTrivia(p) {
    for (;;) {
      var c = src.charCodeAt(p);
      if (c === 32 || c === 9 || c === 10 || c === 13 || c === 11 || c === 12) { p++; continue; }
      if (c === 47) {
        var d = src.charCodeAt(p + 1);
        if (d === 47) {
          p += 2;
          while (p < n) {
            c = src.charCodeAt(p);
            if (c === 10 || c === 13 || c === 0x2028 || c === 0x2029) break;
            p++;
          }
          continue;
        }
        if (d === 42) {
          var q = src.indexOf("*/", p + 2);
          p = q < 0 ? n : q + 2;
          continue;
        }
        return p;
      }
      if (c > 127 && OTHER_WS.test(src.charAt(p))) { p++; continue; }
      return p;
    }
  }
  // next significant character at or after p, skipping trivia and closing parens
  function nextSig(p) {
    for (;;) {
      p = skipTrivia(p);
      if (src.charCodeAt(p) === 41) { p++; continue; }
      return p;
    }
  }
  // emit only the whitespace and comments of [s, e), dropping punctuation
  function emitTrivia(s, e) {
    var p = s;
    while (p < e) {
      var q = skipTrivia(p);
      if (q > e) q = e;
      if (q > p) { copy(p, q); p = q; } else p++;
    }
  }
  function findArrow(p) {
    while (p < n) {
      p = skipTrivia(p);
      if (src.charCodeAt(p) === 61 && src.charCodeAt(p + 1) === 62) return p;
      p++;
    }
    throw new Error("decoRewrite: arrow token not found");
  }
  function hasLineBreak(s, e) {
    for (var i = s; i < e; i++) {
      var c = src.charCodeAt(i);
      if (c === 10 || c === 13 || c === 0x2028 || c === 0x2029) return true;
    }
    return false;
  }

  // ---- temporaries ---------------------------------------------------------------------------
  var scope = null;   // {n, max, ph} of the innermost var scope; null where no var scope exists
  function newScope() { return { n: 0, max: 0, ph: -1 }; }
  function alloc() {
    var i = ++scope.n;
    if (i > scope.max) scope.max = i;
    return TMP + i;
  }
  function fill(sc) {
    if (sc.max > 0 && sc.ph >= 0) {
      var names = [];
      for (var i = 1; i <= sc.max; i++) names.push(TMP + i);
      parts[sc.ph] = "var " + names.join(", ") + ";";
    }
  }
  function budget(line) { return "if (--__decoBudget < 0) __decoRunaway(" + line + ");"; }

  // ---- generic traversal ---------------------------------------------------------------------
  function byPos(a, b) { return a.start - b.start || b.end - a.end; }
  function kids(node) {
    var out = [];
    for (var k in node) {
      if (k === "loc") continue;
      var v = node[k];
      if (v === null || typeof v !== "object") continue;
      if (Array.isArray(v)) {
        for (var j = 0; j < v.length; j++) {
          var x = v[j];
          if (x !== null && typeof x === "object" && typeof x.type === "string") out.push(x);
        }
      } else if (typeof v.type === "string") out.push(v);
    }
    for (var i = 1; i < out.length; i++) {
      var a = out[i - 1], b = out[i];
      if (b.start < a.start || (b.start === a.start && b.end > a.end)) { out.sort(byPos); break; }
    }
    return out;
  }
  // emit [from, node.end) of node, walking the children; hookKid is handled by hookFn
  function emitRange(node, from, hookKid, hookFn) {
    var ks = kids(node), p = from;
    for (var i = 0; i < ks.length; i++) {
      var k = ks[i];
      if (k.start < p) continue;   // shorthand properties share a range with their key
      copy(p, k.start);
      if (k === hookKid) hookFn(k, node); else walk(k);
      p = k.end;
    }
    copy(p, node.end);
  }

  function walk(node) {
    switch (node.type) {
      case "BinaryExpression": {
        var nm = BIN[node.operator];
        if (nm !== undefined && !skipBinary(node, nm)) { binary(node, nm); return; }
        break;
      }
      case "UnaryExpression":
        if (node.operator === "-" && !isNumLit(node.argument)) { neg(node); return; }
        break;
      case "ExpressionStatement":
        statementExpression = node.expression;
        break;
      case "AssignmentExpression": {
        var cm = CMP[node.operator];
        if (cm !== undefined) { compound(node, cm); return; }
        break;
      }
      case "FunctionDeclaration": case "FunctionExpression": case "ArrowFunctionExpression":
        func(node); return;
      case "ForStatement": case "ForInStatement": case "ForOfStatement":
      case "WhileStatement": case "DoWhileStatement":
        emitRange(node, node.start, node.body, loopBody); return;
      case "PropertyDefinition":
        emitRange(node, node.start, node.value, noVarScope); return;
      case "StaticBlock":
        staticBlock(node); return;
      case "ReturnStatement":
        if (fnDepth === 0) { topLevelReturn(node); return; }
        break;
      case "TryStatement":
        if (fnDepth === 0 && node.handler) { topLevelTry(node); return; }
        break;
      case "ThrowStatement":
        throwAt(node); return;
    }
    emitRange(node, node.start, null, null);
  }

  // ---- operators -----------------------------------------------------------------------------
  function isNumLit(a) {
    return a.type === "Literal" && (typeof a.value === "number" || a.bigint !== undefined);
  }
  // expressions whose value is always a primitive, so dispatch could only fall through
  function isPrim(a) {
    if (a.type === "Literal") return a.regex === undefined;
    if (a.type === "TemplateLiteral") return true;
    if (a.type === "UnaryExpression")
      return a.operator === "typeof" || a.operator === "void" || a.operator === "!";
    return false;
  }
  function skipBinary(node, nm) {
    if (nm === "add" || nm === "sub" || nm === "div") return isPrim(node.left);
    return isPrim(node.left) && isPrim(node.right);
  }
  function binary(node, nm) {
    var left = node.left, right = node.right;
    ins("__op." + nm + "(", node.start);
    copy(node.start, left.start);
    walk(left);
    var op = nextSig(left.end);
    copy(left.end, op);
    ins(",", node.start);
    var after = op + node.operator.length;
    copy(after, right.start);
    walk(right);
    copy(right.end, node.end);
    ins(")", node.start);
  }
  function neg(node) {
    var arg = node.argument;
    ins("__op.neg(", node.start);
    copy(node.start + 1, arg.start);
    walk(arg);
    copy(arg.end, node.end);
    ins(")", node.start);
  }
  function compound(node, nm) {
    var left = node.left, right = node.right, at = node.start;
    var op = nextSig(left.end);   // position of the operator token
    var call = "__op." + nm + "(";
    if (left.type === "Identifier") {
      copy(node.start, op);
      ins("= " + call + src.slice(left.start, left.end) + ",", at);
      copy(op + 2, right.start);
      walk(right);
      copy(right.end, node.end);
      ins(")", at);
      return;
    }
    // MemberExpression
    var obj = left.object, prop = left.property, comp = left.computed;
    var isSuper = obj.type === "Super";
    var simpleObj = isSuper || obj.type === "Identifier" || obj.type === "ThisExpression";
    var simpleKey = !comp || prop.type === "Identifier" ||
      (prop.type === "Literal" && prop.regex === undefined && !hasLineBreak(prop.start, prop.end));
    var acc = nextSig(obj.end);   // position of '.' or '['
    if (simpleObj && simpleKey) {
      // o.p op= r   ->   o.p = __op.nm(o.p, r)   (o and p have no side effects)
      var read = src.slice(obj.start, obj.end) +
        (comp ? "[" + src.slice(prop.start, prop.end) + "]" : "." + src.slice(prop.start, prop.end));
      emitTrivia(node.start, left.start);
      walk(left);
      emitTrivia(left.end, op);
      ins(" = " + call + read + ",", at);
      copy(op + 2, right.start);
      walk(right);
      copy(right.end, node.end);
      ins(")", at);
      return;
    }
    // A whole expression statement needs no parentheses around the sequence, and must not
    // start with one: after a line without a semicolon, "(" would call the line before.
    var bare = node === statementExpression;
    var iife = scope === null, outer = scope, save = 0;
    if (iife) {
      scope = newScope();
      ins("(() => {", at);
      scope.ph = ins("", at);
      ins("return ", at);
    } else save = scope.n;
    var tO = isSuper ? "super" : alloc();
    var tK = comp ? alloc() : "";
    if (!bare) ins("(", at);
    if (!isSuper) {
      ins(tO + " = ", at);
      emitTrivia(node.start, left.start);
      copy(left.start, obj.start);
      walk(obj);
      copy(obj.end, acc);
    } else {
      emitTrivia(node.start, acc);
    }
    var target;
    if (comp) {
      ins((isSuper ? "" : ", ") + tK + " = ", at);
      copy(acc + 1, prop.start);
      walk(prop);
      var close = nextSig(prop.end);   // ']'
      copy(prop.end, close);
      emitTrivia(close + 1, op);
      target = tO + "[" + tK + "]";
      ins(", " + target + " = " + call + target + ",", at);
    } else {
      ins(", " + tO, at);
      copy(acc, left.end);
      emitTrivia(left.end, op);
      ins(" = " + call + tO + "." + src.slice(prop.start, prop.end) + ",", at);
    }
    copy(op + 2, right.start);
    walk(right);
    copy(right.end, node.end);
    ins(bare ? ")" : "))", at);
    if (iife) {
      ins("; })()", at);
      fill(scope);
      scope = outer;
    } else scope.n = save;
  }

  // ---- throw: the position of the statement, for values without a stack (errors.js) --------
  // No line break may follow `throw`, so the call stays on the statement's line.
  function throwAt(node) {
    var arg = node.argument, at = node.start;
    copy(node.start, arg.start);
    ins("__decoAt((", at);
    walk(arg);
    ins("), " + JSON.stringify(String(fileName)) + ", " + node.loc.start.line + ", " +
        (node.loc.start.column + 1) + ")", at);
    copy(arg.end, node.end);
  }

  // ---- top-level return -------------------------------------------------------------------
  // `return` and its argument are on one line (a line break after `return` ends the statement),
  // so `throw (` stays on the line of the `return` it replaces.
  function topLevelReturn(node) {
    var arg = node.argument;
    topReturns++;
    if (arg === null) {
      ins("throw " + STOP, node.start);
      copy(node.start + 6, node.end);
      return;
    }
    ins("throw", node.start);
    copy(node.start + 6, arg.start);
    ins("(", node.start);
    walk(arg);
    ins(", " + STOP + ")", node.start);
    copy(arg.end, node.end);
  }
  function topLevelTry(node) {
    var h = node.handler, before = topReturns;
    copy(node.start, node.block.start);
    walk(node.block);
    copy(node.block.end, h.start);
    if (topReturns > before && (h.param === null || h.param.type === "Identifier")) {
      var name = h.param === null ? "__deco_e" : h.param.name;
      if (h.param === null) {
        copy(h.start, h.start + 5);   // "catch"
        ins(" (" + name + ")", h.start);
        copy(h.start + 5, h.body.start);
      } else {
        copy(h.start, h.body.start);
      }
      copy(h.body.start, h.body.start + 1);
      ins("if (" + name + " === " + STOP + ") throw " + name + ";", h.start);
      emitRange(h.body, h.body.start + 1, null, null);
      copy(h.body.end, h.end);
    } else {
      walk(h);
    }
    if (node.finalizer) {
      copy(h.end, node.finalizer.start);
      walk(node.finalizer);
      copy(node.finalizer.end, node.end);
    } else {
      copy(h.end, node.end);
    }
  }

  // ---- functions, loops, scopes --------------------------------------------------------------
  function noVarScope(k) {
    var outer = scope;
    scope = null;
    walk(k);
    scope = outer;
  }
  function loopBody(body, loop) {
    var b = budget(loop.loc.start.line);
    if (body.type === "BlockStatement") {
      copy(body.start, body.start + 1);
      ins(b, loop.start);
      emitRange(body, body.start + 1, null, null);
    } else {
      ins("{" + b, loop.start);
      walk(body);
      ins("}", loop.start);
    }
  }
  function func(node) {
    fnDepth++;
    funcInner(node);
    fnDepth--;
  }
  function funcInner(node) {
    var outer = scope;
    scope = null;   // parameters: default values have no var scope of their own
    var body = node.body;
    if (node.type === "ArrowFunctionExpression" && node.expression) {
      var p = node.start, ps = node.params;
      for (var i = 0; i < ps.length; i++) {
        copy(p, ps[i].start);
        walk(ps[i]);
        p = ps[i].end;
      }
      var arrow = findArrow(p);
      copy(p, arrow + 2);
      var q = skipTrivia(arrow + 2);
      copy(arrow + 2, q);
      scope = newScope();
      ins("{", node.start);
      scope.ph = ins("", node.start);
      ins(budget(node.loc.start.line) + "return ", node.start);
      copy(q, body.start);
      walk(body);
      copy(body.end, node.end);
      ins("}", node.start);
      fill(scope);
    } else {
      emitRange(node, node.start, body, funcBody);
    }
    scope = outer;
  }
  function funcBody(body, fn) {
    scope = newScope();
    copy(body.start, body.start + 1);
    var p = directives(body.body, body.start + 1);
    scope.ph = ins("", body.start);
    ins(budget(fn.loc.start.line), fn.start);
    statements(body.body, p, body.end);
    fill(scope);
  }
  // copy the directive prologue starting at p; returns the position after it
  function directives(stmts, p) {
    var i = 0;
    while (i < stmts.length && typeof stmts[i].directive === "string") i++;
    if (i === 0) return p;
    var last = stmts[i - 1];
    copy(p, last.end);
    if (src.charCodeAt(last.end - 1) !== 59) ins(";", last.start);
    return last.end;
  }
  function statements(stmts, p, end) {
    for (var i = 0; i < stmts.length; i++) {
      var s = stmts[i];
      if (s.start < p) continue;   // directives already copied
      copy(p, s.start);
      walk(s);
      p = s.end;
    }
    copy(p, end);
  }
  function staticBlock(node) {
    var outer = scope;
    scope = newScope();
    var stmts = node.body;
    if (stmts.length === 0) copy(node.start, node.end);
    else {
      copy(node.start, stmts[0].start);
      scope.ph = ins("", stmts[0].start);
      statements(stmts, stmts[0].start, node.end);
      fill(scope);
    }
    scope = outer;
  }

  // ---- program -------------------------------------------------------------------------------
  scope = newScope();
  var body = ast.body;
  if (body.length > 0) {
    var p0 = directives(body, 0);
    if (p0 === 0) { copy(0, body[0].start); p0 = body[0].start; }
    scope.ph = ins("", p0);
    statements(body, p0, n);
  } else copy(0, n);
  fill(scope);

  // ---- map -----------------------------------------------------------------------------------
  var lineStarts = [0];
  var lb = /\r\n?|[\n\u2028\u2029]/g, m;
  while ((m = lb.exec(src)) !== null) lineStarts.push(m.index + m[0].length);
  var nLines = lineStarts.length;
  function lineOf(off) {
    var lo = 0, hi = nLines - 1;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (lineStarts[mid] <= off) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  var map = [], segs = [], gl = 0, gc = 0, expect = -1;
  function endLine() {
    map.push(segs.length === 0 ||
      (segs.length === 4 && segs[0] === 0 && segs[1] === gl + 1 && segs[2] === 0 && segs[3] === 0)
      ? null : segs);
    gl++;
    segs = [];
    gc = 0;
  }
  for (var pi = 0; pi < parts.length; pi++) {
    var t = parts[pi];
    if (t.length === 0) continue;
    var s = porig[pi], L = lineOf(s);
    if (pins[pi] === 1) {
      segs.push(gc, L + 1, s - lineStarts[L], 1);
      gc += t.length;
      expect = -1;
      continue;
    }
    var e = s + t.length;
    if (!(segs.length > 0 && expect === s)) segs.push(gc, L + 1, s - lineStarts[L], 0);
    var from = s, k = L + 1;
    while (k < nLines && lineStarts[k] <= e) {
      endLine();
      from = lineStarts[k];
      if (from < e) segs.push(0, k + 1, 0, 0);
      k++;
    }
    gc += e - from;
    expect = e;
  }
  endLine();

  return { code: parts.join(""), map: map };
}

function decoOriginalPosition(map, line, column) {
  "use strict";
  var segs = map ? map[line - 1] : null;
  if (!segs) return { line: line, column: column };
  var c = column - 1, lo = 0, hi = (segs.length >> 2) - 1;
  while (lo < hi) {
    var mid = (lo + hi + 1) >> 1;
    if (segs[mid << 2] <= c) lo = mid; else hi = mid - 1;
  }
  var i = lo << 2;
  if (segs[i + 3] === 1) return { line: segs[i + 1], column: segs[i + 2] + 1 };
  return { line: segs[i + 1], column: segs[i + 2] + (c - segs[i]) + 1 };
}
