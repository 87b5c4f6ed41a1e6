// The 3D calls of the display list (render/display_list.h "3D"): Mesh, Light and Material are
// recorded and replayed as they were, malformed ones are refused, lights are the scene's, a
// material is style that an entry drawn out of frame order starts from, and the 2D targets and
// the OBJ/MTL target receive them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/constants.h"
#include "render/command_list.h"
#include "render/display_list.h"
#include "render/lighting.h"
#include "render/obj_target.h"
#include "render/scene.h"
#include "render/svg_target.h"

#include "square_mesh.h"

namespace deco::test {
namespace {

Material red() {
  Material m;
  m.diffuse = {1, 0, 0, 1};
  m.specular = {0.5, 0.5, 0.5, 1};
  m.shininess = 32;
  return m;
}

TEST(MeshOps, RecordAndReplayRoundTrip) {
  CommandList list;
  Recorder r(list);
  SquareMesh square;
  Light light;
  light.position = {1, 2, 3, 1};
  light.attenuation = {1, 0.5, 0.25};
  r.mesh(square.view());
  r.light(3, light);
  r.material(MaterialFace::Back, red());
  r.material(MaterialFace::Front, std::nullopt);
  EXPECT_EQ(list.data.size(), size_t{2 + 18 + 20 + 20});  // the mesh is in the list's table
  EXPECT_EQ(commandLength(list.data, 0), size_t{2});
  ASSERT_EQ(list.meshes.size(), 1u);
  EXPECT_EQ(list.meshes[0]->positions, square.positions);
  EXPECT_EQ(list.meshes[0]->normals, square.normals);
  EXPECT_EQ(list.meshes[0]->triangles, square.triangles);

  CommandList copy;
  Recorder again(copy);
  replay(list, again);
  EXPECT_EQ(copy.data, list.data);
  EXPECT_EQ(copy.meshes, list.meshes);  // the same mesh, not a copy of it
  EXPECT_EQ(again.state().style().materials.back, red());
  EXPECT_FALSE(again.state().style().materials.front.has_value());
}

TEST(MeshOps, MalformedCallsAreRefused) {
  auto replayed = [](std::vector<double> data) {
    CommandList list;
    list.data = CommandData(data);
    CommandList sink;
    Recorder r(sink);
    replay(list, r);
  };
  double mesh = static_cast<double>(Op::Mesh);
  // The list has no mesh: no index names one.
  for (double index : {0.0, -1.0, 0.5, 1e18, std::nan("")}) EXPECT_THROW(replayed({mesh, index}), CommandStreamError);
  EXPECT_THROW(replayed({mesh}), CommandStreamError);  // cut short
  std::vector<double> light(18, 0.0);
  light[0] = static_cast<double>(Op::Light);
  light[1] = kMaxLights;
  EXPECT_THROW(replayed(light), CommandStreamError);
  std::vector<double> material(20, 0.0);
  material[0] = static_cast<double>(Op::Material);
  material[1] = 3;
  EXPECT_THROW(replayed(material), CommandStreamError);
}

TEST(MeshOps, TheLastLightOfEachIndexHoldsUnderItsTransform) {
  Scene scene;
  SceneRecorder r(scene);
  Light sun;
  sun.position = {0, 0, 5, 0};
  r.light(0, sun);
  r.beginModule(1);
  r.multMatrix(Frame::translation({10, 0, 0}) * Frame::scaling({2, 2, 2}));
  Light lamp;
  lamp.position = {1, 0, 0, 1};
  r.light(0, lamp);  // replaces the sun
  r.light(7, sun);
  r.endModule();
  SceneLights lights = sceneLights(scene);
  ASSERT_TRUE(lights[0].has_value());
  EXPECT_EQ(lights[0]->light, lamp);
  EXPECT_EQ(lights[0]->where, (Vector3{12, 0, 0}));
  ASSERT_TRUE(lights[7].has_value());
  EXPECT_EQ(lights[7]->where, (Vector3{0, 0, 1}));  // a direction, unit length
  for (int i = 1; i < 7; ++i) EXPECT_FALSE(lights[static_cast<size_t>(i)].has_value());
}

TEST(MeshOps, FaceMaterialFallsBackToTheFillColour) {
  FaceMaterials none;
  EXPECT_EQ(faceMaterial(none, MaterialFace::Front, {0, 0, 0, 0}), Material{});
  Material fromFill = faceMaterial(none, MaterialFace::Back, {0, 1, 0, 1});
  EXPECT_EQ(fromFill.diffuse, (Color{0, 1, 0, 1}));
  EXPECT_EQ(fromFill.ambient, (Color{0, 1, 0, 1}));
  FaceMaterials both;
  both.set(MaterialFace::FrontAndBack, red());
  EXPECT_EQ(faceMaterial(both, MaterialFace::Back, {}), red());
  both.set(MaterialFace::Front, std::nullopt);
  EXPECT_FALSE(both.front.has_value());
  EXPECT_TRUE(both.back.has_value());
}

// Collects the front material each mesh is drawn with.
class MaterialProbe : public Recorder {
 public:
  explicit MaterialProbe(CommandList& list) : Recorder(list) {}
  void mesh(const MeshView&) override { seen.push_back(state().style().materials.front); }
  std::vector<std::optional<Material>> seen;
};

TEST(MeshOps, AnEntryDrawnOutOfOrderStartsFromItsOwnMaterial) {
  Scene scene;
  SceneRecorder r(scene);
  SquareMesh square;
  r.beginModule(1);
  r.setParameter(k::RenderOrder, k::RenderOnTop);
  r.material(MaterialFace::Front, red());
  r.mesh(square.view());
  r.endModule();
  r.beginModule(2);
  r.mesh(square.view());  // in frame order after module 1: red, even when drawn before it
  r.endModule();
  DisplayList list(scene);
  ASSERT_FALSE(list.inFrameOrder());
  EXPECT_TRUE(list.runs()[list.entries()[0].firstRun].draws);
  CommandList out;
  MaterialProbe probe(out);
  list.draw(probe, {});
  ASSERT_EQ(probe.seen.size(), 2u);
  EXPECT_EQ(probe.seen[0], red());  // module 2, drawn first
  EXPECT_EQ(probe.seen[1], red());
}

TEST(MeshOps, TheSvgTargetDrawsTheTrianglesSeenFromAbove) {
  Scene scene;
  SceneRecorder r(scene);
  SquareMesh square;
  r.color(ColorKind::Fill, {0, 0, 1, 1});
  r.mesh(square.view());
  std::string svg = renderSvg(scene, {});
  size_t paths = 0;
  for (size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++paths;
  EXPECT_EQ(paths, 2u) << svg;
}

TEST(MeshOps, ObjWritesMeshNormalsUnderTheInverseTranspose) {
  Scene scene;
  SceneRecorder r(scene);
  SquareMesh square;
  square.normals.assign(4, Vector3{1, 1, 0} / std::sqrt(2.0));  // not the face's: taken as given
  r.multMatrix(Frame::scaling({2, 1, 1}));
  r.mesh(square.view());
  // (1, 1) / √2 under diag(2, 1, 1): the inverse transpose diag(1/2, 1, 1) gives (1, 2) / √5.
  std::string obj = renderObj(scene);
  EXPECT_EQ(obj.substr(0, obj.find("vn")),
            "# OpenDeco OBJ export: 4 vertices, 2 faces\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\n");
  EXPECT_NE(obj.find("f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"), std::string::npos) << obj;
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(obj.c_str() + obj.find("vn"), "vn %lf %lf %lf", &x, &y, &z), 3);
  EXPECT_NEAR(x, 1 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(y, 2 / std::sqrt(5.0), 1e-15);
  EXPECT_EQ(z, 0);
}

TEST(MeshOps, ObjNamesItsMaterialsInAnMtl) {
  Scene scene;
  SceneRecorder r(scene);
  SquareMesh square;
  r.color(ColorKind::Fill, {0, 1, 0, 1});
  r.polygon(square.positions);  // no material: its fill colour
  r.material(MaterialFace::FrontAndBack, red());
  r.mesh(square.view());
  ObjFiles files = renderObjFiles(scene, {.materialLibrary = "out.mtl"});
  EXPECT_EQ(files.obj.substr(0, files.obj.find('\n', files.obj.find('\n') + 1) + 1),
            "# OpenDeco OBJ export: 4 vertices, 3 faces\nmtllib out.mtl\n");
  EXPECT_NE(files.obj.find("usemtl material0\nf 1 2 3 4\nusemtl material1\nf 1//1 2//1 3//1\n"), std::string::npos)
      << files.obj;
  EXPECT_EQ(files.mtl,
            "# OpenDeco MTL export: 2 materials\n"
            "newmtl material0\nKa 0 1 0\nKd 0 1 0\nKs 0 0 0\nKe 0 0 0\nNs 0\nd 1\nillum 2\n"
            "newmtl material1\nKa 0.2 0.2 0.2\nKd 1 0 0\nKs 0.5 0.5 0.5\nKe 0 0 0\nNs 32\nd 1\nillum 2\n");
  // Without a library name, or without a material in the scene, the OBJ is as it always was.
  EXPECT_EQ(renderObj(scene).find("usemtl"), std::string::npos);
  Scene plain;
  SceneRecorder p(plain);
  p.polygon(square.positions);
  EXPECT_EQ(renderObjFiles(plain, {.materialLibrary = "out.mtl"}).obj,
            "# OpenDeco OBJ export: 4 vertices, 1 faces\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
}

}  // namespace
}  // namespace deco::test
