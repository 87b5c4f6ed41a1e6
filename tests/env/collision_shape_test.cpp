#include "env/collision_shape.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace deco {
namespace {

Segment seg(double ax, double ay, double bx, double by) { return {{ax, ay}, {bx, by}}; }

// Both argument orders and both segment directions must agree.
void expectSegments(const Segment& s, const Segment& t, double eps, bool expected) {
  Segment sr{s.b, s.a}, tr{t.b, t.a};
  for (const Segment& a : {s, sr})
    for (const Segment& b : {t, tr}) {
      EXPECT_EQ(segmentsIntersect(a, b, eps), expected);
      EXPECT_EQ(segmentsIntersect(b, a, eps), expected);
    }
}

TEST(CollisionShape, SegmentsCrossing) {
  expectSegments(seg(0, 0, 2, 2), seg(0, 2, 2, 0), 0, true);
  expectSegments(seg(0.1, 0.3, 7.7, 5.9), seg(0.2, 6.1, 5.3, -1.7), 0, true);
}

TEST(CollisionShape, SegmentsTouchingAtAnEndpoint) {
  expectSegments(seg(0, 0, 1, 1), seg(1, 1, 2, 0), 0, true);
  expectSegments(seg(0, 0, 1, 0), seg(1, 0, 2, 0), 0, true);  // collinear, end to end
}

TEST(CollisionShape, SegmentsTJunction) {
  expectSegments(seg(0, 0, 2, 0), seg(1, 0, 1, 1), 0, true);
  expectSegments(seg(0, 0, 3, 3), seg(1, 1, 0, 5), 0, true);
  // Just short of the T: a gap of 1e-9.
  expectSegments(seg(0, 0, 2, 0), seg(1, 1e-9, 1, 1), 0, false);
  expectSegments(seg(0, 0, 2, 0), seg(1, 1e-9, 1, 1), 1e-9, true);
}

TEST(CollisionShape, SegmentsCollinearOverlappingAndDisjoint) {
  expectSegments(seg(0, 0, 2, 0), seg(1, 0, 3, 0), 0, true);
  expectSegments(seg(0, 0, 4, 4), seg(1, 1, 2, 2), 0, true);  // one inside the other
  expectSegments(seg(0, 0, 1, 0), seg(2, 0, 3, 0), 0, false);
  expectSegments(seg(0, 0, 1, 1), seg(2, 2, 3, 3), 0, false);
  expectSegments(seg(0, 0, 1, 1), seg(2, 2, 3, 3), 2, true);  // √2 apart
}

TEST(CollisionShape, SegmentsNearParallel) {
  // Parallel 1e-12 apart: apart for eps 0, touching for an eps beyond the gap.
  expectSegments(seg(0, 0, 1, 0), seg(0, 1e-12, 1, 1e-12), 0, false);
  expectSegments(seg(0, 0, 1, 0), seg(0, 1e-12, 1, 1e-12), 2e-12, true);
  // Converging to within 1e-12 of the other but not crossing it.
  expectSegments(seg(0, 0, 1, 0), seg(0, 1e-6, 1, 1e-12), 0, false);
  // Crossing at an angle of 2e-12.
  expectSegments(seg(0, 0, 1, 0), seg(0, -1e-12, 1, 1e-12), 0, true);
  // Long near-parallel segments of a large scene, 1e-12 relative apart.
  expectSegments(seg(0, 0, 1e6, 1), seg(0, 1e-6, 1e6, 1 + 1e-6), 0, false);
}

TEST(CollisionShape, ZeroLengthSegmentsArePoints) {
  expectSegments(seg(1, 0, 1, 0), seg(0, 0, 2, 0), 0, true);   // on the segment
  expectSegments(seg(3, 0, 3, 0), seg(0, 0, 2, 0), 0, false);  // on the line, past its end
  expectSegments(seg(1, 1, 1, 1), seg(0, 0, 2, 0), 0, false);
  expectSegments(seg(1, 1, 1, 1), seg(1, 1, 1, 1), 0, true);
  expectSegments(seg(1, 1, 1, 1), seg(1, 2, 1, 2), 0, false);
  expectSegments(seg(1, 1, 1, 1), seg(1, 2, 1, 2), 1, true);
}

TEST(CollisionShape, SegmentAndCircle) {
  Circle c{{0, 0}, 1};
  EXPECT_TRUE(segmentIntersectsCircle(seg(-2, 0, 2, 0), c, 0));    // through
  EXPECT_TRUE(segmentIntersectsCircle(seg(-2, 1, 2, 1), c, 0));    // tangent
  EXPECT_FALSE(segmentIntersectsCircle(seg(-2, 1.001, 2, 1.001), c, 0));
  EXPECT_TRUE(segmentIntersectsCircle(seg(-2, 1.001, 2, 1.001), c, 0.01));
  EXPECT_TRUE(segmentIntersectsCircle(seg(0.1, 0.1, 0.2, 0.2), c, 0));  // inside the disc
  EXPECT_FALSE(segmentIntersectsCircle(seg(1.5, 0, 3, 0), c, 0));      // on the line, outside
  EXPECT_TRUE(segmentIntersectsCircle(seg(1, 0, 3, 0), c, 0));         // endpoint on the circle
  EXPECT_TRUE(segmentIntersectsCircle(seg(0, 0, 0, 0), Circle{{0, 0}, 0}, 0));
}

TEST(CollisionShape, CircleAndCircle) {
  EXPECT_TRUE(circlesIntersect({{0, 0}, 1}, {{1.5, 0}, 1}, 0));
  EXPECT_TRUE(circlesIntersect({{0, 0}, 1}, {{2, 0}, 1}, 0));  // touching
  EXPECT_FALSE(circlesIntersect({{0, 0}, 1}, {{2.001, 0}, 1}, 0));
  EXPECT_TRUE(circlesIntersect({{0, 0}, 5}, {{1, 0}, 1}, 0));  // one inside the other
}

TEST(CollisionShape, PointInPolygonEvenOdd) {
  Polygon square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  EXPECT_TRUE(pointInPolygon({1, 1}, square));
  EXPECT_FALSE(pointInPolygon({3, 1}, square));
  EXPECT_FALSE(pointInPolygon({-1, 1}, square));
  EXPECT_FALSE(pointInPolygon({1, 3}, square));
  // A pentagram: its centre winds twice, so even-odd leaves it empty; a tip is inside.
  Polygon star{{{0, 10}, {5.9, -8.1}, {-9.5, 3.1}, {9.5, 3.1}, {-5.9, -8.1}}};
  EXPECT_FALSE(pointInPolygon({0, 0}, star));
  EXPECT_TRUE(pointInPolygon({0, 8}, star));
  // Through a vertex at the ray's height.
  Polygon diamond{{{0, -1}, {1, 0}, {0, 1}, {-1, 0}}};
  EXPECT_TRUE(pointInPolygon({0, 0}, diamond));
  EXPECT_FALSE(pointInPolygon({-2, 0}, diamond));
}

TEST(CollisionShape, SegmentAndPolygon) {
  Polygon square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  EXPECT_TRUE(segmentIntersectsPolygon(seg(0.5, 0.5, 1, 1), square, 0));  // inside
  EXPECT_TRUE(segmentIntersectsPolygon(seg(-1, 1, 3, 1), square, 0));     // through
  EXPECT_TRUE(segmentIntersectsPolygon(seg(2, 1, 3, 1), square, 0));      // touching an edge
  EXPECT_TRUE(segmentIntersectsPolygon(seg(-1, 2, 3, 2), square, 0));     // along an edge
  EXPECT_FALSE(segmentIntersectsPolygon(seg(3, 0, 3, 2), square, 0));
  EXPECT_TRUE(segmentIntersectsPolygon(seg(1, 1, 1, 1), square, 0));  // a point inside
}

TEST(CollisionShape, CircleAndPolygonAndPolygons) {
  Polygon square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  EXPECT_TRUE(circleIntersectsPolygon({{1, 1}, 0.1}, square, 0));   // inside
  EXPECT_TRUE(circleIntersectsPolygon({{1, 1}, 10}, square, 0));    // enclosing
  EXPECT_TRUE(circleIntersectsPolygon({{3, 1}, 1}, square, 0));     // touching
  EXPECT_FALSE(circleIntersectsPolygon({{3.1, 1}, 1}, square, 0));
  Polygon inner{{{0.5, 0.5}, {1, 0.5}, {1, 1}}};
  Polygon apart{{{5, 5}, {6, 5}, {6, 6}}};
  Polygon touching{{{2, 2}, {3, 2}, {3, 3}}};
  EXPECT_TRUE(polygonsIntersect(square, inner, 0));
  EXPECT_TRUE(polygonsIntersect(inner, square, 0));
  EXPECT_FALSE(polygonsIntersect(square, apart, 0));
  EXPECT_TRUE(polygonsIntersect(square, touching, 0));
}

TEST(CollisionShape, DispatchIsSymmetric) {
  std::vector<Shape> shapes{seg(0, 0, 2, 2), Circle{{1, 0}, 0.5}, Circle{{5, 5}, 1},
                            Polygon{{{0, 1}, {1, 1}, {1, 3}}}, seg(4, 4, 4, 6)};
  for (const Shape& a : shapes)
    for (const Shape& b : shapes) EXPECT_EQ(intersects(a, b, 0), intersects(b, a, 0));
  EXPECT_TRUE(intersects(shapes[2], shapes[4], 0));
  EXPECT_FALSE(intersects(shapes[1], shapes[3], 0));
}

TEST(CollisionShape, ValidateRejectsNonFiniteAndDegenerate) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate(seg(nan, 0, 1, 1)), std::invalid_argument);
  EXPECT_THROW(validate(seg(0, 0, 1, inf)), std::invalid_argument);
  EXPECT_THROW(validate(Circle{{0, 0}, nan}), std::invalid_argument);
  EXPECT_THROW(validate(Circle{{0, 0}, -1}), std::invalid_argument);
  EXPECT_THROW(validate(Polygon{}), std::invalid_argument);
  EXPECT_THROW(validate(Polygon{{{0, 0}, {nan, 1}}}), std::invalid_argument);
  EXPECT_NO_THROW(validate(seg(0, 0, 0, 0)));
  EXPECT_NO_THROW(validate(Polygon{{{0, 0}}}));
}

