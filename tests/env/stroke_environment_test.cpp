// The Stroke environment (src/env/stroke_environment.h) and its path smoothing
// (src/env/bezier_fit.h): geometry properties of the bent art, and the errors of bad arguments.
#include "env/stroke_environment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>

#include "core/bezier.h"
#include "core/segment.h"
#include "env/bezier_fit.h"
#include "env_test_support.h"
#include "null_host.h"

namespace deco {
namespace {

using test::errorOf;
using test::geometry;

Variant vec(double x, double y) { return VectorValue{Vector4{x, y, 0, 0}, 3}; }

Args points(const std::vector<Vector2>& ps) {
  Args a;
  for (Vector2 p : ps) a.push_back(vec(p.x, p.y));
  return a;
}

// The art: a rectangle x ∈ [0, 10], y ∈ [-1, 1] (its box), plus a line along its middle.
GeometryRef rectangleArt() {
  return geometry([](RenderAPI& api) {
    std::vector<Vector3> r{{0, -1, 0}, {10, -1, 0}, {10, 1, 0}, {0, 1, 0}};
    api.polygon(r);
    api.line({0, 0, 0}, {10, 0, 0});
  });
}

// The smallest distance from p to a polyline through dense samples of the cubics.
double distanceToCurve(Vector2 p, const std::vector<Cubic2>& curve) {
  double best = INFINITY;
  for (const Cubic2& c : curve) {
    Vector2 last = c[0];
    for (int k = 1; k <= 2000; ++k) {
      Vector2 q = bezierPoint(c, k / 2000.0);
      best = std::min(best, segmentDistanceSquared(p, last, q));
      last = q;
    }
  }
  return std::sqrt(best);
}

struct StrokeEnv : ::testing::Test {
  test::NullHost host;
  StrokeEnvironment env{"EnvironmentStroke", host};
};

TEST(BezierFit, EveryPointLiesWithinTheToleranceAndNoisyPointsAreSmoothedIntoFewCubics) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  std::vector<Vector2> d;
  for (int i = 0; i <= 200; ++i) {
    double x = i * 0.5;
    d.push_back({x + noise(rng), 10 * std::sin(x / 8) + noise(rng)});
  }
  for (double tolerance : {0.0, 0.05, 0.5, 2.0}) {
    std::vector<Cubic2> curve = fitBeziers(d, tolerance);
    EXPECT_EQ(curve.front()[0], d.front());
    EXPECT_EQ(curve.back()[3], d.back());
    for (size_t i = 1; i < curve.size(); ++i) {
      EXPECT_EQ(curve[i][0], curve[i - 1][3]);  // end to end
      Vector2 in = (curve[i - 1][3] - curve[i - 1][2]).normalized(), out = (curve[i][1] - curve[i][0]).normalized();
      EXPECT_NEAR(in.cross(out), 0, 1e-9) << "a corner at joint " << i;  // tangent-continuous
      EXPECT_GT(in.dot(out), 0);
    }
    for (Vector2 p : d) EXPECT_LE(distanceToCurve(p, curve), tolerance * 1.01 + 1e-6) << "tolerance " << tolerance;
    if (tolerance >= 0.5) EXPECT_LT(curve.size(), 20u) << "tolerance " << tolerance;
  }
}

TEST(BezierFit, RejectsTooFewPointsANonFinitePointAndABadTolerance) {
  std::vector<Vector2> one{{1, 1}, {1, 1}, {1, 1}};
  EXPECT_THROW(fitBeziers(one, 1), std::invalid_argument);
  std::vector<Vector2> nan{{0, 0}, {NAN, 1}};
  EXPECT_THROW(fitBeziers(nan, 1), std::invalid_argument);
  std::vector<Vector2> two{{0, 0}, {1, 1}};
  EXPECT_THROW(fitBeziers(two, -1), std::invalid_argument);
  EXPECT_THROW(fitBeziers(two, INFINITY), std::invalid_argument);
}

TEST_F(StrokeEnv, AStraightPathLeavesTheArtOnlyScaled) {
  env.setPath({points({{100, 50}, {130, 50}, {160, 50}}), 0.0});
  env.setArt({rectangleArt()});
  EXPECT_NEAR(env.length(), 60, 1e-9);
  // Art 10 × 2 on a path of 60: the proportions are kept, width 12; x ↦ 100 + 6x, y ↦ 50 + 6y.
  auto pieces = env.bentArt();
  ASSERT_EQ(pieces.size(), 2u);
  for (const auto& piece : pieces)
    for (Vector2 p : piece.points) {
      EXPECT_GE(p.x, 100 - 1e-9);
      EXPECT_LE(p.x, 160 + 1e-9);
      EXPECT_TRUE(std::abs(p.y - 44) < 1e-9 || std::abs(p.y - 56) < 1e-9 || std::abs(p.y - 50) < 1e-9) << p.y;
    }
  EXPECT_EQ(pieces[0].kind, OutlinePiece::Kind::Closed);
  EXPECT_NEAR(pieces[0].points[0].x, 100, 1e-9);
  EXPECT_NEAR(pieces[0].points[0].y, 44, 1e-9);
  // With a width of 4 the scale across is 4 / 2.
  env.setWidth({4.0});
  auto narrow = env.bentArt();
  for (Vector2 p : narrow[0].points) EXPECT_TRUE(std::abs(std::abs(p.y - 50) - 2) < 1e-9) << p.y;
}

TEST_F(StrokeEnv, TheArtFollowsACurvedPathFromItsStartToItsEnd) {
  // A quarter circle of radius 100 about the origin, from (100, 0) to (0, 100), as points.
  std::vector<Vector2> arc;
  for (int i = 0; i <= 40; ++i) {
    double a = i * std::numbers::pi / 80;
    arc.push_back({100 * std::cos(a), 100 * std::sin(a)});
  }
  env.setPath({points(arc), 0.01});
  env.setArt({rectangleArt()});
  env.setWidth({Variant(points({{0, 10}, {1, 10}}))});
  EXPECT_NEAR(env.length(), 50 * std::numbers::pi, 0.05);
  auto pieces = env.bentArt();
  // The middle line (art y = 0): x = 0 lands at the path's start, x = 10 at its end, and every
  // point of it on the path.
  const auto& middle = pieces[1].points;
  EXPECT_NEAR(middle.front().x, 100, 1e-9);
  EXPECT_NEAR(middle.front().y, 0, 1e-9);
  EXPECT_NEAR(middle.back().x, 0, 1e-9);
  EXPECT_NEAR(middle.back().y, 100, 1e-9);
  EXPECT_GT(middle.size(), 20u);  // cut to follow the curve
  for (Vector2 p : middle) EXPECT_NEAR(p.length(), 100, 0.02);
  // The rectangle's long sides at ±width/2 along the normal (left of travel: inwards here).
  for (Vector2 p : pieces[0].points) {
    double r = p.length();
    EXPECT_TRUE(std::abs(r - 95) < 0.03 || std::abs(r - 105) < 0.03) << r;
  }
  EXPECT_NEAR(pieces[0].points[0].length(), 105, 0.01);  // art (0, -1): right of the start
}

TEST_F(StrokeEnv, TheWidthProfileIsHonoured) {
  env.setPath({points({{0, 0}, {100, 0}}), 0.0});
  env.setArt({rectangleArt()});
  env.setWidth({Variant(points({{0, 0}, {0.5, 20}, {1, 4}}))});
  EXPECT_DOUBLE_EQ(env.width(0), 0);
  EXPECT_DOUBLE_EQ(env.width(0.25), 10);
  EXPECT_DOUBLE_EQ(env.width(0.75), 12);
  // The top edge of the rectangle (art y = 1) is at half the width at each x.
  auto bent = env.bentArt();
  for (Vector2 p : bent[0].points) {
    double f = p.x / 100;
    EXPECT_NEAR(std::abs(p.y), env.width(f) / 2, 1e-9) << "at x " << p.x;
  }
  // Constant beyond the first and last point.
  env.setWidth({Variant(points({{0.2, 6}, {0.8, 8}}))});
  EXPECT_DOUBLE_EQ(env.width(0.1), 6);
  EXPECT_DOUBLE_EQ(env.width(0.9), 8);
}

TEST_F(StrokeEnv, AGeometryGivesThePathToo) {
  env.setPath({geometry([](RenderAPI& api) { api.line({0, 0, 0}, {0, 50, 0}); }), 1.0});
  EXPECT_NEAR(env.length(), 50, 1e-9);
  auto [p, n] = env.along(50);
  EXPECT_NEAR(p.y, 50, 1e-9);
  EXPECT_NEAR(n.x, -1, 1e-12);  // left of travel along +y
}

TEST_F(StrokeEnv, RenderDrawsThroughTheApiWithTheArtsColours) {
  std::vector<std::string> calls;
  host.calls = &calls;
  env.setPath({points({{0, 0}, {100, 0}}), 0.0});
  env.setArt({geometry([](RenderAPI& api) {
    api.color(ColorKind::Fill, {1, 0, 0, 1});
    std::vector<Vector3> r{{0, -1, 0}, {10, -1, 0}, {10, 1, 0}, {0, 1, 0}};
    api.polygon(r);
    api.point({5, 0, 0});
  })});
  env.render({ObjectRef{1, nullptr}});
  EXPECT_EQ(calls, (std::vector<std::string>{"call Color", "call Polygon", "call Point"}));
}

TEST_F(StrokeEnv, BadArgumentsNameTheCall) {
  EXPECT_EQ(errorOf([&] { env.render({ObjectRef{1, nullptr}}); }), "render: there is no path yet (call setPath first)");
  EXPECT_EQ(errorOf([&] { env.setPath({}); }), "setPath: expected an array of points or a Geometry, then the tolerance");
  EXPECT_EQ(errorOf([&] { env.setPath({5.0}); }),
            "setPath: the first argument must be an array of points (Vector2/Vector3) or a Geometry");
  EXPECT_EQ(errorOf([&] { env.setPath({Variant(Args{vec(0, 0), 3.0})}); }), "setPath: point 2 is not a vector");
  EXPECT_EQ(errorOf([&] { env.setPath({Variant(points({{0, 0}, {0, 0}}))}); }),
            "setPath: the path needs at least two distinct points");
  EXPECT_EQ(errorOf([&] { env.setPath({points({{0, 0}, {1, 0}}), -2.0}); }),
            "setPath: the tolerance must be a finite number ≥ 0");
  EXPECT_EQ(errorOf([&] { env.setArt({5.0}); }), "setArt: the argument must be a Geometry");
  EXPECT_EQ(errorOf([&] { env.setArt({geometry([](RenderAPI&) {})}); }), "setArt: the geometry draws nothing");
  EXPECT_EQ(errorOf([&] { env.setArt({geometry([](RenderAPI& api) { api.line({1, 0, 0}, {1, 5, 0}); })}); }),
            "setArt: the art has no extent along x (nothing to lay along the path)");
  EXPECT_EQ(errorOf([&] { env.setWidth({Variant(points({{0.5, 1}, {0.2, 1}}))}); }),
            "setWidth: point 2: the fractions must not decrease (x 0.2 after 0.5)");
  EXPECT_EQ(errorOf([&] { env.setWidth({Variant(points({{1.5, 1}}))}); }),
            "setWidth: point 1: x (the fraction of the length) must lie in [0, 1]");
  EXPECT_EQ(errorOf([&] { env.setWidth({Variant(points({{0.5, -1}}))}); }), "setWidth: point 1: y (the width) must be ≥ 0");
  EXPECT_EQ(errorOf([&] { env.setWidth({-3.0}); }), "setWidth: the width must be a finite number ≥ 0");
  env.setPath({Variant(points({{0, 0}, {1, 0}}))});
  EXPECT_EQ(errorOf([&] { env.render({ObjectRef{1, nullptr}}); }), "render: there is no art yet (call setArt first)");
  env.setArt({rectangleArt()});
  EXPECT_EQ(errorOf([&] { env.render({rectangleArt()}); }),
            "render: the argument is a Geometry; pass a RenderAPI (RenderAPI, or an environment)");
  EXPECT_EQ(errorOf([&] { env.render({}); }), "render: the argument must be a RenderAPI (RenderAPI, or an environment)");
  EXPECT_EQ(errorOf([&] { env.query({1.0}); }), "query: the Stroke answers query() without arguments");
}

}  // namespace
}  // namespace deco
