// bench/topology: Loop subdivision of a triangulated torus written as the vv-system of the
// paper's Listing 6 (Appendix H), on the scriptal-facing Topology, timed per produce pass.
// loop_bench.cpp runs the same algorithm on the C++ Topology; bench/topology/run compares them.
//   deco run bench/topology/loop-torus.js --steps 3 --set cells=72 -o /tmp/t.svg
// (step 1 builds the mesh, each later step subdivides it: ×4 triangles).
var cells = 72;  // the torus is cells × cells vertices, 2·cells² triangles

var label = "vertex", created = [];

function Vertex(pos) {
  this.pos = pos;
  created.push(this);
}

// Listing 6's insert: puts v between p and q.
function insert(v, p, q) {
  Topology.setAll(v, label, p, q);
  Topology.replace(q, label, p, v);
  Topology.replace(p, label, q, v);
}

Vertex.prototype.produce = function (engine) {
  var neighbours = Topology.getAllOld(this, label), n = neighbours.length, i;
  var c = 3/8 + 0.25 * Math.cos(2 * Math.PI / n), w = (5/8) / n - c * c / n;
  var newVertex = engine.addModule(new Vertex(this.pos * (1 - n * w)));
  Topology.move(newVertex, this);
  for (i = 0; i < n; i++) {
    var q = neighbours[i];
    newVertex.pos = newVertex.pos + w * q.pos;
    if (engine.moduleProcessed(q)) continue;  // to avoid creating it twice
    var vpos = 3/8 * this.pos + 3/8 * q.pos + 1/8 * Topology.getPreviousOld(this, label, q).pos +
               1/8 * Topology.getNextOld(this, label, q).pos;
    insert(engine.addModule(new Vertex(vpos)), newVertex, q);
  }
  var midEdges = Topology.getAll(newVertex, label);
  for (i = 0; i < midEdges.length; i++) {
    var midEdge = midEdges[i], edgeNeighbour = Topology.getPrevious(midEdge, label, newVertex);
    if (!engine.moduleProcessed(edgeNeighbour)) continue;  // not created yet
    Topology.setAll(midEdge, label, newVertex, Topology.getPrevious(newVertex, label, midEdge),
                    Topology.getNext(edgeNeighbour, label, midEdge), edgeNeighbour,
                    Topology.getPrevious(edgeNeighbour, label, midEdge), Topology.getNext(newVertex, label, midEdge));
  }
  engine.removeModule(this);
  return kDontCallAgain;
};

// The torus: vertex (i, j) has the ring (i+1, j), (i+1, j+1), (i, j+1), (i-1, j), (i-1, j-1),
// (i, j-1), counter-clockwise seen from outside.
function torus(n) {
  var grid = [], i, j;
  for (i = 0; i < n; i++) {
    for (j = 0; j < n; j++) {
      var u = 2 * Math.PI * i / n, v = 2 * Math.PI * j / n, r = 3 + Math.cos(v);
      grid.push(Engine.addModule(new Vertex(new Vector3(r * Math.cos(u), r * Math.sin(u), Math.sin(v)))));
    }
  }
  function at(i, j) { return grid[((i + n) % n) * n + (j + n) % n]; }
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++)
      Topology.setAll(at(i, j), label, at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), at(i - 1, j), at(i - 1, j - 1), at(i, j - 1));
}

// Triangles (a closed mesh: the ring sizes sum to 3 per triangle) and a position checksum.
function summary(vertices) {
  var degrees = 0, sum = 0;
  for (var i = 0; i < vertices.length; i++) {
    var m = vertices[i];
    degrees += Topology.getAll(m, label).length;
    sum += m.pos.x + 2 * m.pos.y * m.pos.y + 3 * m.pos.z * m.pos.z;
  }
  return "triangles=" + degrees / 3 + " checksum=" + sum.toFixed(6);
}

// Step 1 builds the torus (after --set has run); each later step subdivides it once.
function Builder() {}
Builder.prototype.produce = function () {
  torus(cells);
  Engine.message("bench-topology start vertices=" + created.length + " " + summary(created));
  Engine.removeModule(this);
};
Engine.addModule(new Builder);

var t0 = 0, step = 0;
function StartEach() {
  created = [];
  t0 = Date.now();
}
function StartEachRender() {
  var ms = Date.now() - t0;
  if (step++ > 0) Engine.message("bench-topology pass=" + (step - 1) + " ms=" + ms + " vertices=" + created.length + " " + summary(created));
}
