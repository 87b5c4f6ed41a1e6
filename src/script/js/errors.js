// Error reporting for the host: compiles scriptals through the operator rewrite (keeping each
// file's position map) and describes exceptions: their position and the scriptal's own stack
// frames as fields, mapped back to the user's text (prelude frames are hidden), and as the text
// `file:line:col: message` followed by those frames.

var __decoMaps = Object.create(null);

// Thrown by a `return` outside every function (rewrite.js); ScriptRuntime::evaluate treats it
// as the normal end of the file. (Never make a global read-only with defineProperty: JSC then
// sends every global variable access through a path ~50x slower.)
var __decoTopLevelReturn = Object.freeze({ toString: function () { return "top-level return"; } });
var __decoBudget = 1000000;

// A value as error messages name it: "abc" (cut at 40 characters), a function, an array, an
// object, or the value itself (1, null, undefined).
function __decoDescribe(v) {
  if (typeof v === "string") return JSON.stringify(v.length > 40 ? v.slice(0, 40) + "…" : v);
  if (typeof v === "function") return "a function";
  if (Array.isArray(v)) return "an array";
  if (typeof v === "object" && v !== null) return "an object";
  return String(v);
}

// Called by rewritten code when a loop or function has used up its budget of iterations: the
// host's clock decides (ScriptRuntime::limitReached; Date.now is the scriptal's to replace). The
// host reports the runaway, with its position, whether or not the scriptal catches this.
function __decoRunaway(line) {
  __decoBudget = 1000000;
  if (__native.limitReached()) throw __decoPlainError("stopped in the loop or function at line " + line);
}

// Rewritten `throw X` is `throw __decoAt(X, file, line, column)`: a thrown value that carries
// no stack of its own (a number, a string, a plain object) is reported at that throw.
var __decoThrownAt = null;
function __decoAt(value, file, line, column) {
  __decoThrownAt = { value: value, where: { file: file, line: line, column: column } };
  return value;
}

// The operator rewrite of a file (rewrite.js) as ScriptRuntime keeps it in its rewrite cache
// (script/rewrite_cache.h): [code, position map as JSON]. __decoUseRewrite(name, map) follows,
// also when the rewrite came from the cache.
function __decoCompile(source, name) {
  if (globalThis.__decoMainFile === undefined) globalThis.__decoMainFile = name;
  var result = decoRewrite(source, name);
  return [result.code, JSON.stringify(result.map)];
}
function __decoUseRewrite(name, map) {
  if (globalThis.__decoMainFile === undefined) globalThis.__decoMainFile = name;
  __decoMaps[name] = JSON.parse(map);
}

// Debian's acorn (the parser behind decoRewrite) is evaluated the first time the global is read
// (lazy.js): a run whose files all come from the rewrite cache never spends the time. Its own
// code assigns the global (`global.acorn = {}`).
__native.lazyProperty(globalThis, "acorn", "acorn.js");

// An Error whose message is shown without "Error:" in front.
function __decoPlainError(message) {
  var e = new Error(message);
  e.decoPlain = true;
  return e;
}

// A position {file, line, column} in the user's text. JSC's positions are 1-based; its column is
// the "divot" of the failing expression (the `(` of a call, the `.` of a member access, the end
// of an identifier). A SyntaxError that JSC itself raises (acorn accepted the text) has a line
// but no column: column 0.
function __decoWhere(url, line, column) {
  if (typeof column !== "number") return { file: url, line: line, column: 0 };
  var map = __decoMaps[url];
  if (map) {
    var p = decoOriginalPosition(map, line, column);
    line = p.line;
    column = p.column;
  }
  return { file: url, line: line, column: column };
}

// "file:line:col", or "file:line" without a column.
function __decoWhereText(p) {
  return p.file + ":" + p.line + (p.column ? ":" + p.column : "");
}

// The stack frames of `stack` (JSC's "name@url:line:column" lines) in scriptal files, innermost
// first, as {function, file, line, column}.
function __decoUserFrames(stack) {
  var frames = [];
  var lines = String(stack || "").split("\n");
  for (var i = 0; i < lines.length; i++) {
    var m = /^(?:(.*)@)?(.+):(\d+):(\d+)$/.exec(lines[i]);
    if (!m || m[2].indexOf("deco:") === 0 || m[2] === "[native code]") continue;
    var where = __decoWhere(m[2], +m[3], +m[4]);
    var name = m[1] || "";
    frames.push({ function: name === "global code" ? "" : name, file: where.file, line: where.line, column: where.column });
  }
  return frames;
}

