#include "render/view.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "render/scene.h"

namespace deco {
namespace {

Bounds2 box(double minx, double miny, double maxx, double maxy) {
  return {{minx, miny}, {maxx, maxy}};
}

void expectPixel(const View& view, Vector3 scene, double x, double y) {
  Vector2 p = view.toPixel(scene);
  EXPECT_NEAR(p.x, x, 1e-9) << "scene (" << scene.x << ", " << scene.y << ")";
  EXPECT_NEAR(p.y, y, 1e-9) << "scene (" << scene.x << ", " << scene.y << ")";
}

TEST(View, YUpPutsTheWindowTopLeftAtTheOrigin) {
  View view(box(-5, 0, 5, 10), {.width = 100, .height = 100});
  EXPECT_EQ(view.width(), 100);
  EXPECT_EQ(view.height(), 100);
  EXPECT_DOUBLE_EQ(view.scale(), 10);
  expectPixel(view, {-5, 10, 0}, 0, 0);
  expectPixel(view, {5, 0, 0}, 100, 100);
  expectPixel(view, {-5, 0, 0}, 0, 100);
  expectPixel(view, {0, 5, 7}, 50, 50);  // z is projected away
}

TEST(View, YDownKeepsSceneYGoingDownTheImage) {
  View view(box(0, 0, 550, 400), {.width = 550, .height = 400, .yUp = false});
  expectPixel(view, {0, 0, 0}, 0, 0);
  expectPixel(view, {550, 400, 0}, 550, 400);
  expectPixel(view, {0, 400, 0}, 0, 400);
}

TEST(View, KeepsTheAspectRatioAndCentresInsideTheMargins) {
  // A 2 × 1 window in a 100 × 100 image with 10 px margins: 80 px wide, 40 px high, centred.
  View view(box(0, 0, 2, 1), {.width = 100, .height = 100, .margin = 10});
  EXPECT_DOUBLE_EQ(view.scale(), 40);
  expectPixel(view, {0, 1, 0}, 10, 30);
  expectPixel(view, {2, 0, 0}, 90, 70);
}

TEST(View, DerivesMissingSidesFromTheWindow) {
  View both(box(0, 0, 2, 1), {});
  EXPECT_EQ(both.width(), 800);
  EXPECT_EQ(both.height(), 400);
  View tall(box(0, 0, 1, 4), {});
  EXPECT_EQ(tall.width(), 200);
  EXPECT_EQ(tall.height(), 800);
  View fromWidth(box(0, 0, 2, 1), {.width = 220, .margin = 10});  // 200 × 100 drawing area
  EXPECT_EQ(fromWidth.height(), 120);
  View fromHeight(box(0, 0, 2, 1), {.height = 50});
  EXPECT_EQ(fromHeight.width(), 100);
}

TEST(View, GivesDegenerateWindowsADefault) {
  View empty(Bounds2{}, {.width = 100, .height = 100});  // unit box around the origin
  expectPixel(empty, {-0.5, 0.5, 0}, 0, 0);
  expectPixel(empty, {0.5, -0.5, 0}, 100, 100);
  View point(box(3, 4, 3, 4), {.width = 100, .height = 100});  // unit box around the point
  expectPixel(point, {2.5, 4.5, 0}, 0, 0);
  View vertical(box(0, 0, 0, 2), {});  // zero width: a 2 × 2 square
  EXPECT_EQ(vertical.width(), 800);
  EXPECT_EQ(vertical.height(), 800);
  expectPixel(vertical, {0, 1, 0}, 400, 400);
}

TEST(View, FitUsesTheSceneBBoxElseTheGeometry) {
  Scene scene;
  SceneRecorder recorder(scene);
  recorder.line({1, 1, 0}, {3, 2, 0});
  View fromGeometry = View::fit(DisplayList(scene), {.width = 200, .height = 100});
  expectPixel(fromGeometry, {1, 2, 0}, 0, 0);
  expectPixel(fromGeometry, {3, 1, 0}, 200, 100);
  scene.sceneBBox = SceneBBox{{-5, 0, 0}, {5, 10, 0}};
  View fromBBox = View::fit(DisplayList(scene), {.width = 100, .height = 100});
  expectPixel(fromBBox, {-5, 10, 0}, 0, 0);
}

TEST(View, RejectsBadOptions) {
  EXPECT_THROW(View(box(0, 0, 1, 1), {.width = -1}), std::invalid_argument);
  EXPECT_THROW(View(box(0, 0, 1, 1), {.width = 20, .margin = 10}), std::invalid_argument);
  EXPECT_THROW(View(box(0, 0, 1, 1), {.margin = -1}), std::invalid_argument);
  EXPECT_THROW(View(box(0, 0, 1, 1e-9), {.height = 800}), std::invalid_argument);  // too wide
  EXPECT_THROW(View(box(0, 0, 1, 1), {.background = Color{2, 0, 0, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace deco
