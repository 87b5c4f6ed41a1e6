// The engine alone (bench/loop/profile --engine-alone): bench/loop/marked.js with every vertex
// only adding four modules and removing itself — the same module counts per step as the Loop
// scriptal (5,120 -> 20,480 -> 81,920 vertices on the torus; MeshLoader's Topology loaded and
// in use, so the removals are held back till the pass ends as Listing 6's are), but no Topology
// call and no vector arithmetic in produce: what step 2's produce pass costs the engine itself
// (Engine.addModule, the produce call of each module, Engine.removeModule).
Engine.evalFile("marked.js")
Vertex.prototype.produce = function (engine) {
  if (this.generation >= steps) return kDontCallAgain;
  for (var i = 0; i < 4; i++) engine.addModule(new Vertex(this.pos, this.generation + 1));
  engine.removeModule(this);
};
