// The Flame model (src/models/flame_model.h) driven from C++: what it draws for Photoshop CC's
// Flame panel values, seen through the render calls it makes.
#include "models/flame_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "render/bounds.h"
#include "render/command_list.h"
#include "render/state_tracking_api.h"

namespace deco {
namespace {

// A context with one horizontal path from (100, 300) to (500, 300) in a 600 × 400 area.
ModelContext pathContext(double seed = 0.25) {
  ModelContext context;
  context.paths = {{{100, 300, 0}, {300, 300, 0}, {500, 300, 0}}};
  context.size = {600, 400, 0};
  context.random = [seed]() mutable { return seed; };
  return context;
}

CommandList record(const ModelParameters& parameters, const ModelContext& context) {
  CommandList calls;
  Recorder recorder(calls);
  FlameModel().run(parameters, context, recorder);
  return calls;
}

Bounds2 boundsOf(const ModelParameters& parameters, const ModelContext& context) {
  return geometryBounds(record(parameters, context));
}

// The filled shapes drawn, with the fill colour each was drawn in.
struct Shape {
  Color fill;
  std::vector<Vector3> points;  // a polygon's; a circle's centre
  double radius = 0;            // a circle's
};
struct Drawing {
  std::vector<Shape> shapes;
  // The shapes drawn in the last colour used: the flames' cores.
  std::vector<Shape> cores() const {
    std::vector<Shape> out;
    for (const Shape& s : shapes)
      if (s.fill == shapes.back().fill) out.push_back(s);
    return out;
  }
};
class ShapeLog : public StateTrackingAPI {
 public:
  explicit ShapeLog(Drawing& out) : out_(out) {}
  void polygon(std::span<const Vector3> points) override {
    out_.shapes.push_back({state_.style().fill, {points.begin(), points.end()}});
  }
  void circle(Vector3 centre, double radius) override { out_.shapes.push_back({state_.style().fill, {centre}, radius}); }

