#include "env/biggest_circle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace deco {
namespace {

Segment seg(double ax, double ay, double bx, double by) { return {{ax, ay}, {bx, by}}; }

Polygon rectangle(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

// The brute-force reference, independent of any Voronoi diagram: branch and bound over square
// cells of f(p) = clearance(p) inside the boundary (and not excluded), -clearance(p) outside. f
// is 1-Lipschitz, so no point of a cell of half-size h centred at c exceeds f(c) + h√2; cells are
// split until no cell can beat the best sample by more than `tolerance`. The answer is a lower
// bound of the true optimum, at most `tolerance` below it. It needs an isolated optimum: on a
// plateau (a centre free to slide between parallel sites) it would split cells forever.
double referenceRadius(const std::vector<Segment>& obstacles, const Polygon& boundary, double tolerance,
                       const std::function<bool(Vector2)>& excluded = {}) {
  auto f = [&](Vector2 p) {
    double d = clearance(p, obstacles, boundary);
    bool inside = pointInPolygon(p, boundary) && !(excluded && excluded(p));
    return inside ? d : -d;
  };
  Box box;
  for (Vector2 p : boundary.points) box.add(p);
  struct Cell {
    Vector2 c;
    double h, value, bound;
    bool operator<(const Cell& o) const { return bound < o.bound; }
  };
  std::priority_queue<Cell> queue;
  double best = -std::numeric_limits<double>::infinity();
  auto push = [&](Vector2 c, double h) {
    double v = f(c);
    best = std::max(best, v);
    queue.push({c, h, v, v + h * std::sqrt(2.0)});
  };
  double extent = std::max(box.max.x - box.min.x, box.max.y - box.min.y);
  const int n = 16;
  double h = extent / n / 2;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) push({box.min.x + (2 * i + 1) * h, box.min.y + (2 * j + 1) * h}, h);
  for (long steps = 0; !queue.empty(); ++steps) {
    if (steps > 2'000'000) throw std::runtime_error("reference search did not converge");
    Cell cell = queue.top();
    queue.pop();
    if (cell.bound <= best + tolerance) break;
    double q = cell.h / 2;
    for (Vector2 d : {Vector2{-q, -q}, Vector2{q, -q}, Vector2{-q, q}, Vector2{q, q}}) push(cell.c + d, q);
  }
  return best;
}

// Checks the answer against the reference within 1e-6 of the scene size, and that the circle
// is empty and centred inside the boundary.
void expectMatchesReference(const std::vector<Segment>& obstacles, const Polygon& boundary,
                            const std::function<bool(Vector2)>& excluded = {}) {
  Box box;
  for (Vector2 p : boundary.points) box.add(p);
  double size = std::max(box.max.x - box.min.x, box.max.y - box.min.y);
  double reference = referenceRadius(obstacles, boundary, 1e-8 * size, excluded);
  auto circle = largestEmptyCircle(obstacles, boundary, excluded);
  ASSERT_TRUE(circle.has_value());
  EXPECT_NEAR(circle->radius, reference, 1e-6 * size);
  EXPECT_TRUE(pointInPolygon(circle->center, boundary));
  EXPECT_DOUBLE_EQ(circle->radius, clearance(circle->center, obstacles, boundary));
}

TEST(BiggestCircle, NoObstaclesInASquareIsTheInscribedCircle) {
  auto c = largestEmptyCircle({}, rectangle(0, 0, 10, 10));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->radius, 5, 1e-7);
  EXPECT_NEAR(c->center.x, 5, 1e-7);
  EXPECT_NEAR(c->center.y, 5, 1e-7);
}

TEST(BiggestCircle, NoObstaclesInARectangleTouchesBothLongSides) {
  auto c = largestEmptyCircle({}, rectangle(0, 0, 20, 10));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->radius, 5, 1e-7);
  EXPECT_NEAR(c->center.y, 5, 1e-7);
  EXPECT_GE(c->center.x, 5 - 1e-7);
  EXPECT_LE(c->center.x, 15 + 1e-7);
}

TEST(BiggestCircle, CollinearOverlappingObstaclesSplitTheSquare) {
  std::vector<Segment> obstacles{seg(0, 5, 6, 5), seg(4, 5, 10, 5), seg(2, 5, 8, 5)};
  auto c = largestEmptyCircle(obstacles, rectangle(0, 0, 10, 10));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->radius, 2.5, 1e-7);
  EXPECT_NEAR(std::abs(c->center.y - 5), 2.5, 1e-7);
  // Collinear with a slant, where the optimum is isolated.
  std::vector<Segment> slanted{seg(0, 1, 6, 4), seg(4, 3, 10, 6), seg(2, 2, 8, 5)};
  expectMatchesReference(slanted, rectangle(0, 0, 10, 10));
}

TEST(BiggestCircle, DuplicateSegmentsChangeNothing) {
  std::vector<Segment> once{seg(1, 1, 7, 3), seg(2, 8, 9, 6)};
  std::vector<Segment> twice{once[0], once[1], once[0], seg(9, 6, 2, 8)};
  auto a = largestEmptyCircle(once, rectangle(0, 0, 10, 10));
  auto b = largestEmptyCircle(twice, rectangle(0, 0, 10, 10));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->center, b->center);
  EXPECT_EQ(a->radius, b->radius);
}

TEST(BiggestCircle, ZeroLengthSegmentsArePoints) {
  std::vector<Segment> obstacles{seg(5, 5, 5, 5), seg(2, 2, 2, 2), seg(2, 2, 2, 2)};
  expectMatchesReference(obstacles, rectangle(0, 0, 10, 10));
}

