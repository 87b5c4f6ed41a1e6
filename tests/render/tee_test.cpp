// Tee (render/tee.h): every RenderAPI call reaches both sides — the engine draws a module through
// it into the frame and into the module's saved calls, so a call it dropped (meshes, lights and
// materials once were) vanished from the frame and from every later replay.
#include <gtest/gtest.h>

#include <vector>

#include "render/command_list.h"
#include "render/tee.h"

namespace deco::test {
namespace {

void drawEverything(RenderAPI& api) {
  api.line({0, 0, 0}, {1, 1, 0});
  api.circle({0, 0, 0}, 2);
  api.point({1, 2, 3});
  api.polygon(std::vector<Vector3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  std::vector<Vector3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, normals(3, Vector3{0, 0, 1});
  std::vector<uint32_t> triangles = {0, 1, 2};
  api.mesh({positions, normals, triangles});
  api.light(1, Light{.position = {1, 0, 0, 0}});
  Material gold;
  gold.diffuse = {0.9, 0.7, 0.2, 1};
  api.material(MaterialFace::Front, gold);
  api.material(MaterialFace::Back, std::nullopt);
  api.arc(1, 90);
  api.bezier({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, 0, 1);
  api.pushMatrix();
  api.multMatrix(Frame::rotation(30, {0, 0, 1}));
  api.translate({1, 2, 3});
  api.popMatrix();
  api.loadIdentity();
  api.color(ColorKind::Fill, {1, 0, 0, 1});
  api.lineWidth(3);
  api.setParameter(5, 7);
  api.beginInstance("leaf");
  api.endInstance();
  api.drawInstance("leaf");
  api.image(4);
  api.beginModule(9);
  api.endModule();
}

TEST(Tee, EveryCallReachesBothSides) {
  CommandList direct, first, second;
  Recorder r(direct), a(first), b(second);
  drawEverything(r);
  Tee tee(a, b);
  drawEverything(tee);
  EXPECT_EQ(first.data, direct.data);
  EXPECT_EQ(second.data, direct.data);
  EXPECT_EQ(second.strings, direct.strings);
}

}  // namespace
}  // namespace deco::test
