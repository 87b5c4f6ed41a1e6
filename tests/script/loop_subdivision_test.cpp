// scriptals/paper/loop-subdivision.js (Listing 6 with boundary and crease rules) run through the
// runtime and exported through the OBJ target, against the independent half-edge Loop
// subdivision of tests/reference/half_edge_loop.h (it shares nothing with src/); and
// MeshLoader as scriptals see it: counter-clockwise rings, boundary and crease connections,
// errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "../reference/half_edge_loop.h"
#include "../reference/mesh_difference.h"
#include "../reference/obj_triangles.h"
#include "render/obj_target.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

const std::string kScriptal = std::string(DECO_SOURCE_DIR) + "/scriptals/paper/loop-subdivision.js";
const std::string kObjFolder = std::string(DECO_SOURCE_DIR) + "/scriptals/paper/obj/";

using loopref::add;
using loopref::scale;
using loopref::Tri;
using loopref::Vec;

Vec sub(Vec a, Vec b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(Vec a, Vec b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(Vec a, Vec b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(Vec a) { return std::sqrt(dot(a, a)); }
double distance(Vec a, Vec b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

std::pair<int, int> undirected(int a, int b) { return std::minmax(a, b); }

using loopref::HalfEdges;
using loopref::subdivide;
using TriMesh = loopref::Mesh;

using loopref::parseObjTriangles;
using loopref::readObjTriangles;

std::string readText(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The input mesh with its creases: interior edges between different smoothing groups or whose
// face normals differ by more than `creaseAngle` degrees.
TriMesh referenceInput(const std::string& objFile, double creaseAngle) {
  loopref::ObjTriangles obj = readObjTriangles(objFile);
  TriMesh m = obj.mesh;
  HalfEdges he(m);
  auto normal = [&](int face) {
    const Tri& f = m.faces[face];
    return cross(sub(m.points[f[1]], m.points[f[0]]), sub(m.points[f[2]], m.points[f[0]]));
  };
  for (int h = 0; h < static_cast<int>(he.origin.size()); ++h) {
    int t = he.twin[h];
    if (t < 0) continue;
    Vec n0 = normal(h / 3), n1 = normal(t / 3);
    double angle = std::atan2(norm(cross(n0, n1)), dot(n0, n1)) * 180 / std::numbers::pi;
    if (obj.group[h / 3] != obj.group[t / 3] || angle > creaseAngle + 1e-7)
      if (h < t) m.creases.push_back({he.origin[h], he.target(h)});
  }
  return m;
}

// ---- Comparing ------------------------------------------------------------------------------

long eulerCharacteristic(const TriMesh& m) {
  std::set<std::pair<int, int>> edges;
  for (const Tri& f : m.faces)
    for (int i = 0; i < 3; ++i) edges.insert(undirected(f[i], f[(i + 1) % 3]));
  return static_cast<long>(m.points.size()) - static_cast<long>(edges.size()) + static_cast<long>(m.faces.size());
}

// The vertex of `m` within 1e-12 of p (-1: none); fails when two are that close.
int vertexAt(const TriMesh& m, Vec p) {
  int found = -1;
  for (size_t i = 0; i < m.points.size(); ++i) {
    if (distance(m.points[i], p) <= 1e-12) {
      EXPECT_EQ(found, -1) << "two vertices at one position";
      found = static_cast<int>(i);
    }
  }
  return found;
}

// Boundary edges of a mesh, as (a, b) with the face on the left.
std::vector<std::pair<int, int>> boundaryEdges(const TriMesh& m) {
  HalfEdges he(m);
  std::vector<std::pair<int, int>> out;
  for (int h = 0; h < static_cast<int>(he.origin.size()); ++h)
    if (he.twin[h] < 0) out.push_back({he.origin[h], he.target(h)});
  return out;
}

class LoopSubdivision : public ScriptTest {
 protected:
  // The scriptal with `mesh`, `creaseAngle` and `steps` set, run `steps` steps; the OBJ export
  // of each step.
  std::vector<TriMesh> runScriptal(const std::string& mesh, double creaseAngle, int steps) {
    runtime().load(kScriptal);
    runtime().setVariable("mesh", "obj/" + mesh);
    runtime().setVariable("creaseAngle", std::to_string(creaseAngle));
    runtime().setVariable("steps", std::to_string(steps));
    std::vector<TriMesh> meshes;
    for (int k = 1; k <= steps; ++k) {
      step();
      lastObj_ = renderObj(scene_);
      meshes.push_back(parseObjTriangles(lastObj_).mesh);
    }
    return meshes;
  }

  void expectMatchesReference(const std::string& mesh, double creaseAngle, int steps) {
    TriMesh reference = referenceInput(kObjFolder + mesh, creaseAngle);
    long euler = eulerCharacteristic(reference);
    size_t faces = reference.faces.size();
    std::vector<TriMesh> got = runScriptal(mesh, creaseAngle, steps);
    for (int k = 1; k <= steps; ++k) {
      SCOPED_TRACE(mesh + ", step " + std::to_string(k));
      reference = subdivide(reference);
      faces *= 4;
      const TriMesh& m = got[k - 1];
      EXPECT_EQ(m.faces.size(), faces);
      EXPECT_EQ(eulerCharacteristic(m), euler);
      // Every vertex at a reference position (to 1e-12, one to one), the same faces and winding.
      EXPECT_EQ(loopref::meshDifference(m, reference, 1e-12), "");
    }
  }

  std::string lastObj_;
};

TEST_F(LoopSubdivision, OpenCubeMatchesTheHalfEdgeReference) { expectMatchesReference("cubeNoTop.obj", 180, 3); }
TEST_F(LoopSubdivision, OpenCubeWithCreasesMatchesTheHalfEdgeReference) {
  expectMatchesReference("cubeNoTop.obj", 60, 3);
}
TEST_F(LoopSubdivision, IcosahedronMatchesTheHalfEdgeReference) { expectMatchesReference("icosahedron.obj", 60, 3); }
TEST_F(LoopSubdivision, CreasedCubeMatchesTheHalfEdgeReference) { expectMatchesReference("cube.obj", 180, 2); }

// The boundary rules, checked on the scriptal's own output step by step: each boundary edge
// a–b of step k-1 has its new vertex at (a + b) / 2 on the boundary of step k, and each
// boundary vertex v (between boundary neighbours a, b) moves to 3/4 v + 1/8 (a + b).
TEST_F(LoopSubdivision, BoundaryVerticesFollowTheBoundaryRules) {
  TriMesh previous = readObjTriangles(kObjFolder + "cubeNoTop.obj").mesh;
  std::vector<TriMesh> got = runScriptal("cubeNoTop.obj", 180, 3);
  for (const TriMesh& m : got) {
    std::set<int> boundaryNow;
    for (auto [a, b] : boundaryEdges(m)) boundaryNow.insert(a), boundaryNow.insert(b);
    std::map<int, std::vector<int>> around;  // boundary neighbours in the previous step
    auto edges = boundaryEdges(previous);
    EXPECT_EQ(boundaryEdges(m).size(), 2 * edges.size());
    for (auto [a, b] : edges) {
      around[a].push_back(b);
      around[b].push_back(a);
      int mid = vertexAt(m, scale(0.5, add(previous.points[a], previous.points[b])));
      EXPECT_GE(mid, 0) << "no vertex at the middle of boundary edge " << a << "-" << b;
      EXPECT_TRUE(boundaryNow.contains(mid));
    }
    for (const auto& [v, ab] : around) {
      ASSERT_EQ(ab.size(), 2u);
      Vec expected = add(scale(0.75, previous.points[v]),
                         scale(0.125, add(previous.points[ab[0]], previous.points[ab[1]])));
      int moved = vertexAt(m, expected);
      EXPECT_GE(moved, 0) << "boundary vertex " << v << " did not follow the 1/8-3/4-1/8 rule";
      EXPECT_TRUE(boundaryNow.contains(moved));
      EXPECT_EQ(m.points[std::max(moved, 0)][2], 1.0) << "the rim stays in the plane z = 1";
    }
    previous = m;
  }
}

// With the cube's edges as creases, the rim corners (two boundary edges and a crease) are
// corners and stay where they are; the bottom corners (three creases) too.
TEST_F(LoopSubdivision, CornersStayFixed) {
  std::vector<TriMesh> got = runScriptal("cubeNoTop.obj", 60, 3);
  for (double x : {-1.0, 1.0})
    for (double y : {-1.0, 1.0})
      for (double z : {-1.0, 1.0}) EXPECT_GE(vertexAt(got.back(), {x, y, z}), 0) << x << " " << y << " " << z;
}

TEST_F(LoopSubdivision, TheExportIsDeterministic) {
  runScriptal("icosahedron.obj", 60, 2);
  std::string first = lastObj_;
  start();
  scene_ = Scene();
  runScriptal("icosahedron.obj", 60, 2);
  EXPECT_EQ(lastObj_, first);
}

// The command line: `deco run scriptals/paper/loop-subdivision.js --set steps=3 -o
// cube.obj` writes the subdivided open cube, the same bytes on every run and as the runtime's
// own export of the same steps.
TEST_F(LoopSubdivision, TheCommandLineWritesTheSubdividedMesh) {
  std::vector<TriMesh> steps = runScriptal("cubeNoTop.obj", 180, 3);
  for (const char* name : {"cube1.obj", "cube2.obj"}) {
    std::string command = "'" DECO_BINARY "' run '" + kScriptal + "' --set steps=3 -q -o '" + path(name) + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  std::string written = readText(path("cube1.obj"));
  EXPECT_EQ(written, readText(path("cube2.obj")));
  EXPECT_EQ(written, lastObj_);
  EXPECT_EQ(parseObjTriangles(written).mesh.faces.size(), 640u);
}

// ---- MeshLoader from a scriptal ----------------------------------------------------------------

class MeshLoaderScript : public ScriptTest {
 protected:
  void loadMesh(const std::string& file, const std::string& options = "") {
    std::filesystem::copy_file(kObjFolder + file, path(file));
    load("mesh.js",
         "function Vertex(pos) { this.pos = pos }\n"
         "Engine.loadUserObject('MeshLoader');\n"
         "var vs = MeshLoader.load('" + file + "', 'Vertex', Engine, Topology" + options + ");\n"
         "function ids(list) { return list.map(function (v) { return vs.indexOf(v) }).join(' ') }\n");
  }
};

// Around every vertex of the (convex) open cube, consecutive ring neighbours q, r make a
// triangle (v, q, r) whose normal points out of the cube: the rings run counter-clockwise seen
// from outside. A boundary vertex's fan starts and ends at its boundary neighbours.
TEST_F(MeshLoaderScript, RingsRunCounterClockwiseSeenFromOutside) {
  loadMesh("cubeNoTop.obj");
  ASSERT_EQ(number("vs.length"), 8);
  TriMesh cube = readObjTriangles(kObjFolder + "cubeNoTop.obj").mesh;
  for (int v = 0; v < 8; ++v) {
    SCOPED_TRACE("vertex " + std::to_string(v + 1));
    std::istringstream ring(eval("ids(Topology.getAll(vs[" + std::to_string(v) + "], 'vertex'))"));
    std::vector<int> r;
    for (int q; ring >> q;) r.push_back(q);
    std::istringstream boundary(eval("ids(Topology.getAll(vs[" + std::to_string(v) + "], 'boundary'))"));
    std::vector<int> b;
    for (int q; boundary >> q;) b.push_back(q);
    bool rim = cube.points[v][2] == 1;
    ASSERT_GE(r.size(), 3u);
    if (rim) EXPECT_EQ(b, (std::vector<int>{r.front(), r.back()}));
    else EXPECT_TRUE(b.empty());
    size_t pairs = rim ? r.size() - 1 : r.size();
    for (size_t i = 0; i < pairs; ++i) {
      Vec p = cube.points[v], q = cube.points[r[i]], s = cube.points[r[(i + 1) % r.size()]];
      EXPECT_GT(dot(cross(sub(q, p), sub(s, p)), p), 0) << "neighbours " << r[i] + 1 << ", " << r[(i + 1) % r.size()] + 1;
    }
    // Positions are the file's.
    EXPECT_EQ(eval("vs[" + std::to_string(v) + "].pos.x + ' ' + vs[" + std::to_string(v) + "].pos.z"),
              std::to_string(static_cast<int>(cube.points[v][0])) + " " + std::to_string(static_cast<int>(cube.points[v][2])));
  }
  // Crease neighbours at 60°: the cube edges of vertex 1 (bottom corner) in ring order.
  EXPECT_EQ(eval("ids(Topology.getAll(vs[0], 'crease'))"), "1 4 3");
  EXPECT_EQ(eval("Topology.isConnected(vs[4], 'crease', vs[0])"), "true");
  EXPECT_EQ(eval("Topology.isConnected(vs[4], 'crease', vs[5])"), "false");  // a boundary edge
}

TEST_F(MeshLoaderScript, OptionsAndObjectNames) {
  loadMesh("cubeNoTop.obj", ", { creaseAngle: 180 }");
  EXPECT_EQ(eval("ids(Topology.getAll(vs[0], 'crease'))"), "");
  run("var other = Engine.loadUserObject('MeshLoader', 'Meshes');");
  EXPECT_EQ(eval("other === Meshes && other !== MeshLoader && typeof Meshes.load"), "function");
}

TEST_F(MeshLoaderScript, ErrorsNameTheFileTheLineOrTheVertex) {
  // Loaded as a scriptal, so that file names resolve relative to it.
  auto error = [&](const std::string& call) {
    return failure<ScriptError>([&] {
      load("call.js", "function Vertex(pos) { this.pos = pos }\nEngine.loadUserObject('MeshLoader');\n" + call);
    });
  };
  EXPECT_NE(error("MeshLoader.load('missing.obj', 'Vertex', Engine, Topology)")
                .find("MeshLoader.load(\"missing.obj\"): " + path("missing.obj") + " does not exist"),
            std::string::npos);
  write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1\n");
  EXPECT_NE(error("MeshLoader.load('bad.obj', 'Vertex', Engine, Topology)")
                .find(path("bad.obj") + ":3: parse error: a vertex (v) needs three numbers x y z"),
            std::string::npos);
  write("bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 1 0\nv 2 2 0\nf 1 2 3\nf 3 4 5\n");
  EXPECT_NE(error("MeshLoader.load('bowtie.obj', 'Vertex', Engine, Topology)").find("vertex 3 is non-manifold"),
            std::string::npos);
  write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_NE(error("MeshLoader.load('flat.obj', 'Vertex', Engine, Topology)").find(path("flat.obj") + ":4: degenerate face"),
            std::string::npos);
  EXPECT_NE(error("MeshLoader.load('flat.obj', 'Vertx', Engine, Topology)")
                .find("MeshLoader.load: there is no global constructor named \"Vertx\""),
            std::string::npos);
  EXPECT_NE(error("MeshLoader.load('flat.obj', 'Vertex', Engine)").find("expected (file, constructorName, engine, topology[, options])"),
            std::string::npos);
  EXPECT_NE(error("MeshLoader.load('flat.obj', 'Vertex', Engine, Topology, { angle: 3 })")
                .find("unknown option \"angle\""),
            std::string::npos);
  EXPECT_NE(error("MeshLoader.load('flat.obj', 'Vertex', Engine, Topology, { creaseAngle: -1 })")
                .find("creaseAngle must be a number of degrees between 0 and 180"),
            std::string::npos);
  EXPECT_NE(error("Engine.loadUserObject('Stroker')").find("unknown user object \"Stroker\" (this host has: MeshLoader)"),
            std::string::npos);
  EXPECT_EQ(engine().moduleCount(), 0u) << "a failed load adds no modules";
}

}  // namespace
}  // namespace deco::test
