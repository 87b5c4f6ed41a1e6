// Pieces of the prelude evaluated the first time one of their globals is read or assigned, not
// at boot (start-up, issue 16): the operator rewrite (rewrite.js: decoRewrite and
// decoOriginalPosition, needed to rewrite a file the rewrite cache lacks and to map an error's
// position back), and Debian's acorn, its parser (errors.js makes `acorn` lazy at its place among
// the globals). Until then each global is a getter and setter in the place the piece's own
// definition takes: the piece, evaluated once (__native.loadPiece), puts its plain property there
// — a function declaration, or an assignment, which comes back to the setter — so the names and
// their values are those of a prelude evaluated at boot (JavaScriptCore lists the functions a
// script declares before the other globals; decoRewrite and decoOriginalPosition now come later
// among Object.getOwnPropertyNames(globalThis)). Evaluated first; it adds no global of its own
// (__native.lazyGlobal is how errors.js reaches it).
(function () {
  "use strict";

  function lazyGlobal(name, piece) {
    function loaded() {
      var own = Object.getOwnPropertyDescriptor(globalThis, name);
      return own !== undefined && "value" in own;
    }
    Object.defineProperty(globalThis, name, {
      configurable: true,
      enumerable: true,
      get: function () {
        __native.loadPiece(piece);
        return loaded() ? globalThis[name] : undefined;
      },
      // The piece assigning its own global (the load is then under way and returns at once), or
      // a scriptal assigning it first: the piece is evaluated before, as it was at boot.
      set: function (value) {
        __native.loadPiece(piece);
        if (loaded()) globalThis[name] = value;
        else Object.defineProperty(globalThis, name, { value: value, writable: true, enumerable: true, configurable: true });
      }
    });
  }

  lazyGlobal("decoRewrite", "rewrite.js");
  lazyGlobal("decoOriginalPosition", "rewrite.js");
  __native.lazyGlobal = lazyGlobal;
})();
