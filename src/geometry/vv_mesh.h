// VvMesh: an OBJ mesh as a vertex-vertex structure (paper Section 9.1.2, Smith et al. 2003):
// each vertex with the ordered ring of its neighbours, and the edges marked as boundary or
// crease, which a vv-system cannot tell from the rings alone. MeshLoader (mesh_loader.js)
// turns it into modules and Topology connections labelled "vertex", "boundary" and "crease".
//
// Conventions:
// - Polygons are triangulated as fans from their first vertex (v0 vi vi+1), which is right for
//   convex polygons; faces keep the file's winding, counter-clockwise seen from outside.
// - Vertices are the OBJ vertices that lie on a face, in file order; objIndex gives each one's
//   0-based OBJ index. Vertices on no face are left out.
// - vertex[v] is v's ring, counter-clockwise seen from outside: for each triangle (v, a, b)
//   the neighbour b follows a. An interior vertex's ring is a cycle and starts at its
//   neighbour of smallest index. A boundary vertex's ring is an open fan: it starts at the
//   boundary neighbour b0 whose edge v–b0 begins the fan (the triangle (v, b0, b1) exists) and
//   ends at the other boundary neighbour bk; the cyclic step from bk back to b0 crosses the
//   hole and is no face.
// - boundary[v] is empty for an interior vertex, else {b0, bk}: the first and the last of its
//   ring, which are also its neighbours along the boundary in the direction that keeps the
//   surface on the left (bk → v → b0).
// - crease[v] lists, in ring order, the neighbours across crease edges: interior edges whose
//   two faces come from OBJ faces of different smoothing groups or whose face normals differ
//   by more than creaseAngleDegrees. Boundary edges are never creases.
// - Errors (MeshError, naming vertices 1-based as the OBJ does, and faces by line): a face
//   that repeats a vertex or whose triangle has no area (degenerate); an edge on more than two
//   faces or on two faces that run along it the same way (non-manifold or inconsistently
//   oriented); a vertex whose faces form more than one fan (non-manifold vertex).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/obj_mesh.h"

namespace deco {

struct VvOptions {
  double creaseAngleDegrees = 60;  // in [0, 180]; 180 marks no edge by angle
};

struct VvMesh {
  std::vector<uint32_t> objIndex;
  std::vector<Vector3> positions;
  std::vector<std::vector<uint32_t>> vertex, boundary, crease;
  std::vector<std::array<uint32_t, 3>> triangles;  // the triangulation, in VvMesh indices
};

// Throws MeshError (also for a creaseAngleDegrees outside [0, 180]).
VvMesh buildVvMesh(const ObjMesh& mesh, const VvOptions& options = {});

}  // namespace deco
