// Loop subdivision as a vertex-vertex system (paper Section 9.1.2, Appendix H, Listing 6 and
// Figure 9): the open cube obj/cubeNoTop.obj, loaded by the MeshLoader user object into one
// Vertex module per mesh vertex, connected to its neighbours in Topology under "vertex" (the
// ring, counter-clockwise seen from outside), "boundary" and "crease". Each step every vertex
// makes its new position and the new vertices on its edges, rebuilding the rings with
// Topology.move / replace / setAll while reading the mesh as it was with the …Old queries.
//
//   build/deco run scriptals/paper/loop-subdivision.js --set steps=3 -o cube.obj
//   build/deco run scriptals/paper/loop-subdivision.js --set mesh=obj/icosahedron.obj -o ico.obj
//   build/deco run scriptals/paper/loop-subdivision.js --background white -o cube.png   (Figure 9, shaded)
//   build/deco run scriptals/paper/loop-subdivision.js --view 200,40 -o inside.svg     (projected, from behind)
//
// The menu variables (also `--set NAME=VALUE`):
// - steps: how many times to subdivide. The vertices stop asking to be produced after that
//   many steps, so `deco run` without --steps ends there; --steps N stops after N steps anyway.
// - mesh: the OBJ file, relative to this scriptal (obj/cube.obj: a closed cube whose faces are
//   separate smoothing groups, so all its edges are creases; obj/icosahedron.obj: smooth).
// - creaseAngle: edges whose faces' normals differ by more than this many degrees are creases
//   (180: only edges between different smoothing groups). At 60 the open cube keeps its edges.
// - tilt: degrees the mesh is turned about the x axis as it is drawn, counter-clockwise seen from
//   +x (so rotate(-tilt, 1, 0, 0): rotate turns clockwise seen from the axis's tip); 0 keeps the
//   OBJ export in the mesh's coordinates. The pictures are 3D views (README "Views and shaded
//   output"): the default three-quarter view looks into the open top (z = 1, towards the front);
//   `--view plan` draws the mesh projected along z, as 2D.
//
// The rules (Loop 1987, with boundaries and creases as in Hoppe et al. 1994). An edge is sharp
// if it is a boundary or a crease edge. A vertex with
// - fewer than two sharp edges moves to (1 - n w) p + w Σ q over its n neighbours q, where
//   w = (5/8 - (3/8 + cos(2π/n)/4)²) / n;
// - exactly two (a boundary vertex, or a vertex on a crease line) moves to 3/4 p + 1/8 (a + b),
//   a and b the neighbours across its sharp edges;
// - more than two (a corner) stays where it is.
// A new vertex on a smooth edge p–q is at 3/8 (p + q) + 1/8 (r + s), r and s the vertices
// opposite the edge; on a sharp edge at 1/2 (p + q). Sharp edges stay sharp in their halves.
//
// Listing 6 as printed, corrected and extended:
// - cos and PI are Math.cos and Math.PI; the stray "+ +" between the 1/8 terms is one "+";
//   newNeighbors and midEgdeNeighbors are one array, and the setAll of the mid-edge vertex
//   connects midEdge (printed as x).
// - Where Listing 6 asks Engine.moduleProcessed(q) (a call into the engine for each neighbour)
//   and Topology.getPreviousOld / getNextOld(this, label, q), this version reads the same
//   answers from the vertices themselves: each old vertex notes its successor when it is
//   processed (q.successor), the vertices opposite an edge are its neighbours before and after
//   q in this vertex's old ring, and a new vertex's generation tells whether the far end of a
//   mid-edge vertex exists yet.
// - The boundary and crease rules, the boundary and crease connections of the new vertices,
//   and the open fan of a mid-edge vertex on a boundary edge are ours (the paper mentions
//   them in Section 9.1.2 without a listing).
// Each triangle is rendered once, as a 3D polygon, by its vertex with the smallest index.

var steps = 3;
var mesh = "obj/cubeNoTop.obj";
var creaseAngle = 180;
var tilt = 0;

var label = "vertex";
var vertexCount = 0;  // numbers the vertices in order of creation

function Vertex(pos, generation) {
  this.pos = pos;
  this.generation = generation === undefined ? 0 : generation;  // subdivisions behind it
  this.index = vertexCount++;
  this.successor = undefined;  // its vertex in the next generation, once processed
}

// Loop's weight of each of the n neighbours on a smooth vertex's new position.
function loopWeight(n) {
  var c = 3/8 + 0.25 * Math.cos(2 * Math.PI / n);
  return (5/8 - c * c) / n;
}

// Inserts the new vertex v between p and q (Listing 6): v's ring is p, q and it replaces q in
// p's ring and p in q's, under `name`.
function insert(v, p, q, name) {
  Topology.setAll(v, name, p, q);
  Topology.replace(q, name, p, v);
  Topology.replace(p, name, q, v);
}

