// Tests of the arc kernel (src/core/arc.h): its points lie on the circle of the RenderAPI's
// Arc(radius, degrees) convention, centre (radius, 0), starting at the origin heading +y.
#include "core/arc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/bezier.h"

namespace deco {
namespace {

double offCircle(Vector2 p, double radius) { return std::abs((p - Vector2{radius, 0}).length() - std::abs(radius)); }

TEST(Arc, PolylinePointsLieOnTheCircle) {
  for (double radius : {5.0, -3.0, 0.25})
    for (double degrees : {90.0, -270.0, 45.0, 360.0, 1000.0}) {
      std::vector<Vector2> points = arcPolyline(radius, degrees, 24);
      ASSERT_EQ(points.size(), 25u);
      EXPECT_EQ(points.front(), (Vector2{0, 0}));
      for (Vector2 p : points) EXPECT_LT(offCircle(p, radius), 1e-12 * std::abs(radius));
      double sweep = std::clamp(degrees, -360.0, 360.0) * std::numbers::pi / 180;
      Vector2 end = points.back();
      EXPECT_NEAR(end.x, radius * (1 - std::cos(sweep)), 1e-12);
      EXPECT_NEAR(end.y, radius * std::sin(sweep), 1e-12);
    }
}

TEST(Arc, PositiveAngleBendsTowardsPlusX) {
  Vector2 early = arcPolyline(1, 10, 1)[1];
  EXPECT_GT(early.x, 0);
  EXPECT_GT(early.y, 0);  // leaves along +y
  EXPECT_LT(arcPolyline(-1, 10, 1)[1].y, 0);  // radius × angle < 0 leaves along -y
}

TEST(Arc, CubicsStayWithinTheirErrorOfTheCircle) {
  for (double degrees : {30.0, 90.0, 91.0, -200.0, 360.0}) {
    std::vector<ArcCubic> cubics = arcCubics(4, degrees);
    EXPECT_EQ(cubics.size(), static_cast<size_t>(std::ceil(std::abs(degrees) / 90 - 1e-9)));
    Vector2 start{0, 0};
    for (const ArcCubic& c : cubics) {
      EXPECT_LT(offCircle(c.end, 4), 1e-12);
      std::array<Vector2, 4> p{start, c.control1, c.control2, c.end};
      for (int i = 0; i <= 32; ++i) EXPECT_LT(offCircle(bezierPoint(p, i / 32.0), 4), 3e-4 * 4);
      start = c.end;
    }
  }
}

TEST(Arc, ChordAngleKeepsTheSagittaWithinTolerance) {
  for (double tolerance : {1e-4, 0.01, 0.5}) {
    double theta = arcChordAngle(2, tolerance);
    EXPECT_LE(theta, std::numbers::pi / 2);
    EXPECT_LE(2 * (1 - std::cos(theta / 2)), tolerance * (1 + 1e-12));
  }
  EXPECT_EQ(arcChordAngle(1, 5), std::numbers::pi / 2);  // a tolerance beyond the radius
}

}  // namespace
}  // namespace deco
