// TriangleMesh: a triangle mesh as the tessellators make it and the command stream stores it
// (render/stored_mesh.h): per vertex a position and a unit normal, and the triangles as three
// vertex indices each, counter-clockwise seen from the front (the side the normals point to).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vector.h"

namespace deco {

struct TriangleMesh {
  std::vector<Vector3> positions, normals;
  std::vector<uint32_t> triangles;  // three vertex indices each
  size_t strips = 0;                // made of triangle strips (a generalized cylinder): N; else 0
  size_t stripTriangles = 0;        // the triangles of each strip
};

}  // namespace deco