Vertex.prototype.produce = function (engine) {
  if (this.generation >= steps) return kDontCallAgain;
  // The mesh as it was before any change in this step.
  var neighbors = Topology.getAllOld(this, label);
  var boundary = Topology.getAllOld(this, "boundary");
  var crease = Topology.getAllOld(this, "crease");
  var sharp = boundary.concat(crease);
  var n = neighbors.length, i;

  var pos;
  if (sharp.length == 2) {
    pos = 3/4 * this.pos + 1/8 * (sharp[0].pos + sharp[1].pos);
  } else if (sharp.length > 2) {
    pos = this.pos;
  } else {
    var w = loopWeight(n), sum = new Vector3(0, 0, 0);
    for (i = 0; i < n; i++) sum += neighbors[i].pos;
    pos = (1 - n * w) * this.pos + w * sum;
  }

  var newVertex = new Vertex(pos, this.generation + 1);
  engine.addModule(newVertex);
  // newVertex takes this vertex's place in every ring, and its rings.
  Topology.move(newVertex, this);
  this.successor = newVertex;

  for (i = 0; i < n; i++) {
    var q = neighbors[i];
    if (q.successor !== undefined) continue;  // q made this edge's vertex already
    var onBoundary = boundary.indexOf(q) >= 0, onCrease = crease.indexOf(q) >= 0;
    var vpos;
    if (onBoundary || onCrease) {
      vpos = 1/2 * (this.pos + q.pos);
    } else {
      var r = neighbors[(i + n - 1) % n], s = neighbors[(i + 1) % n];
      vpos = 3/8 * (this.pos + q.pos) + 1/8 * (r.pos + s.pos);
    }
    var edgeVertex = new Vertex(vpos, this.generation + 1);
    engine.addModule(edgeVertex);
    insert(edgeVertex, newVertex, q, label);
    if (onBoundary) insert(edgeVertex, newVertex, q, "boundary");
    if (onCrease) insert(edgeVertex, newVertex, q, "crease");
  }

  // Complete the rings of the mid-edge vertices whose both ends now exist. newVertex's ring is
  // all mid-edge vertices now, and stays as it is in this loop: the neighbours before and after
  // midEdge in it (Topology.getPrevious / getNext(newVertex, label, midEdge)) are ring[i - 1]
  // and ring[i + 1], cyclically.
  var ring = Topology.getAll(newVertex, label), m = ring.length;
  for (i = 0; i < m; i++) {
    var midEdge = ring[i], before = ring[(i + m - 1) % m], after = ring[(i + 1) % m];
    // The vertex at the other end of the old edge.
    var edgeNeighbor = Topology.getPrevious(midEdge, label, newVertex);
    if (edgeNeighbor.generation == this.generation) continue;  // not created yet
    if (boundary.length > 0 && Topology.isConnected(midEdge, "boundary", newVertex)) {
      // An open fan over the one face of the edge, from boundary neighbour to boundary neighbour.
      if (i == 0) {
        Topology.setAll(midEdge, label, edgeNeighbor, Topology.getPrevious(edgeNeighbor, label, midEdge),
                        after, newVertex);
        Topology.setAll(midEdge, "boundary", edgeNeighbor, newVertex);
      } else {
        Topology.setAll(midEdge, label, newVertex, before,
                        Topology.getNext(edgeNeighbor, label, midEdge), edgeNeighbor);
        Topology.setAll(midEdge, "boundary", newVertex, edgeNeighbor);
      }
    } else {
      Topology.setAll(midEdge, label, newVertex, before,
                      Topology.getNext(edgeNeighbor, label, midEdge),
                      edgeNeighbor,
                      Topology.getPrevious(edgeNeighbor, label, midEdge),
                      after);
    }
  }
  engine.removeModule(this);
};

// The triangles (this, q, r) of consecutive neighbours, each drawn by its smallest vertex; a
// boundary vertex's fan has no triangle between its last and first neighbour.
Vertex.prototype.render = function (api) {
  var ring = Topology.getAll(this, label), n = ring.length;
  var faces = Topology.getAll(this, "boundary").length > 0 ? n - 1 : n;
  if (tilt != 0) {
    api.pushMatrix();
    api.rotate(-tilt, 1, 0, 0);
  }
  for (var i = 0; i < faces; i++) {
    var q = ring[i], r = ring[(i + 1) % n];
    if (this.index < q.index && this.index < r.index) api.Polygon([this.pos, q.pos, r.pos]);
  }
  if (tilt != 0) api.popMatrix();
};

function load() {
  Engine.clearModules();
  vertexCount = 0;
  MeshLoader.load(mesh, "Vertex", Engine, Topology, { creaseAngle: creaseAngle });
}

// --set mesh=… or creaseAngle=… loads the mesh again; steps is read as the vertices grow.
function variableUpdated(name) {
  if (name == "mesh" || name == "creaseAngle") load();
}

Engine.loadUserObject("MeshLoader");
load();
Engine.setSceneBBox(-1.8, 1.8, -1.8, 1.8);
