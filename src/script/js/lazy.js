// Pieces of the prelude evaluated the first time one of their globals is read or assigned, not
// at boot (start-up, issue 16): the operator rewrite (rewrite.js: decoRewrite and
// decoOriginalPosition, needed to rewrite a file the rewrite cache lacks and to map an error's
// position back), Debian's acorn, its parser (errors.js makes `acorn` lazy at its place among
// the globals), and Topology with Symmetry (topology.js and symmetry.js, whose globals
// ScriptRuntime::boot makes lazy at their places). Until then each global is a getter and setter
// in the place the piece's own definition takes: the piece, evaluated once (__native.loadPiece),
// puts its plain property there — a function declaration, or an assignment, which comes back to
// the setter — so the names and their values are those of a prelude evaluated at boot
// (JavaScriptCore lists the functions a script declares before the other globals; decoRewrite
// and decoOriginalPosition now come later among Object.getOwnPropertyNames(globalThis)). A
// global the scriptal defined itself before the piece loads (a function declaration or a var
// replaces the getter) stays the scriptal's, as it would over a piece evaluated at boot: the
// piece sees its own definitions while it is evaluated, the scriptal's come back after.
// Evaluated first; it adds no global of its own (__native.lazyGlobal is how errors.js and
// ScriptRuntime::lazyGlobals reach it).
(function () {
  "use strict";

  var names = Object.create(null);    // piece → the names of its globals
  var accessors = Object.create(null);  // name → its getter while it waits
  var started = Object.create(null);    // piece → true once its load began

  // Evaluates `piece` once, the scriptal's own definitions of its names kept.
  function load(piece) {
    if (started[piece]) return;  // loaded, or the piece assigning its own globals
    started[piece] = true;
    var own = [];
    for (var i = 0; i < names[piece].length; i++) {
      var name = names[piece][i], d = Object.getOwnPropertyDescriptor(globalThis, name);
      if (d === undefined || d.get === accessors[name]) continue;
      own.push([name, d]);
      if (d.configurable) delete globalThis[name];
    }
    try {
      __native.loadPiece(piece);
    } finally {
      for (var k = 0; k < own.length; k++) Object.defineProperty(globalThis, own[k][0], own[k][1]);
    }
  }

  function lazyGlobal(name, piece) {
    function loaded() {
      var own = Object.getOwnPropertyDescriptor(globalThis, name);
      return own !== undefined && "value" in own;
    }
    function get() {
      load(piece);
      return loaded() ? globalThis[name] : undefined;
    }
    (names[piece] = names[piece] || []).push(name);
    accessors[name] = get;
    Object.defineProperty(globalThis, name, {
      configurable: true,
      enumerable: true,
      get: get,
      // The piece assigning its own global (the load is then under way and returns at once), or
      // a scriptal assigning it first: the piece is evaluated before, as it was at boot.
      set: function (value) {
        load(piece);
        if (loaded()) globalThis[name] = value;
        else Object.defineProperty(globalThis, name, { value: value, writable: true, enumerable: true, configurable: true });
      }
    });
  }

  lazyGlobal("decoRewrite", "rewrite.js");
  lazyGlobal("decoOriginalPosition", "rewrite.js");
  __native.lazyGlobal = lazyGlobal;
})();