TEST(CollisionShape, SegmentsMeetAtAJointOnlyAtACommonEndpoint) {
  Segment parent{{0, 0}, {0, 1}};
  EXPECT_TRUE(segmentsMeetAtJoint(parent, {{0, 1}, {1, 2}}, 1e-12));
  EXPECT_TRUE(segmentsMeetAtJoint({{1, 2}, {0, 1}}, parent, 1e-12));     // either end
  EXPECT_TRUE(segmentsMeetAtJoint(parent, {{0, 0}, {0, -1}}, 1e-12));    // collinear, away
  EXPECT_FALSE(segmentsMeetAtJoint(parent, {{0, 1}, {0, 0.5}}, 1e-12));  // back along it
  EXPECT_FALSE(segmentsMeetAtJoint(parent, {{-1, 0.5}, {0, 0.5}}, 1e-12));  // T-junction
  EXPECT_FALSE(segmentsMeetAtJoint(parent, {{-1, 0.5}, {1, 0.5}}, 1e-12));  // crossing
  EXPECT_FALSE(segmentsMeetAtJoint(parent, {{0, 1}, {0, 1}}, 1e-12));      // a point at the end
  EXPECT_TRUE(segmentsMeetAtJoint(parent, {{1e-13, 1}, {1, 1}}, 1e-12));   // within eps
}

}  // namespace
}  // namespace deco
