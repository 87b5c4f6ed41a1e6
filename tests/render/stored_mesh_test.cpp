// The mesh store (render/stored_mesh.h): a mesh drawn into a CommandList is kept once in its mesh
// table and named by index, lists appended from it and the Tee's two sides share that one mesh,
// an index not in the table is refused, and a released mesh's storage is reused.
#include <gtest/gtest.h>

#include <vector>

#include "render/command_list.h"
#include "render/tee.h"

#include "square_mesh.h"

namespace deco::test {
namespace {

TEST(StoredMesh, AppendedListsReferenceTheMeshNotItsVertices) {
  SquareMesh quad;
  CommandList drawn, frame;
  Recorder(drawn).mesh(quad.view());
  Recorder(frame).mesh(quad.view());  // the frame has a mesh of its own already
  ASSERT_EQ(drawn.meshes.size(), 1u);
  frame.appendCalls(drawn.data, drawn.strings, drawn.meshes);
  ASSERT_EQ(frame.meshes.size(), 2u);
  EXPECT_EQ(frame.meshes[1], drawn.meshes[0]);  // the same object
  EXPECT_NE(frame.meshes[0], drawn.meshes[0]);
  EXPECT_EQ(frame.data, (std::vector<double>{22, 0, 22, 1}));  // re-indexed into the frame's table

  // Replayed, the mesh's own storage is drawn.
  struct Seen : Recorder {
    using Recorder::Recorder;
    void mesh(const MeshView& m) override { positions.push_back(m.positions.data()); }
    std::vector<const Vector3*> positions;
  };
  CommandList sink;
  Seen seen(sink);
  replay(frame, seen);
  ASSERT_EQ(seen.positions.size(), 2u);
  EXPECT_EQ(seen.positions[1], drawn.meshes[0]->positions.data());
}

TEST(StoredMesh, AnIndexNotInTheTableIsRefused) {
  SquareMesh quad;
  CommandList drawn, target;
  Recorder(drawn).mesh(quad.view());
  std::vector<std::string> strings{"x"};
  EXPECT_THROW(target.appendCalls(std::vector<double>{22, 1}, strings, drawn.meshes), CommandStreamError);
  EXPECT_THROW(target.appendCalls(std::vector<double>{22, 0.5}, strings, drawn.meshes), CommandStreamError);
  EXPECT_THROW(target.appendCalls(std::vector<double>{22}, strings, drawn.meshes), CommandStreamError);  // cut short
}

// The engine draws a module through a Tee into the frame and its saved calls: one mesh for both.
TEST(StoredMesh, BothSidesOfATeeShareOneMesh) {
  SquareMesh quad;
  CommandList first, second;
  Recorder a(first), b(second);
  Tee tee(a, b);
  tee.mesh(quad.view());
  ASSERT_EQ(first.meshes.size(), 1u);
  ASSERT_EQ(second.meshes.size(), 1u);
  EXPECT_EQ(first.meshes[0], second.meshes[0]);
  EXPECT_EQ(first.meshes[0]->positions, quad.positions);
}

TEST(StoredMesh, AReleasedMeshsStorageIsReused) {
  std::shared_ptr<StoredMesh> mesh = newStoredMesh();
  mesh->positions.resize(5000);
  mesh->triangles.resize(300);
  const Vector3* storage = mesh->positions.data();
  uint64_t serial = mesh->serial;
  mesh.reset();
  std::shared_ptr<StoredMesh> next = newStoredMesh();
  EXPECT_TRUE(next->positions.empty());
  EXPECT_TRUE(next->triangles.empty());
  EXPECT_GE(next->positions.capacity(), 5000u);
  EXPECT_EQ(next->positions.data(), storage);
  EXPECT_NE(next->serial, serial);  // another mesh
}

}  // namespace
}  // namespace deco