 private:
  Drawing& out_;
};

Drawing shapesOf(const ModelParameters& parameters, const ModelContext& context) {
  Drawing drawing;
  ShapeLog log(drawing);
  FlameModel().run(parameters, context, log);
  return drawing;
}

std::string errorOf(const ModelParameters& parameters) {
  try {
    record(parameters, pathContext());
  } catch (const ModelError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FlameModel, SameSeedAndParametersDrawTheSame) {
  ModelParameters p = {{"mFlameType", 2.0}, {"style", 2.0}};
  EXPECT_EQ(record(p, pathContext()).data, record(p, pathContext()).data);
  EXPECT_NE(record(p, pathContext(0.25)).data, record(p, pathContext(0.75)).data);
}

TEST(FlameModel, EveryParameterChangesTheDrawing) {
  struct Case {
    const char* name;
    Variant value;
    double type;  // the flame type the parameter applies to
  };
  const std::vector<Case> cases = {
      {"mFlameType", 3.0, 1},
      {"length", 320.0, 2},
      {"randHeight", true, 2},
      {"width", 120.0, 2},
      {"angle", 90.0, 3},
      {"angle", 30.0, 5},
      {"interval", 150.0, 2},
      {"adjustInterval", false, 2},
      {"customFlameColor", true, 2},
      {"quality", 5.0, 2},
      {"turbulent", 90.0, 2},
      {"jag", 80.0, 2},
      {"opacity", 40.0, 2},
      {"lines", 20.0, 2},
      {"alignment", 0.0, 2},
      {"style", 2.0, 2},
      {"style", 3.0, 2},
      {"shape", 1.0, 2},
      {"shape", 3.0, 2},
      {"shape", 4.0, 2},
      {"shape", 5.0, 2},
      {"randShape", 7.0, 2},
      {"arrange", 100.0, 2},
      {"length", 100.0, 6},
      {"width", 20.0, 6},
      {"turbulent", 100.0, 6},
      {"customFlameColor", true, 6},
  };
  for (const Case& c : cases) {
    ModelParameters base = {{"mFlameType", c.type}};
    ModelParameters changed = base;
    changed[c.name] = c.value;
    EXPECT_NE(record(base, pathContext()).data, record(changed, pathContext()).data) << c.name << " on type " << c.type;
  }
  // flameColor shows only with customFlameColor.
  ModelParameters custom = {{"customFlameColor", true}};
  ModelParameters green = custom;
  green["flameColor"] = VectorValue{{0.1, 0.9, 0.2, 1}, 3};
  EXPECT_NE(record(custom, pathContext()).data, record(green, pathContext()).data);
  // Photoshop's 0…255 colours and the 0…1 ones are the same colour.
  ModelParameters green255 = custom;
  green255["flameColor"] = VectorValue{{25.5, 229.5, 51, 1}, 3};
  EXPECT_EQ(record(green, pathContext()).data, record(green255, pathContext()).data);
}

TEST(FlameModel, OutOfRangeValuesAreRejectedWithTheParameterName) {
  const std::vector<std::pair<const char*, Variant>> cases = {
      {"mFlameType", 0.0},  {"mFlameType", 7.0},  {"mFlameType", 1.5}, {"length", 5.0},      {"width", 4.0},
      {"width", 1001.0},    {"angle", -1.0},      {"angle", 361.0},    {"interval", 9.0},    {"interval", 201.0},
      {"quality", 6.0},     {"turbulent", 101.0}, {"jag", -5.0},       {"opacity", 101.0},   {"lines", 1.0},
      {"lines", 31.0},      {"alignment", 120.0}, {"style", 4.0},      {"shape", 6.0},       {"randShape", -1.0},
      {"arrange", 101.0},   {"width", "wide"},    {"randHeight", 2.0}, {"flameColor", 3.0},  {"adjustInterval", "yes"},
  };
  for (const auto& [name, value] : cases) {
    std::string message = errorOf({{name, value}});
    EXPECT_EQ(message.rfind(std::string(name) + ": expected", 0), 0u) << name << ": " << message;
  }
  EXPECT_EQ(errorOf({{"width", 1001.0}}), "width: expected a number from 5 to 1000, got 1001");
  // Nothing is drawn when a value is refused.
  CommandList calls;
  Recorder recorder(calls);
  EXPECT_THROW(FlameModel().run({{"lines", 40.0}}, pathContext(), recorder), ModelError);
  EXPECT_TRUE(calls.empty());
}

TEST(FlameModel, FlamesStandOnThePathAndRiseAboveIt) {
  for (double type : {1.0, 2.0, 3.0, 4.0, 5.0}) {
    for (double shape : {1.0, 2.0, 3.0, 4.0, 5.0}) {
      Bounds2 b = boundsOf({{"mFlameType", type}, {"shape", shape}, {"length", 200.0}, {"width", 60.0}}, pathContext());
      ASSERT_FALSE(b.empty());
      // Nothing below the path but the faint outer glow of leaning tongues (type 5's flames lean
      // up to 50°: their bases turn with them).
      EXPECT_LE(b.max.y, 300 + (type == 5 ? 30 : 10)) << "type " << type << " shape " << shape;
      EXPECT_LT(b.min.y, 300 - 140) << "type " << type << " shape " << shape;  // most of the length above it
      EXPECT_GT(b.min.x, 100 - 140) << "type " << type << " shape " << shape;
      EXPECT_LT(b.max.x, 500 + 140) << "type " << type << " shape " << shape;
    }
  }
  // The bases are on the path: the lowest point of the cores is on it.
  for (const Shape& core : shapesOf({{"mFlameType", 2.0}, {"alignment", 100.0}}, pathContext()).cores()) {
    double lowest = -1e9;
    for (Vector3 p : core.points) lowest = std::max(lowest, p.y);
    EXPECT_NEAR(lowest, 300, 2);
  }
}

TEST(FlameModel, WithoutAPathFlamesRiseFromTheBottomOfTheArea) {
  ModelContext context = pathContext();
  context.paths.clear();
  Bounds2 b = boundsOf({{"mFlameType", 2.0}}, context);
  EXPECT_LE(b.max.y, 360 + 6);
  EXPECT_LT(b.min.y, 360 - 140);
  EXPECT_LT(b.min.x, 60);
  EXPECT_GT(b.max.x, 540);
}

TEST(FlameModel, OneDirectionFollowsTheAngle) {
  // 90°: every flame points to the right (clockwise from up on screen).
  ModelContext context = pathContext();
  context.paths = {{{300, 100, 0}, {300, 300, 0}}};
  Bounds2 b = boundsOf({{"mFlameType", 3.0}, {"angle", 90.0}, {"length", 200.0}}, context);
  EXPECT_GT(b.max.x, 300 + 140);
  EXPECT_GT(b.min.x, 300 - 40);
}

TEST(FlameModel, PathDirectedFlamesPointOutOfAClosedPath) {
  ModelContext context = pathContext();
  for (bool clockwise : {true, false}) {
    std::vector<Vector3> square = {{200, 100, 0}, {400, 100, 0}, {400, 300, 0}, {200, 300, 0}, {200, 100, 0}};
    if (!clockwise) std::reverse(square.begin(), square.end());
    context.paths = {square};
    for (const Shape& core : shapesOf({{"mFlameType", 4.0}, {"length", 150.0}}, context).cores()) {
      Vector3 tip = core.points[core.points.size() / 2];  // the outline's far end
      bool outside = tip.x < 200 || tip.x > 400 || tip.y < 100 || tip.y > 300;
      EXPECT_TRUE(outside) << tip.x << ", " << tip.y << (clockwise ? " clockwise" : " anticlockwise");
    }
  }
}

TEST(FlameModel, CandleLightDrawsOneFlame) {
  // A long path, but one candle flame at its middle: every shape within one flame's reach.
  Drawing log = shapesOf({{"mFlameType", 6.0}, {"length", 120.0}, {"width", 40.0}}, pathContext());
  Bounds2 b;
  for (const Shape& s : log.shapes)
    if (s.radius == 0)
      for (Vector3 p : s.points) b.add({p.x, p.y});
  EXPECT_LT(b.max.x - b.min.x, 60);
  EXPECT_NEAR((b.max.x + b.min.x) / 2, 300, 10);
  EXPECT_LT(b.max.y, 300 + 12);
  EXPECT_NEAR(b.min.y, 300 - 120, 15);
  int halo = 0;
  for (const Shape& s : log.shapes)
    if (s.radius > 0) {
      ++halo;
      EXPECT_NEAR(s.points[0].x, 300, 1e-9);  // one halo, round the one flame
    }
  EXPECT_GT(halo, 0);
}

TEST(FlameModel, PiecesThatMeetAreOnePath) {
  // A flattened SVG path arrives one polyline a segment: still one path, one candle at its middle.
  ModelContext context = pathContext();
  context.paths = {{{100, 300, 0}, {200, 300, 0}}, {{200, 300, 0}, {500, 300, 0}}};
  Bounds2 b = boundsOf({{"mFlameType", 6.0}, {"width", 40.0}}, context);
  EXPECT_NEAR((b.max.x + b.min.x) / 2, 300, 10);
  EXPECT_EQ(shapesOf({{"mFlameType", 1.0}, {"lines", 9.0}}, context).cores().size(), 9u);
  // Apart, they are two.
  context.paths[1] = {{260, 300, 0}, {500, 300, 0}};
  EXPECT_EQ(shapesOf({{"mFlameType", 1.0}, {"lines", 9.0}}, context).cores().size(), 18u);
}

TEST(FlameModel, APointIsAPathAndManyPathsAreCapped) {
  ModelContext context = pathContext();
  context.paths = {{{300, 300, 0}}};
  for (double type = 1; type <= 6; ++type) {
    Bounds2 b = boundsOf({{"mFlameType", type}}, context);
    ASSERT_FALSE(b.empty()) << type;
    EXPECT_LT(b.min.y, 300 - 100) << type;
  }
  // 40 paths with room for 200 flames each: no more than kMaxTongues tongues in all, spread over
  // every path.
  context.paths.clear();
  for (int k = 0; k < 40; ++k) context.paths.push_back({{0, 10.0 * k, 0}, {1000, 10.0 * k, 0}});
  ModelParameters dense = {{"mFlameType", 2.0}, {"width", 5.0}, {"interval", 10.0}, {"lines", 30.0},
                           {"quality", 1.0}, {"alignment", 100.0}};
  std::vector<Shape> cores = shapesOf(dense, context).cores();
  EXPECT_LE(cores.size(), static_cast<size_t>(kMaxTongues));
  EXPECT_GT(cores.size(), static_cast<size_t>(kMaxTongues) / 2);
  std::set<long> bases;
  for (const Shape& core : cores) {
    double lowest = -1e9;
    for (Vector3 p : core.points) lowest = std::max(lowest, p.y);
    bases.insert(std::lround(lowest / 10));
  }
  EXPECT_EQ(bases.size(), 40u) << "every path has its flames";
}

TEST(FlameModel, LinesSetsTheNumberOfTongues) {
  for (double lines : {2.0, 7.0, 30.0}) {
    EXPECT_EQ(shapesOf({{"mFlameType", 1.0}, {"lines", lines}}, pathContext()).cores().size(), lines);
    // Multiple flames: `lines` tongues each.
    ModelParameters many = {{"mFlameType", 3.0}, {"lines", lines}, {"width", 100.0}, {"interval", 100.0}};
    EXPECT_EQ(shapesOf(many, pathContext()).cores().size(), 5 * lines);  // 400 px, 100 apart, end to end
  }
}

TEST(FlameModel, FlamesGlowFromRedToANearWhiteCore) {
  Drawing log = shapesOf({}, pathContext());
  std::vector<Color> colours;
  for (const Shape& s : log.shapes)
    if (colours.empty() || !(colours.back() == s.fill)) colours.push_back(s.fill);
  ASSERT_GE(colours.size(), 5u);
  EXPECT_LT(colours.front().a, 0.2);  // a faint glow first
  EXPECT_GT(colours.front().r, 2 * colours.front().g);  // dark red
  for (size_t i = 1; i < colours.size(); ++i) EXPECT_GE(colours[i].g, colours[i - 1].g);  // red → orange → yellow
  EXPECT_GT(colours.back().b, 0.7);  // a near-white core
  EXPECT_GT(colours.back().g, 0.9);
  // A custom colour tints them: a green flame.
  Drawing green = shapesOf({{"customFlameColor", true}, {"flameColor", VectorValue{{0.2, 0.9, 0.3, 1}, 3}}},
                            pathContext());
  EXPECT_GT(green.shapes[green.shapes.size() / 2].fill.g, green.shapes[green.shapes.size() / 2].fill.r);
  // Opacity scales every layer.
  Drawing faint = shapesOf({{"opacity", 50.0}}, pathContext());
  EXPECT_NEAR(faint.shapes.back().fill.a, log.shapes.back().fill.a / 2, 1e-12);
}

TEST(FlameModel, APreviewIsCoarserWithTheSameLayout) {
  ModelParameters p = {{"quality", 5.0}};
  ModelContext preview = pathContext();
  preview.isPreview = true;
  EXPECT_LT(record(p, preview).data.size() * 2, record(p, pathContext()).data.size());
  // The cores stand where they stood.
  Bounds2 a, b;
  for (const Shape& core : shapesOf(p, pathContext()).cores())
    for (Vector3 q : core.points) a.add({q.x, q.y});
  for (const Shape& core : shapesOf(p, preview).cores())
    for (Vector3 q : core.points) b.add({q.x, q.y});
  EXPECT_NEAR(a.min.y, b.min.y, 12);
  EXPECT_NEAR(a.min.x, b.min.x, 12);
  EXPECT_NEAR(a.max.x, b.max.x, 12);
}

TEST(FlameModel, ScaleSizesTheFlames) {
  ModelContext twice = pathContext();
  twice.scale = 2;
  ModelParameters p = {{"mFlameType", 6.0}, {"length", 100.0}};
  Bounds2 a = boundsOf(p, pathContext()), b = boundsOf(p, twice);
  EXPECT_NEAR((b.max.y - b.min.y) / (a.max.y - a.min.y), 2, 0.05);
}

}  // namespace
}  // namespace deco