// What a thrown value that is not an Error says: its message if it has one, else its JSON (a
// plain object, an array) or its text, cut at 200 characters.
function __decoThrownText(e) {
  var text;
  try {
    if (e !== null && typeof e === "object" && typeof e.message === "string")
      text = (typeof e.name === "string" && e.name ? e.name + ": " : "") + e.message;
    else if (e !== null && typeof e === "object")
      text = JSON.stringify(e);
    if (typeof text !== "string") text = String(e);
  } catch (failed) {
    text = "a value that cannot be shown";
  }
  return "uncaught exception: " + (text.length > 200 ? text.slice(0, 200) + "…" : text);
}

// What the host reports for an exception `e`: {text, file, line, column, stack}. `text` is the
// message as shown, `file:line:col: message` followed by the stack; file, line, column are the
// position it names (file "" when none, column 0 when only the line is known), and stack the
// scriptal's frames ({function, file, line, column}, innermost first, "" for top-level code),
// a frame that deep recursion repeats listed once.
function __decoFormatError(e) {
  var at = __decoThrownAt;
  __decoThrownAt = null;
  var none = { file: "", line: 0, column: 0 };
  function described(text, where, frames) {
    return { text: text, file: where.file, line: where.line, column: where.column, stack: frames };
  }
  var thrownAt = at !== null && Object.is(at.value, e) ? at.where : null;
  function thrownText() {
    return (thrownAt ? __decoWhereText(thrownAt) + ": " : "") + __decoThrownText(e);
  }
  if (e === null || (typeof e !== "object" && typeof e !== "function")) return described(thrownText(), thrownAt || none, []);
  if (e.decoFile !== undefined)  // a syntax error, formatted by the rewrite
    return described(e.message, { file: e.decoFile, line: e.decoLine || 0, column: e.decoColumn || 0 }, []);
  if (!(e instanceof Error) && e.stack === undefined && e.sourceURL === undefined)
    return described(thrownText(), thrownAt || none, []);
  var frames = __decoUserFrames(e.stack);
  var where = none;
  if (typeof e.sourceURL === "string" && e.sourceURL.indexOf("deco:") !== 0 && e.line !== undefined)
    where = __decoWhere(e.sourceURL, e.line, e.column);
  else if (frames.length > 0)
    where = frames[0];
  var text = (where.file ? __decoWhereText(where) + ": " : "") + (e.decoPlain ? e.message : String(e.name) + ": " + e.message);
  var shown = [];
  var previous = "", repeats = 0;
  function flushRepeats() {
    if (repeats > 0) text += "\n    ... the frame above " + (repeats === 1 ? "once more" : repeats + " more times");
    repeats = 0;
  }
  for (var i = 0; i < frames.length; i++) {
    var f = frames[i];
    var line = "\n    at " + (f.function ? f.function + " (" + __decoWhereText(f) + ")" : __decoWhereText(f));
    if (line === previous) { repeats++; continue; }  // deep recursion: one line, not a hundred
    flushRepeats();
    text += line;
    shown.push(f);
    previous = line;
  }
  flushRepeats();
  return described(text, { file: where.file, line: where.line, column: where.column }, shown);
}

// A coordinate that is NaN, infinite or missing (a colour or transform number too), found by
// `what` ("RenderAPI.Line", "Geometry.addArc", …). Strict (RuntimeOptions::strict, deco
// --strict): a TypeError at the scriptal's call, ending the run. Otherwise, as Flash does, the
// call is dropped: this returns and the caller draws nothing; the first such call of the run is
// reported as a warning naming the scriptal's file:line.
var __decoStrict = false;
var __decoNonFiniteWarned = false;
function __decoNonFinite(what) {
  var message = what + ": a coordinate is NaN, infinite or missing";
  if (__decoStrict) throw new TypeError(message);
  if (__decoNonFiniteWarned) return;
  __decoNonFiniteWarned = true;
  var frames = __decoUserFrames(new Error().stack);
  __native.log(1, (frames.length > 0 ? __decoWhereText(frames[0]) + ": " : "") + message +
               "; dropped (warned once per run; --strict makes it an error)");
}
