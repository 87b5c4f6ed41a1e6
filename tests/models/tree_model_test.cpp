// The Tree model (src/models/tree_model.h): deterministic, every parameter of Photoshop's Tree
// panel changes the drawing, bad values are refused naming the parameter, trees stand on the
// path's start (or the bottom centre) and grow up (-y), the species give visibly different
// silhouettes, the light shades the side it comes from, and a tree draws fast.
#include "models/tree_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/prng.h"
#include "render/command_list.h"

namespace deco {
namespace {

VectorValue colour(double r, double g, double b) { return {{r, g, b, 0}, 3}; }

ModelContext area(double width = 800, double height = 600, std::vector<std::vector<Vector3>> paths = {}) {
  ModelContext c;
  c.size = {width, height, 0};
  c.paths = std::move(paths);
  return c;
}

// Runs the model in `context` with the engine's generator seeded by `seed`.
CommandList draw(const ModelParameters& parameters, ModelContext context, uint32_t seed = 1) {
  auto prng = std::make_shared<Prng>(seed);
  context.random = [prng] { return prng->nextDouble(); };
  CommandList out;
  Recorder api(out);
  TreeModel().run(parameters, context, api);
  return out;
}

// The filled shapes drawn: each polygon's points (a circle as its bounding square's corners) with
// the fill colour it was drawn in.
struct Shape {
  std::vector<Vector2> points;
  Color fill;
};
std::vector<Shape> shapes(const CommandList& list) {
  std::vector<Shape> out;
  Color fill;
  const auto& d = list.data;
  for (size_t i = 0; i < d.size(); i += commandLength(d, i)) {
    switch (static_cast<Op>(static_cast<int>(d[i]))) {
      case Op::Color:
        if (d[i + 1] == static_cast<int>(ColorKind::Fill)) fill = {d[i + 2], d[i + 3], d[i + 4], d[i + 5]};
        break;
      case Op::Polygon: {
        Shape s{{}, fill};
        for (int k = 0; k < d[i + 1]; ++k) s.points.push_back({d[i + 2 + 3 * k], d[i + 3 + 3 * k]});
        out.push_back(std::move(s));
        break;
      }
      case Op::Circle: {
        double x = d[i + 1], y = d[i + 2], r = d[i + 4];
        out.push_back({{{x - r, y - r}, {x + r, y - r}, {x + r, y + r}, {x - r, y + r}}, fill});
        break;
      }
      default: break;
    }
  }
  return out;
}

struct Box {
  double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
  double width() const { return maxX - minX; }
  double height() const { return maxY - minY; }
};
Box bounds(const std::vector<Shape>& drawn) {
  Box b;
  for (const Shape& s : drawn)
    for (Vector2 p : s.points)
      b.minX = std::min(b.minX, p.x), b.maxX = std::max(b.maxX, p.x), b.minY = std::min(b.minY, p.y), b.maxY = std::max(b.maxY, p.y);
  return b;
}
Vector2 centroid(const std::vector<Shape>& drawn) {
  Vector2 sum;
  size_t n = 0;
  for (const Shape& s : drawn)
    for (Vector2 p : s.points) sum = sum + p, ++n;
  return sum / double(n);
}
double luminance(Color c) { return 0.3 * c.r + 0.59 * c.g + 0.11 * c.b; }

std::string failure(const ModelParameters& parameters) {
  CommandList out;
  Recorder api(out);
  try {
    TreeModel().run(parameters, area(), api);
  } catch (const ModelError& e) {
    EXPECT_TRUE(out.empty()) << "drew before refusing: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

TEST(TreeModel, TheSameParametersAndSeedDrawTheSameCalls) {
  ModelParameters p{{"mTreeType", 7.0}, {"leavesAmount", 80.0}};
  CommandList a = draw(p, area()), b = draw(p, area());
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a.data, b.data);
  EXPECT_NE(draw(p, area(), 2).data, a.data) << "the engine's seed takes part";
}

TEST(TreeModel, EveryParameterChangesTheDrawing) {
  // Maple Tree 1 (its own leaves are not leaf shape 0), with a long path for `arrange`.
  const ModelParameters base{{"mTreeType", 3.0}};
  ModelContext path = area(1600, 600, {{{100, 550, 0}, {1500, 550, 0}}});
  CommandList reference = draw(base, path);
  const std::map<std::string, Variant> changes = {
      {"mTreeType", 10.0},       {"lightDirection", 160.0},          {"tilt", 20.0},
      {"leavesAmount", 90.0},    {"leavesSize", 170.0},              {"leavesHeight", 220.0},
      {"trunkWidth", 190.0},     {"defaultLeaves", false},           {"leavesColor", colour(0.9, 0.1, 0.1)},
      {"leafColor", colour(0.9, 0.1, 0.1)}, {"stemsColor", colour(0.1, 0.1, 0.9)}, {"stemColor", colour(0.1, 0.1, 0.9)},
      {"flatLeaves", true},      {"noiseLeaves", true},              {"flatStems", true},
      {"leavesLock", true},      {"randShape", 7.0},                 {"arrange", 5.0},
  };
  for (const auto& [name, value] : changes) {
    ModelParameters p = base;
    p[name] = value;
    EXPECT_NE(draw(p, path).data, reference.data) << name << " made no difference";
  }
  // leavesType counts when the species' own leaves are off.
  ModelParameters own = base;
  own["defaultLeaves"] = false;
  ModelParameters typed = own;
  typed["leavesType"] = 7.0;
  EXPECT_NE(draw(own, path).data, draw(typed, path).data);
  // Booleans may come as 0/1 numbers.
  ModelParameters number = base;
  number["flatLeaves"] = 1.0;
  ModelParameters flag = base;
  flag["flatLeaves"] = true;
  EXPECT_EQ(draw(number, path).data, draw(flag, path).data);
}

TEST(TreeModel, OutOfRangeValuesAreRefusedNamingTheParameter) {
  const std::vector<std::tuple<std::string, Variant, std::string>> cases = {
      {"mTreeType", 34.0, "mTreeType: expected a number from 0 to 33, got 34"},
      {"mTreeType", 2.5, "mTreeType: expected a whole number from 0 to 33, got 2.5"},
      {"lightDirection", 181.0, "lightDirection: expected a number from 0 to 180, got 181"},
      {"tilt", 25.0, "tilt: expected a number from 0 to 24, got 25"},
      {"leavesAmount", -1.0, "leavesAmount: expected a number from 0 to 100, got -1"},
      {"leavesSize", 201.0, "leavesSize: expected a number from 0 to 200, got 201"},
      {"leavesHeight", 69.0, "leavesHeight: expected a number from 70 to 300, got 69"},
      {"trunkWidth", 250.0, "trunkWidth: expected a number from 0 to 200, got 250"},
      {"leavesType", 26.0, "leavesType: expected a number from 0 to 25, got 26"},
      {"randShape", -1.0, "randShape: expected a number from 0 to 1000000, got -1"},
      {"arrange", 0.0, "arrange: expected a number from 1 to 100, got 0"},
      {"lightDirection", std::string("left"), "lightDirection: expected a number from 0 to 180, got a string"},
      {"flatLeaves", 2.0, "flatLeaves: expected true, false, 0 or 1, got 2"},
      {"defaultLeaves", std::string("yes"), "defaultLeaves: expected true, false, 0 or 1, got a string"},
      {"leavesColor", std::string("green"), "leavesColor: expected a colour (r, g, b in 0…1 or 0…255), got a string"},
      {"stemColor", colour(0.2, 300, 0.1), "stemColor: expected a colour (r, g, b in 0…1 or 0…255), got the component 300"},
  };
  for (const auto& [name, value, message] : cases) EXPECT_EQ(failure({{name, value}}), message);
}

TEST(TreeModel, AColourMayBeOnTheScaleOf255) {
  ModelParameters unit{{"leavesColor", colour(0.2, 0.4, 0.6)}}, bytes{{"leavesColor", colour(51, 102, 153)}};
  EXPECT_EQ(draw(unit, area()).data, draw(bytes, area()).data);
}

TEST(TreeModel, ATreeStandsOnThePathsStartAndGrowsUp) {
  // A path shorter than the spacing: one tree, at its start.
  std::vector<Shape> drawn = shapes(draw({}, area(800, 600, {{{200, 400, 0}, {260, 420, 0}}})));
  Box box = bounds(drawn);
  EXPECT_NEAR(box.maxY, 400, 12) << "the base is on the path";
  EXPECT_LT(box.minY, 400 - 200) << "the crown is above it (y down)";
  std::vector<double> foot;
  for (const Shape& s : drawn)
    for (Vector2 p : s.points)
      if (p.y > box.maxY - 4) foot.push_back(p.x);
  ASSERT_FALSE(foot.empty());
  double footX = 0;
  for (double x : foot) footX += x / foot.size();
  EXPECT_NEAR(footX, 200, 15) << "the trunk stands at the path's start";
  EXPECT_NEAR(centroid(drawn).x, 200, 80) << "the crown is over it";

  // No path: the bottom centre of the area.
  std::vector<Shape> alone = shapes(draw({}, area(800, 600)));
  Box b = bounds(alone);
  EXPECT_NEAR(b.maxY, 600, 12);
  EXPECT_NEAR((b.minX + b.maxX) / 2, 400, 80);
  EXPECT_LT(b.minY, 600 - 250);
  EXPECT_GT(b.minY, 0) << "fitted into the area";
}

TEST(TreeModel, ArrangeSpacesTreesAlongThePath) {
  ModelContext path = area(3000, 600, {{{100, 550, 0}, {2900, 550, 0}}});
  auto trunks = [&](double arrange) {
    // Trunk feet: shapes reaching the path's line, in clusters along it.
    std::set<int> cells;
    for (const Shape& s : shapes(draw({{"arrange", arrange}, {"mTreeType", 6.0}}, path)))
      for (Vector2 p : s.points)
        if (p.y > 548) cells.insert(static_cast<int>(p.x / 40));
    return cells.size();
  };
  size_t sparse = trunks(100), dense = trunks(10);
  EXPECT_GT(dense, sparse + 5) << sparse << " vs " << dense;
  Box box = bounds(shapes(draw({{"arrange", 10.0}}, path)));
  EXPECT_LT(box.minX, 100) << "from the path's start";
  EXPECT_GT(box.maxX, 2800) << "to its end";
}

TEST(TreeModel, AtLeastEightSpeciesHaveSilhouettesOfTheirOwn) {
  // A silhouette: the bounding box's aspect and the crown's width in five horizontal bands.
  std::vector<std::vector<double>> signatures;
  for (int type = 0; type < kTreeTypeCount; ++type) {
    std::vector<Shape> drawn = shapes(draw({{"mTreeType", double(type)}}, area(2000, 600)));
    Box box = bounds(drawn);
    std::vector<double> signature{box.width() / box.height() / 2};
    for (int band = 0; band < 5; ++band) {
      double top = box.minY + box.height() * band / 5, bottom = top + box.height() / 5;
      double lo = 1e300, hi = -1e300;
      for (const Shape& s : drawn)
        for (Vector2 p : s.points)
          if (p.y >= top && p.y <= bottom) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
      signature.push_back(hi > lo ? (hi - lo) / box.width() : 0);
    }
    signatures.push_back(signature);
  }
  std::vector<std::vector<double>> kinds;
  for (const auto& s : signatures) {
    bool known = false;
    for (const auto& k : kinds) {
      double d = 0;
      for (size_t i = 0; i < s.size(); ++i) d = std::max(d, std::abs(s[i] - k[i]));
      known = known || d < 0.12;
    }
    if (!known) kinds.push_back(s);
  }
  EXPECT_GE(kinds.size(), 8u);
}

TEST(TreeModel, TheLightBrightensTheSideItComesFrom) {
  auto sides = [](double light) {
    std::vector<Shape> drawn = shapes(draw({{"lightDirection", light}, {"mTreeType", 15.0}}, area()));
    double left = 0, right = 0;
    int nl = 0, nr = 0;
    for (const Shape& s : drawn) {
      double x = 0;
      for (Vector2 p : s.points) x += p.x / s.points.size();
      (x < 400 ? left : right) += luminance(s.fill);
      ++(x < 400 ? nl : nr);
    }
    return left / nl - right / nr;
  };
  EXPECT_GT(sides(0), 0.02) << "light from the left";
  EXPECT_LT(sides(180), -0.02) << "light from the right";
}

TEST(TreeModel, FlatShadingDrawsOneColourForStemsAndOneForLeaves) {
  auto colours = [](const ModelParameters& p) {
    std::set<std::vector<double>> used;
    for (const Shape& s : shapes(draw(p, area()))) used.insert({s.fill.r, s.fill.g, s.fill.b});
    return used.size();
  };
  EXPECT_EQ(colours({{"flatLeaves", true}, {"flatStems", true}}), 2u);
  EXPECT_GT(colours({}), 10u);
  EXPECT_GT(colours({{"flatLeaves", true}, {"flatStems", true}, {"noiseLeaves", true}}), 50u) << "each leaf its own colour";
}

TEST(TreeModel, TiltLeansTheCrown) {
  double upright = centroid(shapes(draw({}, area()))).x, leaning = centroid(shapes(draw({{"tilt", 20.0}}, area()))).x;
  EXPECT_GT(leaning - upright, 25);
}

TEST(TreeModel, APreviewHasTheSameLayoutWithLessDetail) {
  ModelContext final = area(), preview = area();
  preview.isPreview = true;
  CommandList full = draw({}, final), quick = draw({}, preview);
  EXPECT_LT(quick.data.size(), full.data.size());
  Box a = bounds(shapes(full)), b = bounds(shapes(quick));
  EXPECT_NEAR(a.maxY, b.maxY, 2);
  EXPECT_NEAR(a.height(), b.height(), 0.1 * a.height());
}

TEST(TreeModel, SmallLeavesAreNotMoreLeaves) {
  for (double type : {0.0, 14.0}) {
    size_t normal = shapes(draw({{"mTreeType", type}, {"leavesAmount", 100.0}}, area())).size();
    size_t tiny = shapes(draw({{"mTreeType", type}, {"leavesAmount", 100.0}, {"leavesSize", 1.0}}, area())).size();
    EXPECT_LE(tiny, normal) << treeTypeName(int(type));
  }
}

TEST(TreeModel, EveryTypeDrawsWellUnderASecond) {
  double slowest = 0;
  for (int type = 0; type < kTreeTypeCount; ++type) {
    auto start = std::chrono::steady_clock::now();
    for (double size : {1.0, 200.0}) {
      CommandList out = draw({{"mTreeType", double(type)}, {"leavesAmount", 100.0}, {"leavesSize", size}}, area());
      EXPECT_FALSE(out.empty()) << treeTypeName(type);
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 2;
    slowest = std::max(slowest, seconds);
  }
  EXPECT_LT(slowest, 0.5) << "the slowest type took " << slowest << " s";
}

}  // namespace
}  // namespace deco
