// Pieces of the prelude evaluated the first time one of their properties is read or assigned,
// not at boot (start-up, issue 16): the operator rewrite (rewrite.js: decoRewrite and
// decoOriginalPosition, needed to rewrite a file the rewrite cache lacks and to map an error's
// position back), Debian's acorn, its parser (errors.js makes `acorn` lazy at its place among
// the globals), Topology with Symmetry (topology.js and symmetry.js), and the optional objects:
// GeneralizedCylinder's Curve, GenCylPoint, Light and Material with the RenderAPI methods
// genCylinder, setLight and setMaterial (generalized_cylinder.js), Image (image.js), the pattern
// fill's entry (pattern_fill.js), ModelAPI (model_api.js) and the MeshLoader user object
// (mesh_loader.js), whose properties ScriptRuntime::boot makes lazy at their places. Until then
// each property is a getter and setter in the place the piece's own definition takes, on the
// object that holds it (the global object, the RenderAPI prototype, the user objects): the piece,
// evaluated once (__native.loadPiece), puts its plain property there — a function declaration,
// or an assignment, which comes back to the setter — so the names and their values are those of
// a prelude evaluated at boot (JavaScriptCore lists the functions a script declares before the
// other globals; decoRewrite and decoOriginalPosition now come later among
// Object.getOwnPropertyNames(globalThis)). A property the scriptal defined itself before the
// piece loads (a function declaration or a var replaces a global's getter) stays the scriptal's,
// as it would over a piece evaluated at boot: the piece sees its own definitions while it is
// evaluated, the scriptal's come back after. An assignment to an object that inherits the
// property (a RenderAPI) loads the piece, then gives that object its own property, as it would
// over the piece's. Evaluated first; it adds no global of its own (__native.lazyProperty is how
// errors.js and ScriptRuntime::lazyProperties reach it).
(function () {
  "use strict";

  var waiting = Object.create(null);  // piece → its properties: { holder, name, get } each
  var started = Object.create(null);  // piece → true once its load began

  // Evaluates `piece` once, the scriptal's own definitions of its properties kept.
  function load(piece) {
    if (started[piece]) return;  // loaded, or the piece assigning its own properties
    started[piece] = true;
    var own = [];
    for (var i = 0; i < waiting[piece].length; i++) {
      var p = waiting[piece][i], d = Object.getOwnPropertyDescriptor(p.holder, p.name);
      if (d === undefined || d.get === p.get) continue;
      own.push([p, d]);
      if (d.configurable) delete p.holder[p.name];
    }
    try {
      __native.loadPiece(piece);
    } finally {
      for (var k = 0; k < own.length; k++) Object.defineProperty(own[k][0].holder, own[k][0].name, own[k][1]);
    }
  }

  function lazyProperty(holder, name, piece) {
    function loaded() {
      var own = Object.getOwnPropertyDescriptor(holder, name);
      return own !== undefined && "value" in own;
    }
    function get() {
      load(piece);
      return loaded() ? holder[name] : undefined;
    }
    (waiting[piece] = waiting[piece] || []).push({ holder: holder, name: name, get: get });
    Object.defineProperty(holder, name, {
      configurable: true,
      enumerable: true,
      get: get,
      // The piece assigning its own property (the load is then under way and returns at once), or
      // a scriptal assigning it first: the piece is evaluated before, as it was at boot, and the
      // assignment goes where it would have gone then (`this`: the holder or an heir of it).
      set: function (value) {
        load(piece);
        if (loaded()) this[name] = value;
        else Object.defineProperty(holder, name, { value: value, writable: true, enumerable: true, configurable: true });
      }
    });
  }

  lazyProperty(globalThis, "decoRewrite", "rewrite.js");
  lazyProperty(globalThis, "decoOriginalPosition", "rewrite.js");
  __native.lazyProperty = lazyProperty;
})();
