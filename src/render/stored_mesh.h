// StoredMesh: a mesh of the command stream's mesh store. A CommandList (render/command_list.h)
// keeps each mesh drawn into it once, shared and immutable, in its table `meshes`, and an Op::Mesh
// names it by its index there: the frame and a module's saved calls, and every list appended from
// them, hold one mesh, not copies of its vertices. A mesh is made with newStoredMesh and filled
// (a tessellator writes straight into it) before it is shared. The storage of a mesh that no list
// holds any more is recycled by the next newStoredMesh (up to kRecycledMeshBytes are kept), so a
// model redrawn every frame allocates no fresh memory for its meshes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/triangle_mesh.h"

namespace deco {

struct StoredMesh : TriangleMesh {
  uint64_t serial = 0;  // unique in the process (a recycled mesh gets a new one): which mesh it is
};

using MeshRef = std::shared_ptr<const StoredMesh>;

// The most bytes of released meshes' storage kept for newStoredMesh to reuse.
inline constexpr size_t kRecycledMeshBytes = size_t{256} << 20;

// An empty mesh with a new serial, in the storage of a released one when there is one (its
// vectors empty, their capacity kept). Thread-safe.
std::shared_ptr<StoredMesh> newStoredMesh();

}  // namespace deco