TEST(BiggestCircle, CrossingAndTouchingSegmentsAreSplit) {
  std::vector<Segment> obstacles{seg(1, 1, 9, 9), seg(1, 9, 9, 1), seg(5, 5, 5, 9.5), seg(3, 3, 3, 0)};
  expectMatchesReference(obstacles, rectangle(0, 0, 10, 10));
}

TEST(BiggestCircle, ObstaclesOutsideTheBoundaryAreIgnored) {
  std::vector<Segment> obstacles{seg(-50, -50, -40, 80), seg(-5, 4, 15, 7)};
  expectMatchesReference(obstacles, rectangle(0, 0, 10, 10));
}

TEST(BiggestCircle, ExcludedCentresAreSkipped) {
  // A filled disc around the centre of the square: its outline is an obstacle, and centres
  // inside it are excluded.
  std::vector<Segment> outline;
  const int n = 32;
  for (int i = 0; i < n; ++i) {
    double a = 2 * M_PI * i / n, b = 2 * M_PI * (i + 1) / n;
    outline.push_back(seg(5 + 3 * std::cos(a), 5 + 3 * std::sin(a), 5 + 3 * std::cos(b), 5 + 3 * std::sin(b)));
  }
  auto excluded = [](Vector2 p) { return (p - Vector2{5, 5}).length() < 3; };
  auto c = largestEmptyCircle(outline, rectangle(0, 0, 10, 10), excluded);
  ASSERT_TRUE(c);
  EXPECT_GT((c->center - Vector2{5, 5}).length(), 3);
  expectMatchesReference(outline, rectangle(0, 0, 10, 10), excluded);
}

TEST(BiggestCircle, RandomSegmentsMatchTheReference) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0, 1);
  Polygon concave{{{0, 0}, {100, 10}, {90, 100}, {50, 60}, {5, 90}}};
  for (int trial = 0; trial < 135; ++trial) {
    std::vector<Segment> obstacles;
    int n = trial < 120 ? 1 + trial % 12 : 40;  // the last ones cross each other a lot
    for (int i = 0; i < n; ++i) {
      Vector2 a{u(rng) * 100, u(rng) * 100};
      double angle = u(rng) * 2 * M_PI, length = u(rng) * 40;
      obstacles.push_back({a, a + Vector2{std::cos(angle), std::sin(angle)} * length});
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectMatchesReference(obstacles, trial % 3 == 2 ? concave : rectangle(0, 0, 100, 100));
  }
}

// The incremental search answers as a search from scratch over the same obstacles: discs
// placed into the circles found (an ornament's growth), and batches of random segments.
TEST(BiggestCircle, IncrementalSearchMatchesASearchFromScratch) {
  Polygon box = rectangle(0, 0, 100, 60);
  EmptyCircleSearch search(box);
  std::vector<Segment> all;
  std::vector<std::pair<Vector2, double>> discs;
  auto excluded = [&](Vector2 p) {
    for (const auto& [c, r] : discs)
      if ((p - c).length() < r) return true;
    return false;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int step = 0; step < 150; ++step) {
    auto incremental = search.find(excluded);
    auto scratch = largestEmptyCircle(all, box, excluded);
    ASSERT_EQ(incremental.has_value(), scratch.has_value());
    if (!incremental) break;
    ASSERT_NEAR(incremental->radius, scratch->radius, 1e-7 * 100) << "step " << step;
    if (step % 10 == 9) {  // now and then a few random segments instead of a disc
      for (int i = 0; i < 3; ++i) {
        Vector2 a{u(rng) * 100, u(rng) * 60};
        Segment s{a, a + Vector2{u(rng) - 0.5, u(rng) - 0.5} * 20};
        search.add(s), all.push_back(s);
      }
      continue;
    }
    double r = 0.9 * incremental->radius;
    const int n = 16;
    for (int i = 0; i < n; ++i) {
      double a = 2 * M_PI * i / n, b = 2 * M_PI * (i + 1) / n;
      Segment s{incremental->center + Vector2{std::cos(a), std::sin(a)} * r,
                incremental->center + Vector2{std::cos(b), std::sin(b)} * r};
      search.add(s), all.push_back(s);
    }
    discs.emplace_back(incremental->center, r);
  }
}

TEST(BiggestCircle, DeterministicAnswers) {
  std::vector<Segment> obstacles{seg(1, 1, 7, 3), seg(2, 8, 9, 6), seg(5, 0, 5, 10)};
  auto a = largestEmptyCircle(obstacles, rectangle(0, 0, 10, 10));
  auto b = largestEmptyCircle(obstacles, rectangle(0, 0, 10, 10));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->center, b->center);
  EXPECT_EQ(a->radius, b->radius);
}

TEST(BiggestCircle, BadInputIsRejectedWithAMessage) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message([&] { largestEmptyCircle(std::vector{seg(nan, 0, 1, 1)}, rectangle(0, 0, 10, 10)); }),
            "largestEmptyCircle: an obstacle has a non-finite coordinate");
  EXPECT_EQ(message([&] { largestEmptyCircle({}, rectangle(0, 0, nan, 10)); }),
            "largestEmptyCircle: the boundary has a non-finite coordinate");
  EXPECT_EQ(message([&] { largestEmptyCircle({}, Polygon{{{0, 0}, {1, 1}}}); }),
            "largestEmptyCircle: the boundary needs at least 3 points");
  EXPECT_EQ(message([&] { largestEmptyCircle({}, Polygon{{{0, 0}, {1, 1}, {2, 2}}}); }),
            "largestEmptyCircle: the boundary encloses no area");
}

}  // namespace
}  // namespace deco
