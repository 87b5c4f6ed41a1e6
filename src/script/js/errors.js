// Error reporting for the host: compiles scriptals through the operator rewrite (keeping each
// file's position map) and formats exceptions as `file:line:col: message` followed by the
// scriptal's own stack frames, mapped back to the user's text; prelude frames are hidden.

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
  __decoThrownAt = { value: value, where: file + ":" + line + ":" + column };
  return value;
}

function __decoCompile(source, name) {
  if (globalThis.__decoMainFile === undefined) globalThis.__decoMainFile = name;
  var result = decoRewrite(source, name);
  __decoMaps[name] = result.map;
  return result.code;
}

// An Error whose message is shown without "Error:" in front.
function __decoPlainError(message) {
  var e = new Error(message);
  e.decoPlain = true;
  return e;
}

// JSC's positions are 1-based; its column is the "divot" of the failing expression (the `(` of
// a call, the `.` of a member access, the end of an identifier). A SyntaxError that JSC itself
// raises (acorn accepted the text) has a line but no column.
function __decoWhere(url, line, column) {
  if (typeof column !== "number") return url + ":" + line;
  var map = __decoMaps[url];
  if (map) {
    var p = decoOriginalPosition(map, line, column);
    line = p.line;
    column = p.column;
  }
  return url + ":" + line + ":" + column;
}

// The stack frames of `stack` (JSC's "name@url:line:column" lines) in scriptal files.
function __decoUserFrames(stack) {
  var frames = [];
  var lines = String(stack || "").split("\n");
  for (var i = 0; i < lines.length; i++) {
    var m = /^(?:(.*)@)?(.+):(\d+):(\d+)$/.exec(lines[i]);
    if (!m || m[2].indexOf("deco:") === 0 || m[2] === "[native code]") continue;
    frames.push({ name: m[1] || "", where: __decoWhere(m[2], +m[3], +m[4]) });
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

function __decoFormatError(e) {
  var at = __decoThrownAt;
  __decoThrownAt = null;
  var thrownAt = at !== null && Object.is(at.value, e) ? at.where + ": " : "";
  if (e === null || (typeof e !== "object" && typeof e !== "function")) return thrownAt + __decoThrownText(e);
  if (e.decoFile !== undefined) return e.message;  // a syntax error, formatted by the rewrite
  if (!(e instanceof Error) && e.stack === undefined && e.sourceURL === undefined)
    return thrownAt + __decoThrownText(e);
  var frames = __decoUserFrames(e.stack);
  var where = "";
  if (typeof e.sourceURL === "string" && e.sourceURL.indexOf("deco:") !== 0 && e.line !== undefined)
    where = __decoWhere(e.sourceURL, e.line, e.column);
  else if (frames.length > 0)
    where = frames[0].where;
  var text = (where ? where + ": " : "") + (e.decoPlain ? e.message : String(e.name) + ": " + e.message);
  var previous = "", repeats = 0;
  function flushRepeats() {
    if (repeats > 0) text += "\n    ... the frame above " + (repeats === 1 ? "once more" : repeats + " more times");
    repeats = 0;
  }
  for (var i = 0; i < frames.length; i++) {
    var f = frames[i];
    var line = "\n    at " + (f.name && f.name !== "global code" ? f.name + " (" + f.where + ")" : f.where);
    if (line === previous) { repeats++; continue; }  // deep recursion: one line, not a hundred
    flushRepeats();
    text += line;
    previous = line;
  }
  flushRepeats();
  return text;
}
