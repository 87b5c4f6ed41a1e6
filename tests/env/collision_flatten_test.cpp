#include "env/flatten.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace deco {
namespace {

double distanceToPolyline(Vector2 p, const std::vector<Vector2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    Vector2 d = line[i + 1] - line[i];
    double len2 = d.lengthSquared();
    double t = len2 > 0 ? std::clamp((p - line[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (line[i] + d * t)).length());
  }
  return best;
}

TEST(CollisionFlatten, BezierStaysWithinTolerance) {
  Vector3 p0{0, 0, 0}, p1{0, 100, 0}, p2{100, 100, 0}, p3{100, 0, 0};
  for (double tol : {1.0, 0.1, 0.001}) {
    auto line = flattenBezier(p0, p1, p2, p3, 0, 1, tol);
    EXPECT_EQ(line.front(), (Vector2{0, 0}));
    EXPECT_EQ(line.back(), (Vector2{100, 0}));
    for (int i = 0; i <= 1000; ++i) {
      double t = i / 1000.0, u = 1 - t;
      Vector2 b{3 * u * t * t * 100 + t * t * t * 100, 3 * u * u * t * 100 + 3 * u * t * t * 100};
      EXPECT_LE(distanceToPolyline(b, line), tol * 1.0001);
    }
  }
  // Fewer points for a looser tolerance; a straight cubic needs one segment.
  EXPECT_LT(flattenBezier(p0, p1, p2, p3, 0, 1, 1).size(),
            flattenBezier(p0, p1, p2, p3, 0, 1, 0.01).size());
  EXPECT_EQ(flattenBezier({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, 0, 1, 0.01).size(), 2u);
}

TEST(CollisionFlatten, BezierPartAndFrame) {
  auto line = flattenBezier({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, 1, 0.5, 0.01,
                            Frame::translation({10, 20, 0}));
  EXPECT_NEAR(line.front().x, 11, 1e-12);
  EXPECT_NEAR(line.front().y, 20, 1e-12);
  EXPECT_NEAR(line.back().x, 10.5, 1e-12);
  EXPECT_NEAR(line.back().y, 20.75, 1e-12);
}

TEST(CollisionFlatten, ArcConventionAndTolerance) {
  // Radius 1, 90°: leaves the origin along +y and ends at (1, 1).
  auto line = flattenArc(1, 90, 1e-4);
  EXPECT_EQ(line.front(), (Vector2{0, 0}));
  EXPECT_NEAR(line.back().x, 1, 1e-12);
  EXPECT_NEAR(line.back().y, 1, 1e-12);
  EXPECT_NEAR(line[1].x, 0, 1e-3);
  EXPECT_GT(line[1].y, 0);
  for (int i = 0; i <= 1000; ++i) {
    double a = std::numbers::pi / 2 * i / 1000;
    EXPECT_LE(distanceToPolyline({1 - std::cos(a), std::sin(a)}, line), 1e-4 * 1.0001);
  }
  // radius × angle < 0 leaves along -y (still about the centre (radius, 0)); sweeps clamp to
  // a full turn.
  EXPECT_NEAR(flattenArc(1, -90, 1e-3).back().x, 1, 1e-12);
  EXPECT_NEAR(flattenArc(1, -90, 1e-3).back().y, -1, 1e-12);
  EXPECT_NEAR(flattenArc(-1, 90, 1e-3).back().x, -1, 1e-12);
  EXPECT_NEAR(flattenArc(-1, 90, 1e-3).back().y, -1, 1e-12);
  auto full = flattenArc(2, 720, 0.01);
  EXPECT_NEAR(full.back().x, 0, 1e-9);
  EXPECT_NEAR(full.back().y, 0, 1e-9);
  // A scaling frame tightens the local tolerance: world points stay within tolerance.
  auto scaled = flattenArc(1, 180, 0.01, Frame::scaling({100, 100, 1}));
  for (int i = 0; i <= 1000; ++i) {
    double a = std::numbers::pi * i / 1000;
    EXPECT_LE(distanceToPolyline({100 * (1 - std::cos(a)), 100 * std::sin(a)}, scaled), 0.01);
  }
}

TEST(CollisionFlatten, BadInputThrows) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(flattenArc(nan, 90, 0.1), std::invalid_argument);
  EXPECT_THROW(flattenArc(1, 90, 0), std::invalid_argument);
  EXPECT_THROW(flattenArc(1, 90, nan), std::invalid_argument);
  EXPECT_THROW(flattenBezier({nan, 0, 0}, {}, {}, {}, 0, 1, 0.1), std::invalid_argument);
  EXPECT_THROW(flattenBezier({}, {}, {}, {}, 0, 1, -1), std::invalid_argument);
  // Enormous curvature against a tiny tolerance is capped, not a hang.
  EXPECT_EQ(flattenArc(1e6, 360, 1e-12).size(), size_t(kMaxFlattenSegments + 1));
}

}  // namespace
}  // namespace deco
