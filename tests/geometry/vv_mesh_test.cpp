// ObjMesh and VvMesh: reading OBJ files (tinyobjloader plus our checks) and building the
// vertex-vertex rings, boundary and crease connections that MeshLoader hands to scriptals.
#include "geometry/vv_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace deco::test {
namespace {

const std::string kObjFolder = std::string(DECO_SOURCE_DIR) + "/scriptals/paper/obj/";

std::string errorOf(const std::string& text, const VvOptions& options = {}) {
  try {
    buildVvMesh(parseObj(text, "mesh.obj"), options);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "(no error)";
}

// Every triangle (a, b, c) is seen counter-clockwise from a: in a's ring c follows b.
void expectRingsFollowFaces(const VvMesh& vv) {
  for (const auto& t : vv.triangles) {
    for (int i = 0; i < 3; ++i) {
      uint32_t a = t[i], b = t[(i + 1) % 3], c = t[(i + 2) % 3];
      const auto& ring = vv.vertex[a];
      auto at = std::find(ring.begin(), ring.end(), b);
      ASSERT_NE(at, ring.end()) << "vertex " << a << " lacks neighbour " << b;
      ++at;
      if (at == ring.end()) {
        // Only a closed ring goes on from its last neighbour to its first.
        ASSERT_TRUE(vv.boundary[a].empty()) << "around vertex " << a << " the face steps over the open end of the fan";
        at = ring.begin();
      }
      EXPECT_EQ(*at, c) << "around vertex " << a;
    }
  }
}

// Every edge, interior or boundary, is in the rings of both its ends.
size_t edgeCount(const VvMesh& vv) {
  size_t directed = 0;
  for (const auto& ring : vv.vertex) directed += ring.size();
  EXPECT_EQ(directed % 2, 0u);
  return directed / 2;
}

TEST(VvMesh, OpenCubeRingsBoundaryAndCreases) {
  VvMesh vv = buildVvMesh(readObj(kObjFolder + "cubeNoTop.obj"));
  ASSERT_EQ(vv.positions.size(), 8u);
  EXPECT_EQ(vv.triangles.size(), 10u);
  EXPECT_EQ(vv.objIndex, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  expectRingsFollowFaces(vv);
  // V − E + F of a disc.
  EXPECT_EQ(8 - static_cast<long>(edgeCount(vv)) + 10, 1);
  for (uint32_t v = 0; v < 8; ++v) {
    SCOPED_TRACE("vertex " + std::to_string(v + 1));
    bool rim = v >= 4;  // z = 1
    if (!rim) {
      EXPECT_TRUE(vv.boundary[v].empty());
      // A closed ring starts at its smallest neighbour.
      EXPECT_EQ(vv.vertex[v].front(), *std::min_element(vv.vertex[v].begin(), vv.vertex[v].end()));
      continue;
    }
    ASSERT_EQ(vv.boundary[v].size(), 2u);
    EXPECT_EQ(vv.boundary[v][0], vv.vertex[v].front());
    EXPECT_EQ(vv.boundary[v][1], vv.vertex[v].back());
    EXPECT_GE(vv.boundary[v][0], 4u);
    EXPECT_GE(vv.boundary[v][1], 4u);
    // Along the boundary, with the surface on the left: bk → v → b0, so b0's last is v.
    EXPECT_EQ(vv.vertex[vv.boundary[v][0]].back(), v);
    EXPECT_EQ(vv.vertex[vv.boundary[v][1]].front(), v);
  }
  // The rim vertex 5 = (-1, -1, 1): the left face 4 1 5 8 gives the triangles (4 5 8) and
  // (4 1 5), so around 5: 8, 4, 1; the front face 1 2 6 5 gives (1 6 5): then 6.
  EXPECT_EQ(vv.vertex[4], (std::vector<uint32_t>{7, 3, 0, 5}));
  EXPECT_EQ(vv.boundary[4], (std::vector<uint32_t>{7, 5}));
  // 90° between side faces and the bottom: the cube's edges are creases at 60°, the quads'
  // diagonals are not, and boundary edges never are.
  EXPECT_EQ(vv.crease[4], (std::vector<uint32_t>{0}));
  // Vertex 1's ring is 2 6 5 4 3 (1-based); its cube edges go to 2, 5 and 4, in that order.
  EXPECT_EQ(vv.vertex[0], (std::vector<uint32_t>{1, 5, 4, 3, 2}));
  EXPECT_EQ(vv.crease[0], (std::vector<uint32_t>{1, 4, 3}));
  VvMesh smooth = buildVvMesh(readObj(kObjFolder + "cubeNoTop.obj"), {.creaseAngleDegrees = 90});
  for (const auto& c : smooth.crease) EXPECT_TRUE(c.empty());
}

TEST(VvMesh, ClosedCubeCreasesFromSmoothingGroups) {
  VvMesh vv = buildVvMesh(readObj(kObjFolder + "cube.obj"), {.creaseAngleDegrees = 180});
  ASSERT_EQ(vv.positions.size(), 8u);
  expectRingsFollowFaces(vv);
  EXPECT_EQ(8 - static_cast<long>(edgeCount(vv)) + static_cast<long>(vv.triangles.size()), 2);
  for (uint32_t v = 0; v < 8; ++v) {
    EXPECT_TRUE(vv.boundary[v].empty());
    EXPECT_EQ(vv.crease[v].size(), 3u) << "vertex " << v + 1;
  }
}

TEST(VvMesh, IcosahedronIsSmoothAndClosed) {
  VvMesh vv = buildVvMesh(readObj(kObjFolder + "icosahedron.obj"));
  ASSERT_EQ(vv.positions.size(), 12u);
  EXPECT_EQ(vv.triangles.size(), 20u);
  expectRingsFollowFaces(vv);
  EXPECT_EQ(12 - static_cast<long>(edgeCount(vv)) + 20, 2);
  for (uint32_t v = 0; v < 12; ++v) {
    EXPECT_EQ(vv.vertex[v].size(), 5u);
    EXPECT_TRUE(vv.boundary[v].empty());
    EXPECT_TRUE(vv.crease[v].empty());
  }
  // At 30° every edge of it is a crease.
  VvMesh sharp = buildVvMesh(readObj(kObjFolder + "icosahedron.obj"), {.creaseAngleDegrees = 30});
  for (uint32_t v = 0; v < 12; ++v) EXPECT_EQ(sharp.crease[v], sharp.vertex[v]);
}

TEST(ObjMesh, ReadsPolygonsSmoothingGroupsAndRelativeIndices) {
  ObjMesh mesh = parseObj(
      "# a pentagon and a triangle\n"
      "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.5 0\nv -0.5 1 0\n"
      "v 7 7 7\n"            // on no face
      "v 1.5 -0.5 0\n"
      "s 3\n"
      "f 1/1/1 2//1 3 4 5\n"
      "s off\n"
      "f -6 -1 -5\n",
      "p.obj");
  ASSERT_EQ(mesh.faces.size(), 2u);
  EXPECT_EQ(mesh.faces[0].vertices, (std::vector<uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(mesh.faces[0].smoothingGroup, 3u);
  EXPECT_EQ(mesh.faces[0].line, 10);
  EXPECT_EQ(mesh.faces[1].vertices, (std::vector<uint32_t>{1, 6, 2}));
  EXPECT_EQ(mesh.faces[1].smoothingGroup, 0u);
  EXPECT_EQ(mesh.faces[1].line, 12);

  VvMesh vv = buildVvMesh(mesh);
  // The pentagon becomes a fan from its first vertex; vertex 6 is on no face.
  EXPECT_EQ(vv.objIndex, (std::vector<uint32_t>{0, 1, 2, 3, 4, 6}));
  ASSERT_EQ(vv.triangles.size(), 4u);
  EXPECT_EQ(vv.triangles[0], (std::array<uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(vv.triangles[1], (std::array<uint32_t, 3>{0, 2, 3}));
  EXPECT_EQ(vv.triangles[2], (std::array<uint32_t, 3>{0, 3, 4}));
  EXPECT_EQ(vv.triangles[3], (std::array<uint32_t, 3>{1, 5, 2}));
  expectRingsFollowFaces(vv);
  // Edge 2–3 joins smoothing groups 3 and 0: a crease, though the faces are coplanar.
  EXPECT_EQ(vv.crease[1], (std::vector<uint32_t>{2}));
  EXPECT_EQ(vv.crease[2], (std::vector<uint32_t>{1}));
}

TEST(ObjMesh, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0\n"), "mesh.obj:2: parse error: a vertex (v) needs three numbers x y z");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 nan 0\n"), "mesh.obj:2: parse error: a vertex (v) needs three numbers x y z");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 zero\n"), "mesh.obj:2: parse error: a vertex (v) needs three numbers x y z");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"), "mesh.obj:4: degenerate face: fewer than three vertices");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 0 3\n"),
            "mesh.obj:5: parse error: \"0\" is not a vertex reference (1-based, or negative)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n"),
            "mesh.obj:4: parse error: \"two\" is not a vertex reference (1-based, or negative)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 9\n"),
            "mesh.obj:5: the face names a vertex that does not exist (the file has 3 vertices)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"),
            "mesh.obj:4: the face names a vertex that does not exist (the file has 3 vertices)");
  std::string missing = kObjFolder + "no-such-mesh.obj";
  try {
    readObj(missing);
    FAIL() << "no error";
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read the OBJ file: No such file or directory");
  }
}

