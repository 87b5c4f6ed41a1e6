// The glTF target (render/gltf_target.h), read back with tinygltf: meshes keep their normals and
// indices, instances are nodes sharing one mesh (a sheared transform is applied to the vertices
// instead), polygons become triangle fans, materials and lights are written as the header says,
// and .glb is the binary container. The Khronos validator checks whole scriptals (ctest
// gltf.validate, tests/render/gltf-validate.mjs).
#include "render/gltf_target.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "render/scene.h"

namespace deco::test {
namespace {

tinygltf::Model parse(const std::string& text) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  bool ok = text.starts_with("glTF")
                ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(text.data()),
                                              static_cast<unsigned>(text.size()))
                : loader.LoadASCIIFromString(&model, &err, &warn, text.data(), static_cast<unsigned>(text.size()), "");
  EXPECT_TRUE(ok) << err;
  return model;
}

struct Triangle {
  std::vector<Vector3> positions{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  std::vector<Vector3> normals{3, Vector3{0, 0, 1}};
  std::vector<uint32_t> triangles{0, 1, 2};
  MeshView view() const { return {positions, normals, triangles}; }
};

// The nodes that draw `mesh`.
size_t nodesOf(const tinygltf::Model& m, int mesh) {
  size_t n = 0;
  for (const auto& node : m.nodes) n += node.mesh == mesh;
  return n;
}

TEST(GltfTarget, InstancesShareOneMesh) {
  Scene scene;
  SceneRecorder r(scene);
  Triangle t;
  r.beginInstance("leaf");
  r.mesh(t.view());
  r.endInstance();
  for (double x : {2.0, 4.0}) {
    r.pushMatrix();
    r.multMatrix(Frame::translation({x, 0, 0}) * Frame::rotation(90, {0, 0, 1}));
    r.drawInstance("leaf");
    r.popMatrix();
  }
  tinygltf::Model m = parse(renderGltf(scene));
  ASSERT_EQ(m.meshes.size(), 1u);
  EXPECT_EQ(nodesOf(m, 0), 3u);  // the definition drawn once, and twice more
  size_t named = 0;
  for (const auto& node : m.nodes) named += node.name == "leaf";
  EXPECT_EQ(named, 3u);
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.scenes[0].nodes.size(), 3u);
  const tinygltf::Primitive& p = m.meshes[0].primitives[0];
  EXPECT_EQ(m.accessors[static_cast<size_t>(p.indices)].count, 3u);
  EXPECT_EQ(m.accessors[static_cast<size_t>(p.attributes.at("NORMAL"))].count, 3u);
  EXPECT_EQ(m.accessors[static_cast<size_t>(p.attributes.at("POSITION"))].maxValues, (std::vector<double>{1, 1, 0}));
}

TEST(GltfTarget, AShearIsAppliedToTheVertices) {
  Scene scene;
  SceneRecorder r(scene);
  Triangle t;
  Frame shear;
  shear.heading = {1, 1, 0};  // not translation × rotation × scale
  r.multMatrix(shear);
  r.mesh(t.view());
  r.mesh(t.view());
  tinygltf::Model m = parse(renderGltf(scene));
  ASSERT_EQ(m.meshes.size(), 2u);
  for (const auto& node : m.nodes) EXPECT_TRUE(node.matrix.empty());
  const auto& positions = m.accessors[static_cast<size_t>(m.meshes[0].primitives[0].attributes.at("POSITION"))];
  EXPECT_EQ(positions.maxValues, (std::vector<double>{1, 1, 0}));  // (0, 1) went to (1, 1)
}

TEST(GltfTarget, PolygonsMaterialsAndLights) {
  Scene scene;
  SceneRecorder r(scene);
  Light sun;
  sun.position = {0, 1, 0, 0};
  sun.diffuse = {1, 0.5, 0.25, 1};
  r.light(2, sun);
  r.color(ColorKind::Fill, {0, 0, 1, 1});
  r.polygon(std::vector<Vector3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  r.polygon(std::vector<Vector3>{{2, 0, 0}, {3, 0, 0}, {3, 1, 0}});  // the same run: one mesh
  Material glass;
  glass.diffuse = {0.5, 0.5, 1, 0.4};
  glass.shininess = 126;
  r.material(MaterialFace::FrontAndBack, glass);
  Triangle t;
  r.mesh(t.view());
  tinygltf::Model m = parse(renderGltf(scene));
  ASSERT_EQ(m.meshes.size(), 2u);
  EXPECT_EQ(m.accessors[static_cast<size_t>(m.meshes[0].primitives[0].indices)].count, 3u * 3);  // 2 + 1 triangles
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0, 0, 1, 1}));
  EXPECT_FALSE(m.materials[0].doubleSided);
  EXPECT_EQ(m.materials[1].alphaMode, "BLEND");
  EXPECT_TRUE(m.materials[1].doubleSided);
  EXPECT_NEAR(m.materials[1].pbrMetallicRoughness.roughnessFactor, 0.125, 1e-12);
  EXPECT_EQ(m.materials[1].extras.Get("shininess").GetNumberAsDouble(), 126);
  ASSERT_EQ(m.lights.size(), 1u);
  EXPECT_EQ(m.lights[0].type, "directional");
  EXPECT_EQ(m.lights[0].color, (std::vector<double>{1, 0.5, 0.25}));
  EXPECT_NE(std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_lights_punctual"), m.extensionsUsed.end());
  const tinygltf::Node& node = m.nodes.back();
  ASSERT_EQ(node.matrix.size(), 16u);
  // Its -z shines down: z is the direction the light comes from, +y.
  EXPECT_NEAR(node.matrix[9], 1, 1e-12);
}

TEST(GltfTarget, BinaryAndEmpty) {
  Scene scene;
  SceneRecorder r(scene);
  Triangle t;
  r.mesh(t.view());
  std::string glb = renderGltf(scene, {.binary = true});
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(parse(glb).meshes.size(), 1u);
  EXPECT_EQ(renderGltf(scene), renderGltf(scene));  // the same bytes
  Scene empty;
  tinygltf::Model m = parse(renderGltf(empty));
  EXPECT_TRUE(m.meshes.empty());
  EXPECT_TRUE(m.buffers.empty());
  EXPECT_TRUE(m.scenes.empty());
}

}  // namespace
}  // namespace deco::test
