#include "render/path_canvas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "render/scene.h"

namespace deco {
namespace {

struct Emitted {
  Path path;  // empty for a circle
  Vector2 center;
  double radius = 0;
  Style style;
  PathKind kind = PathKind::Stroke;
};

// Records what a PathCanvas emits, in scene coordinates.
class CapturingCanvas final : public PathCanvas {
 public:
  explicit CapturingCanvas(const Scene& scene, const Frame& toOutput = Frame::identity())
      : PathCanvas(scene.instances, toOutput) {}
  std::vector<Emitted> emitted;

 protected:
  void emitPath(const Path& path, const Style& style, PathKind kind) override {
    emitted.push_back({path, {}, 0, style, kind});
  }
  void emitCircle(Vector2 center, double radius, const Style& style) override {
    emitted.push_back({{}, center, radius, style, PathKind::FillStroke});
  }
  void emitImage(uint32_t, const Image&, const Affine2&, const Style&, const ImageBlending&) override {}
};

Vector2 endPoint(const Path& path) {
  const PathSegment& last = path.segments.back();
  return last.type == PathSegment::Type::Cubic ? last.points[2] : last.points[0];
}

void expectNear(Vector2 p, double x, double y, double eps = 1e-12) {
  EXPECT_NEAR(p.x, x, eps);
  EXPECT_NEAR(p.y, y, eps);
}

std::vector<Emitted> draw(const Scene& scene) {
  CapturingCanvas canvas(scene);
  replay(scene.frame, canvas);
  return canvas.emitted;
}

TEST(PathCanvas, LineRunsFromAToBUnderTheTransform) {
  Scene scene;
  SceneRecorder r(scene);
  r.multMatrix(Frame::translation({1, 2, 0}));
  r.line({0, 0, 0}, {3, 4, 0});
  auto out = draw(scene);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, PathKind::Stroke);
  ASSERT_EQ(out[0].path.segments.size(), 2u);
  expectNear(out[0].path.segments[0].points[0], 1, 2);
  expectNear(endPoint(out[0].path), 4, 6);
}

TEST(PathCanvas, ArcOfRadiusOneAndNinetyDegreesEndsAtOneOne) {
  Scene scene;
  SceneRecorder(scene).arc(1, 90);
  auto out = draw(scene);
  ASSERT_EQ(out.size(), 1u);
  const Path& path = out[0].path;
  ASSERT_EQ(path.segments.size(), 2u);  // one cubic for 90°
  expectNear(path.segments[0].points[0], 0, 0);
  expectNear(endPoint(path), 1, 1);
  // It leaves the origin along +y, the heading.
  EXPECT_NEAR(path.segments[1].points[0].x, 0, 1e-12);
  EXPECT_GT(path.segments[1].points[0].y, 0);
}

TEST(PathCanvas, ArcsSplitIntoQuartersAndStayOnTheCircle) {
  Scene scene;
  SceneRecorder(scene).arc(2, 270);
  auto out = draw(scene);
  ASSERT_EQ(out.size(), 1u);
  const Path& path = out[0].path;
  ASSERT_EQ(path.segments.size(), 4u);
  expectNear(path.segments[1].points[2], 2, 2);
  expectNear(path.segments[2].points[2], 4, 0);
  expectNear(path.segments[3].points[2], 2, -2);
  Scene negative;
  SceneRecorder(negative).arc(1, -90);  // the other way round the centre
  expectNear(endPoint(draw(negative)[0].path), 1, -1);
}

TEST(PathCanvas, BezierPartStartsAndEndsOnTheCurveAtMintAndMaxt) {
  Vector3 p0{0, 0, 0}, p1{0, 1, 0}, p2{1, 1, 0}, p3{1, 0, 0};
  auto at = [&](double t) {
    double s = 1 - t;
    return p0 * (s * s * s) + p1 * (3 * s * s * t) + p2 * (3 * s * t * t) + p3 * (t * t * t);
  };
  Scene scene;
  SceneRecorder(scene).bezier(p0, p1, p2, p3, 0.25, 0.75);
  auto out = draw(scene);
  ASSERT_EQ(out.size(), 1u);
  const Path& path = out[0].path;
  ASSERT_EQ(path.segments.size(), 2u);
  expectNear(path.segments[0].points[0], at(0.25).x, at(0.25).y);
  expectNear(endPoint(path), at(0.75).x, at(0.75).y);
  // The split piece's midpoint is the original curve at t = 0.5.
  const auto& c = path.segments[1].points;
  Vector2 a = path.segments[0].points[0];
  Vector2 mid = (a + c[0] * 3 + c[1] * 3 + c[2]) / 8;
  expectNear(mid, at(0.5).x, at(0.5).y);
}

TEST(PathCanvas, CirclesStayCirclesOnlyUnderASimilarity) {
  Scene scene;
  SceneRecorder r(scene);
  r.multMatrix(Frame::rotation(30, {0, 0, 1}) * Frame::scaling({2, 2, 1}));
  r.circle({1, 0, 0}, 1.5);
  r.loadIdentity();
  r.multMatrix(Frame::scaling({2, 1, 1}));
  r.circle({0, 0, 0}, 1);
  auto out = draw(scene);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].path.segments.empty());
  EXPECT_DOUBLE_EQ(out[0].radius, 3);
  expectNear(out[0].center, 2 * std::cos(std::numbers::pi / 6), 2 * std::sin(std::numbers::pi / 6));
  EXPECT_EQ(out[1].kind, PathKind::FillStroke);
  ASSERT_EQ(out[1].path.segments.size(), 6u);  // move, four cubics, close
  expectNear(out[1].path.segments[0].points[0], 2, 0);
  expectNear(out[1].path.segments[2].points[2], -2, 0);
}