TEST(VvMesh, ErrorsNameTheVertexOrFace) {
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  EXPECT_EQ(errorOf(square + "f 1 2 3 2\n"), "mesh.obj:5: degenerate face: vertex 2 appears twice");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"),
            "mesh.obj:4: degenerate face: the triangle of vertex 1, vertex 2 and vertex 3 has no area");
  // Three triangles on the edge 1–2.
  EXPECT_EQ(errorOf(square + "v 0 0 1\nv 0 0 -1\nf 1 2 3\nf 2 1 5\nf 1 2 6\n"),
            "mesh.obj: non-manifold edge between vertex 1 and vertex 2: it lies on more than two faces "
            "(lines 7, 8 and 9)");
  EXPECT_EQ(errorOf(square + "f 1 2 3\nf 2 3 4\n"),
            "mesh.obj: the faces on lines 5 and 6 run the same way along the edge between vertex 2 and vertex 3 "
            "(inconsistently oriented, or a non-manifold edge)");
  // Two triangles that touch at vertex 3 only: a bow tie.
  EXPECT_EQ(errorOf(square + "v 2 1 0\nv 2 2 0\nf 1 2 3\nf 3 5 6\n"),
            "mesh.obj: vertex 3 is non-manifold: its faces form more than one fan around it "
            "(2 of its 4 neighbours lie on one fan)");
  EXPECT_EQ(errorOf(square + "f 1 2 3\n", {.creaseAngleDegrees = 200}),
            "mesh.obj: creaseAngle 200.000000 is not between 0 and 180 degrees");
}

}  // namespace
}  // namespace deco::test
