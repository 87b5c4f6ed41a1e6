// Tests of the even-odd point-in-polygon kernel (src/core/polygon.h) against a brute-force
// count of crossings along a ray in a random direction, on random (self-intersecting) polygons.
#include "core/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/segment.h"

namespace deco {
namespace {

// The parity of the crossings of the ray p + s d (s > 0) with the ring's edges.
bool bruteForceInside(Vector2 p, Vector2 d, const std::vector<Vector2>& ring) {
  int crossings = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    Vector2 a = ring[i], b = ring[(i + 1) % ring.size()], e = b - a;
    double denominator = d.cross(e);
    if (denominator == 0) continue;
    double s = (a - p).cross(e) / denominator, u = (a - p).cross(d) / denominator;
    if (s > 0 && u >= 0 && u < 1) ++crossings;
  }
  return crossings % 2 == 1;
}

double distanceToRing(Vector2 p, const std::vector<Vector2>& ring) {
  double best = INFINITY;
  for (size_t i = 0; i < ring.size(); ++i)
    best = std::min(best, segmentDistanceSquared(p, ring[i], ring[(i + 1) % ring.size()]));
  return std::sqrt(best);
}

TEST(Polygon, EvenOddMatchesABruteForceRayCount) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-10, 10), angle(0, 6.283185307179586);
  std::uniform_int_distribution<int> size(3, 12);
  int insides = 0, checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vector2> ring(size(random));
    for (Vector2& v : ring) v = {coordinate(random), coordinate(random)};
    for (int k = 0; k < 50; ++k) {
      Vector2 p{coordinate(random), coordinate(random)};
      if (distanceToRing(p, ring) < 1e-6) continue;  // on an edge either answer is right
      double a = angle(random);
      bool expected = bruteForceInside(p, {std::cos(a), std::sin(a)}, ring);
      EXPECT_EQ(evenOddInside(p, ring), expected) << "trial " << trial << " point " << k;
      insides += expected;
      ++checked;
    }
  }
  EXPECT_GT(insides, checked / 10);  // the test covers both answers
}

TEST(Polygon, RingsCombineByParity) {
  std::vector<std::vector<Vector2>> squareWithHole{{{0, 0}, {4, 0}, {4, 4}, {0, 4}},
                                                   {{1, 1}, {3, 1}, {3, 3}, {1, 3}}};
  EXPECT_TRUE(evenOddInside({0.5, 2}, squareWithHole));
  EXPECT_FALSE(evenOddInside({2, 2}, squareWithHole));
  EXPECT_FALSE(evenOddInside({5, 2}, squareWithHole));
  // A pentagram's centre is covered twice: outside by the even-odd rule.
  std::vector<Vector2> star;
  for (int i = 0; i < 5; ++i) {
    double a = 1.5707963267948966 + i * 4 * 3.141592653589793 / 5;
    star.push_back({10 * std::cos(a), 10 * std::sin(a)});
  }
  EXPECT_FALSE(evenOddInside({0, 0}, star));
  EXPECT_TRUE(evenOddInside({0, 8}, star));
  EXPECT_FALSE(evenOddInside({0, 0}, std::span<const Vector2>{}));
}

TEST(Segment, DistanceToTheClosedSegment) {
  EXPECT_DOUBLE_EQ(segmentDistanceSquared({1, 2}, {0, 0}, {3, 0}), 4);    // above the inside
  EXPECT_DOUBLE_EQ(segmentDistanceSquared({-3, 4}, {0, 0}, {3, 0}), 25);  // past the start
  EXPECT_DOUBLE_EQ(segmentDistanceSquared({6, 4}, {0, 0}, {3, 0}), 25);   // past the end
  EXPECT_DOUBLE_EQ(segmentDistanceSquared({1, 1}, {2, 2}, {2, 2}), 2);    // a point
  EXPECT_GT(orientation({0, 0}, {1, 0}, {0, 1}), 0);
  EXPECT_LT(orientation({0, 0}, {1, 0}, {0, -1}), 0);
  EXPECT_EQ(orientation({0, 0}, {1, 1}, {3, 3}), 0);
}

}  // namespace
}  // namespace deco
