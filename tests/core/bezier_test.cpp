// Property tests of the cubic Bézier kernel (src/core/bezier.h) on random cubics.
#include "core/bezier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace deco {
namespace {

std::array<Vector2, 4> randomCubic(std::mt19937_64& random) {
  std::uniform_real_distribution<double> coordinate(-100, 100);
  std::array<Vector2, 4> p;
  for (Vector2& q : p) q = {coordinate(random), coordinate(random)};
  return p;
}

void expectNear(Vector2 a, Vector2 b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
}

TEST(Bezier, PointIsExactAtTheEnds) {
  std::array<Vector2, 4> p{{{1.5, -2}, {3, 4}, {-7, 0.25}, {9, 11}}};
  EXPECT_EQ(bezierPoint(p, 0), p[0]);
  EXPECT_EQ(bezierPoint(p, 1), p[3]);
  // The Bernstein form at t = 1/2: (p0 + 3 p1 + 3 p2 + p3) / 8.
  expectNear(bezierPoint(p, 0.5), (p[0] + p[1] * 3 + p[2] * 3 + p[3]) / 8, 1e-12);
}

TEST(Bezier, SplitHalvesReproduceTheCurve) {
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Vector2, 4> p = randomCubic(random);
    std::array<Vector2, 4> left = bezierPart(p, 0, 0.5), right = bezierPart(p, 0.5, 1);
    EXPECT_EQ(left[3], right[0]);
    for (int i = 0; i <= 16; ++i) {
      double u = i / 16.0;
      expectNear(bezierPoint(left, u), bezierPoint(p, u / 2), 1e-10);
      expectNear(bezierPoint(right, u), bezierPoint(p, 0.5 + u / 2), 1e-10);
    }
  }
}

TEST(Bezier, PartRunsBackwardsWhenReversed) {
  std::mt19937_64 random(8);
  std::array<Vector2, 4> p = randomCubic(random);
  std::array<Vector2, 4> part = bezierPart(p, 0.8, 0.3);
  for (int i = 0; i <= 10; ++i) {
    double u = i / 10.0;
    expectNear(bezierPoint(part, u), bezierPoint(p, 0.8 - 0.5 * u), 1e-10);
  }
}

TEST(Bezier, BlossomIsSymmetric) {
  std::mt19937_64 random(9);
  std::array<Vector3, 4> p;
  for (Vector3& q : p) q = {double(random() % 100), double(random() % 100), double(random() % 100)};
  Vector3 a = bezierBlossom(p, 0.2, 0.5, 0.9), b = bezierBlossom(p, 0.9, 0.2, 0.5);
  EXPECT_NEAR((a - b).length(), 0, 1e-12);
}

TEST(Bezier, BoundsContainSampledPointsAndAreTightAtExtrema) {
  std::mt19937_64 random(10);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Vector2, 4> p = randomCubic(random);
    BezierBox box = bezierBounds(p);
    Vector2 low = p[0], high = p[0];
    constexpr int kSamples = 4000;
    for (int i = 0; i <= kSamples; ++i) {
      Vector2 q = bezierPoint(p, double(i) / kSamples);
      EXPECT_GE(q.x, box.min.x - 1e-9);
      EXPECT_GE(q.y, box.min.y - 1e-9);
      EXPECT_LE(q.x, box.max.x + 1e-9);
      EXPECT_LE(q.y, box.max.y + 1e-9);
      low = {std::min(low.x, q.x), std::min(low.y, q.y)};
      high = {std::max(high.x, q.x), std::max(high.y, q.y)};
    }
    // Near an extremum the curve is flat to second order, so dense samples come within
    // |B''| (1/kSamples)² of it: the box is no larger than the curve.
    expectNear(box.min, low, 1e-4);
    expectNear(box.max, high, 1e-4);
  }
}

TEST(Bezier, BoundsOfAnArchReachItsTop) {
  // The top of this arch is at t = 1/2, y = 3/4, beyond both end points.
  BezierBox box = bezierBounds({{{0, 0}, {0, 1}, {1, 1}, {1, 0}}});
  EXPECT_EQ(box.min, (Vector2{0, 0}));
  EXPECT_DOUBLE_EQ(box.max.x, 1);
  EXPECT_DOUBLE_EQ(box.max.y, 0.75);
}

}  // namespace
}  // namespace deco
