#include "render/bounds.h"

#include <gtest/gtest.h>

#include <limits>

namespace deco {
namespace {

void expectBox(const Bounds2& b, double minx, double miny, double maxx, double maxy,
               double eps = 1e-9) {
  ASSERT_FALSE(b.empty());
  EXPECT_NEAR(b.min.x, minx, eps);
  EXPECT_NEAR(b.min.y, miny, eps);
  EXPECT_NEAR(b.max.x, maxx, eps);
  EXPECT_NEAR(b.max.y, maxy, eps);
}

TEST(Bounds, EmptySceneHasEmptyBounds) {
  Scene scene;
  EXPECT_TRUE(geometryBounds(scene).empty());
}

TEST(Bounds, TransformsPrimitivesByTheCurrentFrame) {
  Scene scene;
  SceneRecorder r(scene);
  r.pushMatrix();
  r.multMatrix(Frame::translation({10, 20, 0}));
  r.multMatrix(Frame::rotation(90, {0, 0, 1}));
  r.line({0, 0, 0}, {2, 0, 0});  // → (10, 20) … (10, 22)
  r.popMatrix();
  r.point({-1, 5, 0});
  expectBox(geometryBounds(scene), -1, 5, 10, 22);
}

TEST(Bounds, CirclesAndArcsAreMeasuredOnTheCurve) {
  Scene a;
  SceneRecorder(a).circle({1, 2, 0}, 3);
  expectBox(geometryBounds(a), -2, -1, 4, 5);

  Scene ellipse;  // non-uniform scale: drawn as cubics, still tight
  SceneRecorder e(ellipse);
  e.multMatrix(Frame::scaling({2, 1, 1}));
  e.circle({0, 0, 0}, 1);
  expectBox(geometryBounds(ellipse), -2, -1, 2, 1, 1e-3);

  Scene half;  // radius 1, 180°: from the origin over (1, 1) to (2, 0)
  SceneRecorder(half).arc(1, 180);
  expectBox(geometryBounds(half), 0, 0, 2, 1, 1e-3);
}

TEST(Bounds, BezierUsesTheCurveNotItsControlHull) {
  Scene scene;
  SceneRecorder(scene).bezier({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, 0, 1);
  expectBox(geometryBounds(scene), 0, 0, 1, 0.75);  // the hull would reach y = 1
}

TEST(Bounds, InstancesAreMeasuredWhereTheyAreDrawn) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginInstance("dot");
  r.line({0, 0, 0}, {1, 0, 0});
  r.endInstance();  // drawn once at the identity
  r.multMatrix(Frame::translation({5, 5, 0}));
  r.drawInstance("dot");
  expectBox(geometryBounds(scene), 0, 0, 6, 5);
}

TEST(Bounds, SkipsNonFinitePrimitives) {
  Scene scene;
  SceneRecorder r(scene);
  double inf = std::numeric_limits<double>::infinity();
  r.line({0, 0, 0}, {1, 1, 0});
  r.line({0, 0, 0}, {inf, 1, 0});
  r.circle({0, 0, 0}, std::numeric_limits<double>::quiet_NaN());
  expectBox(geometryBounds(scene), 0, 0, 1, 1);
}

}  // namespace
}  // namespace deco
