// A unit square in the z = 0 plane facing +z, as a two-triangle mesh: the mesh the render tests
// draw (tests/render/mesh_ops_test.cpp, stored_mesh_test.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "render/render_api.h"

namespace deco::test {

struct SquareMesh {
  std::vector<Vector3> positions{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<Vector3> normals{4, Vector3{0, 0, 1}};
  std::vector<uint32_t> triangles{0, 1, 2, 0, 2, 3};
  MeshView view() const { return {positions, normals, triangles}; }
};

}  // namespace deco::test
