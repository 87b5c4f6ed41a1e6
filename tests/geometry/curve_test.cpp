// Curve (paper Appendix G.1, G.3): primitives added one after the other, and their tessellation
// into segments of even length that keeps the corners between primitives.
#include "geometry/curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace deco::test {
namespace {

double segmentLength(const std::vector<Vector2>& p, size_t i) { return (p[i + 1] - p[i]).length(); }

TEST(Curve, ListingFiveSplitsItsBezierEvenly) {
  // Listing 5: one Bézier from (-0.5, 0) heading +y to (0.5, 0), arriving heading +y.
  Curve contour;
  contour.addBezier({-0.5, 0}, {-0.5, 1}, {0.5, -1}, {0.5, 0});
  std::vector<Vector2> p = contour.tessellate();
  ASSERT_EQ(p.size(), size_t{kDefaultCurveSegments + 1});
  EXPECT_EQ(p.front(), (Vector2{-0.5, 0}));
  EXPECT_EQ(p.back(), (Vector2{0.5, 0}));
  // Even in arc length: the chords differ only by the curvature (a split even in the Bézier's
  // parameter would make them differ by 2×).
  double first = segmentLength(p, 0);
  for (size_t i = 1; i + 1 < p.size(); ++i) EXPECT_NEAR(segmentLength(p, i), first, first * 0.05) << i;
}

TEST(Curve, SharesTheSegmentsByLengthAndKeepsTheCorners) {
  Curve c;
  c.addLine({0, 0}, {3, 0});
  c.addLineTo({3, 1});  // from the end
  c.setNumSegments(8);
  std::vector<Vector2> p = c.tessellate();
  ASSERT_EQ(p.size(), 9u);
  EXPECT_EQ(p[6], (Vector2{3, 0}));  // 6 of 8 on the line three times as long: the corner is a point
  for (size_t i = 0; i < 8; ++i) EXPECT_NEAR(segmentLength(p, i), 0.5, 1e-12) << i;
}

TEST(Curve, OwnCountsAsThePapersExample) {
  Curve profile;
  profile.addBezier({1, 0}, {1.5, 0.3}, {0.5, 0.6}, {0.8, 1});
  profile.addLineTo({0.8, 2});
  profile.setNumSegments(0, 8);  // index 0: the Bézier
  profile.setNumSegments(1, 1);  // index 1: the line
  EXPECT_EQ(profile.segmentCount(), 9);
  std::vector<Vector2> p = profile.tessellate();
  ASSERT_EQ(p.size(), 10u);
  EXPECT_EQ(p[8], (Vector2{0.8, 1}));
  EXPECT_THROW(profile.setNumSegments(2, 4), std::out_of_range);
  EXPECT_THROW(profile.setNumSegments(0, 0), std::invalid_argument);
}

TEST(Curve, ArcsContinueAlongTheEndTangent) {
  Curve c;
  c.addLine({0, 0}, {0, 1});  // heading +y
  c.addArc(1, 90);            // centre 1 to the right, bends right: ends at (1, 2) heading +x
  EXPECT_NEAR(c.end().x, 1, 1e-12);
  EXPECT_NEAR(c.end().y, 2, 1e-12);
  EXPECT_NEAR(c.endTangent().x, 1, 1e-12);
  EXPECT_NEAR(c.endTangent().y, 0, 1e-12);
  EXPECT_NEAR(c.length(), 1 + std::numbers::pi / 2, 1e-12);
}

TEST(Curve, CircleIsClosedCounterClockwiseAboutTheOrigin) {
  Curve c;
  c.addCircle(2);
  std::vector<Vector2> p = c.tessellate();
  ASSERT_EQ(p.size(), size_t{kDefaultCurveSegments + 1});
  EXPECT_NEAR((p.front() - p.back()).length(), 0, 1e-12);
  EXPECT_EQ(p.front(), (Vector2{2, 0}));
  EXPECT_NEAR(p[4].x, 0, 1e-12);  // a quarter of the way: (0, 2)
  EXPECT_NEAR(p[4].y, 2, 1e-12);
  for (Vector2 q : p) EXPECT_NEAR(q.length(), 2, 1e-12);
}

TEST(Curve, TessellateEvenlyIgnoresOwnCounts) {
  Curve c;
  c.addLine({0, 0}, {1, 0});
  c.addLineTo({1, 3});
  c.setNumSegments(0, 5);
  std::vector<Vector2> p = c.tessellateEvenly(4);
  ASSERT_EQ(p.size(), 5u);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(segmentLength(p, i), 1, 1e-12) << i;
  EXPECT_EQ(p.back(), (Vector2{1, 3}));
}

TEST(Curve, EqualCurvesHaveTheSamePrimitivesAndCounts) {
  Curve a;
  a.addLine({0, 0}, {1, 0});
  a.addArc(0.5, 90);
  Curve b = a;
  EXPECT_TRUE(a == b);
  b.setNumSegments(1, 3);  // the same shape, other points
  EXPECT_FALSE(a == b);
  b = a;
  b.setNumSegments(7);
  EXPECT_FALSE(a == b);
  Curve c;
  c.addLine({0, 0}, {1, 0});
  c.addArc(0.5, 91);
  EXPECT_FALSE(a == c);
  EXPECT_FALSE(a == Curve());
}

TEST(Curve, EmptyAndDegenerate) {
  Curve empty;
  EXPECT_TRUE(empty.tessellate().empty());
  EXPECT_EQ(empty.length(), 0);
  Curve point;
  point.addLine({1, 1}, {1, 1});
  EXPECT_EQ(point.segmentCount(), 0);
  EXPECT_EQ(point.tessellate().size(), 1u);
}

}  // namespace
}  // namespace deco::test