TEST(PathCanvas, SkipsPrimitivesWithNonFiniteCoordinates) {
  double inf = std::numeric_limits<double>::infinity();
  double nan = std::numeric_limits<double>::quiet_NaN();
  Scene scene;
  SceneRecorder r(scene);
  r.line({0, 0, 0}, {nan, 0, 0});
  r.point({inf, 0, 0});
  r.circle({0, 0, 0}, inf);
  r.arc(1, nan);
  r.bezier({}, {}, {}, {1, 1, 0}, 0, nan);
  std::vector<Vector3> polygon{{0, 0, 0}, {1, 0, 0}, {0, inf, 0}};
  r.polygon(polygon);
  r.pushMatrix();
  r.multMatrix(Frame::scaling({1e308, 1e308, 1}));
  r.line({0, 0, 0}, {10, 0, 0});  // overflows once transformed
  r.popMatrix();
  r.line({0, 0, 0}, {1, 0, 0});
  auto out = draw(scene);
  ASSERT_EQ(out.size(), 1u);
  expectNear(endPoint(out[0].path), 1, 0);
}

TEST(PathCanvas, InstancesDrawInPlaceWithTheirOwnStyleAndLeaveTheCallersAlone) {
  Scene scene;
  SceneRecorder r(scene);
  r.lineWidth(4);
  r.beginInstance("leaf");
  r.line({0, 0, 0}, {1, 0, 0});
  r.loadIdentity();  // the instance's identity, not the scene's
  r.color(ColorKind::Stroke, {1, 0, 0, 1});
  r.point({0, 1, 0});
  r.drawInstance("leaf");  // recursion draws nothing
  r.endInstance();
  r.lineWidth(1);
  r.multMatrix(Frame::translation({10, 0, 0}));
  r.drawInstance("leaf");
  r.line({0, 0, 0}, {0, 1, 0});
  auto out = draw(scene);
  ASSERT_EQ(out.size(), 5u);
  expectNear(endPoint(out[2].path), 11, 0);
  EXPECT_EQ(out[2].style.lineWidth, 4);  // the style the instance was defined with
  expectNear(endPoint(out[3].path), 10, 1);
  EXPECT_EQ(out[3].style.stroke, (Color{1, 0, 0, 1}));
  expectNear(endPoint(out[4].path), 10, 1);  // caller's transform and style are back
  EXPECT_EQ(out[4].style.lineWidth, 1);
  EXPECT_EQ(out[4].style.stroke, (Color{0, 0, 0, 1}));
}

TEST(PathCanvas, PointIsAZeroLengthStroke) {
  Scene scene;
  SceneRecorder(scene).point({2, 3, 0});
  auto out = draw(scene);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, PathKind::Stroke);
  ASSERT_EQ(out[0].path.segments.size(), 2u);
  expectNear(out[0].path.segments[0].points[0], 2, 3);
  expectNear(out[0].path.segments[1].points[0], 2, 3);
}

// The canvas computes only the x and y rows of toOutput × ctm; the points must be exactly those
// of the full product, bit for bit (output bytes depend on them).
TEST(PathCanvas, PointsAreExactlyThoseOfTheFullTransform) {
  std::mt19937_64 random(7);
  auto uniform = [&](double range) {
    return std::uniform_real_distribution<double>(-range, range)(random);
  };
  auto vector = [&](double range) {
    return Vector3{uniform(range), uniform(range), uniform(range)};
  };
  for (int trial = 0; trial < 200; ++trial) {
    Frame toOutput = Frame::translation(vector(500)) * Frame::rotation(uniform(180), vector(1)) *
                     Frame::scaling({uniform(50), -uniform(50), uniform(2)});
    Frame f1 = Frame::rotation(uniform(180), vector(1)) * Frame::translation(vector(10));
    Frame f2 = Frame::scaling(vector(3)) * Frame::rotation(uniform(180), {0, 0, 1});
    Vector3 a = vector(5), b = vector(5), c = vector(5);
    Scene scene;
    SceneRecorder r(scene);
    r.multMatrix(f1);
    r.multMatrix(f2);
    r.line(a, b);
    r.point(c);
    std::vector<Vector3> triangle{a, b, c};
    r.polygon(triangle);
    CapturingCanvas canvas(scene, toOutput);
    replay(scene.frame, canvas);

    RenderState state;
    state.multMatrix(f1);
    state.multMatrix(f2);
    Frame m = toOutput * state.ctm();
    auto expectExactly = [&](Vector2 got, Vector3 p) {
      Vector2 want = m.applyToPoint(p).xy();
      EXPECT_EQ(got.x, want.x);
      EXPECT_EQ(got.y, want.y);
    };
    ASSERT_EQ(canvas.emitted.size(), 3u);
    expectExactly(canvas.emitted[0].path.segments[0].points[0], a);
    expectExactly(canvas.emitted[0].path.segments[1].points[0], b);
    expectExactly(canvas.emitted[1].path.segments[0].points[0], c);
    expectExactly(canvas.emitted[1].path.segments[1].points[0], c);
    for (int i = 0; i < 3; ++i)
      expectExactly(canvas.emitted[2].path.segments[i].points[0], triangle[i]);
  }
}

}  // namespace
}  // namespace deco
