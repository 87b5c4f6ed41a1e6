// host/handle_picker.h: the one pick rule, on the geometry as the outputs draw it — a Bézier only
// between its mint and maxt, arcs, closed shapes by their inside, inactive handles never, and the
// handle drawn last in the display list's draw order (kRenderOrder applied) on top.
#include "host/handle_picker.h"

#include <gtest/gtest.h>

#include "core/constants.h"

namespace deco {
namespace {

// Module `id` drawing one active handle with kGeometryID `geometry` through `draw`.
template <class Draw>
void handle(SceneRecorder& r, ModuleId id, int geometry, Draw draw) {
  r.beginModule(id);
  r.setParameter(k::DecoHandleFlag, 1);
  r.setParameter(k::GeometryID, geometry);
  draw();
  r.endModule();
}

TEST(HandlePicker, ABezierIsPickedOnlyBetweenMintAndMaxt) {
  Scene scene;
  SceneRecorder r(scene);
  // The straight cubic from (0, 0) to (10, 0), drawn for t in [0, 0.5]: up to x = 5.
  handle(r, 1, 3, [&] { r.bezier({0, 0, 0}, {10.0 / 3, 0, 0}, {20.0 / 3, 0, 0}, {10, 0, 0}, 0, 0.5); });
  ASSERT_TRUE(pickHandle(scene, {4, 0.1}, 0.2));
  EXPECT_EQ(pickHandle(scene, {4, 0.1}, 0.2)->geometryId, 3);
  EXPECT_FALSE(pickHandle(scene, {8, 0}, 0.2));  // on the curve, but past maxt
}

TEST(HandlePicker, AnArcIsPicked) {
  Scene scene;
  SceneRecorder r(scene);
  // Radius 2, a half turn from the origin: its centre is (2, 0), its far end (4, 0).
  handle(r, 1, 5, [&] { r.arc(2, 180); });
  auto picked = pickHandle(scene, {2, 2}, 0.1);  // the top of the half circle
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->geometryId, 5);
  EXPECT_FALSE(pickHandle(scene, {2, 0}, 0.1));  // the centre: an arc has no inside
}

TEST(HandlePicker, ClosedShapesByTheirInsideAndInactiveHandlesNever) {
  Scene scene;
  SceneRecorder r(scene);
  handle(r, 1, 1, [&] { r.polygon(std::vector<Vector3>{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}); });
  r.beginModule(2);
  r.setParameter(k::DecoHandleFlag, 1);
  r.setParameter(k::DecoInactiveHandle, 1);
  r.circle({10, 10, 0}, 1);
  r.endModule();
  EXPECT_EQ(pickHandle(scene, {2, 2}, 0.1)->module, 1u);
  EXPECT_FALSE(pickHandle(scene, {10, 10}, 0.1));
  EXPECT_FALSE(pickHandle(scene, {6, 6}, 0.1));
}

TEST(HandlePicker, TheHandleOnTopInTheDrawOrderWins) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  r.setParameter(k::RenderOrder, k::RenderOnTop);  // drawn last, so on top
  r.setParameter(k::DecoHandleFlag, 1);
  r.circle({0, 0, 0}, 1);
  r.endModule();
  handle(r, 2, 0, [&] { r.circle({0.5, 0, 0}, 1); });
  auto picked = pickHandle(scene, {0.2, 0}, 0.1);
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->module, 1u);
  EXPECT_EQ(picked->id(), 1);  // no kGeometryID: the module's id
}

TEST(HandlePicker, InstancesAreLookedInto) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  r.setParameter(k::DecoHandleFlag, 1);
  r.beginInstance("disc");
  r.circle({0, 0, 0}, 1);
  r.endInstance();
  r.translate({5, 0, 0});
  r.drawInstance("disc");
  r.endModule();
  EXPECT_TRUE(pickHandle(scene, {5, 0}, 0.1));
  EXPECT_TRUE(pickHandle(scene, {0, 0}, 0.1));
  EXPECT_FALSE(pickHandle(scene, {2.5, 0}, 0.1));
}

}  // namespace
}  // namespace deco
