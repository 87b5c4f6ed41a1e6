// MeshLoader (paper Sections 5 and 9.1.2, Appendix H), the user object that loads an OBJ mesh
// into modules for vv-systems:
//
//   Engine.loadUserObject("MeshLoader");
//   var vertices = MeshLoader.load("obj/cubeNoTop.obj", "Vertex", Engine, Topology[, options]);
//
// load(file, constructorName, engine, topology, options) reads the OBJ (relative to the
// scriptal), triangulates it, and for each of its vertices that lies on a face, in file order,
// adds `new <constructorName>(position)` (position a Vector3; the constructor is the global of
// that name, or a function given instead) to `engine`. It then connects, in `topology`, each
// vertex module to its neighbours under three labels:
// - "vertex": the ring of neighbours, counter-clockwise seen from outside (the faces' winding):
//   for a face (v, a, b), getNext(v, "vertex", a) is b. An interior vertex's ring is a cycle;
//   a boundary vertex's ring is an open fan that starts and ends at its two boundary
//   neighbours (the cyclic step from its last back to its first crosses the hole, no face).
// - "boundary": a boundary vertex's two boundary neighbours, [first, last] of its ring, which
//   is also the order along the boundary walked with the surface on the left.
// - "crease": the neighbours across crease edges, in ring order: interior edges between faces
//   of different OBJ smoothing groups or whose normals differ by more than
//   options.creaseAngle degrees (default 60; 180: smoothing groups only).
// It returns the modules in that order. Errors name the file and line (missing file, parse
// errors, degenerate faces) or the OBJ vertex (1-based) of a non-manifold vertex or edge; the
// C++ side is src/script/mesh_loader.h and src/geometry/vv_mesh.h.
(function () {
  "use strict";

  var LABELS = ["vertex", "boundary", "crease"];

  function MeshLoader() {}

  MeshLoader.prototype.load = function (file, constructorName, engine, topology, options) {
    if (arguments.length < 4 || arguments.length > 5)
      throw new TypeError("MeshLoader.load: expected (file, constructorName, engine, topology[, options]), got " +
                          arguments.length + " arguments");
    if (typeof file !== "string") throw new TypeError("MeshLoader.load: the file must be a string");
    var Ctor = typeof constructorName === "function" ? constructorName : globalThis[constructorName];
    if (typeof Ctor !== "function")
      throw new TypeError("MeshLoader.load: there is no global constructor named \"" + String(constructorName) + "\"");
    if (engine === null || typeof engine !== "object" || typeof engine.addModule !== "function")
      throw new TypeError("MeshLoader.load: the third argument must be the Engine");
    if (topology === null || (typeof topology !== "object" && typeof topology !== "function") ||
        typeof topology.setAll !== "function")
      throw new TypeError("MeshLoader.load: the fourth argument must be a Topology");
    var creaseAngle = 60;
    if (options !== undefined) {
      if (options === null || typeof options !== "object") throw new TypeError("MeshLoader.load: options must be an object");
      for (var key in options) {
        if (key !== "creaseAngle") throw new TypeError("MeshLoader.load: unknown option \"" + key + "\" (known: creaseAngle)");
      }
      if (options.creaseAngle !== undefined) {
        creaseAngle = options.creaseAngle;
        if (typeof creaseAngle !== "number" || !(creaseAngle >= 0 && creaseAngle <= 180))
          throw new TypeError("MeshLoader.load: creaseAngle must be a number of degrees between 0 and 180, got " +
                              String(creaseAngle));
      }
    }

    var mesh = __native.loadMesh(file, creaseAngle);
    var p = mesh.positions, n = p.length / 3, modules = new Array(n), i, k;
    for (i = 0; i < n; i++) modules[i] = engine.addModule(new Ctor(new Vector3(p[3 * i], p[3 * i + 1], p[3 * i + 2])));
    for (k = 0; k < LABELS.length; k++) {
      var label = LABELS[k], lists = mesh[label];
      for (i = 0; i < n; i++) {
        var list = lists[i];
        if (list.length === 0) continue;
        var neighbours = new Array(list.length);
        for (var j = 0; j < list.length; j++) neighbours[j] = modules[list[j]];
        topology.setAll(modules[i], label, neighbours);
      }
    }
    return modules;
  };

  __decoUserObjects.MeshLoader = function () { return new MeshLoader(); };
})();
