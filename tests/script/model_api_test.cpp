// The scriptal's ModelAPI (src/script/model_natives.h, js/model_api.js): chooseModel answers
// whether a model has the name; run grows the chosen one from the parameters object in the
// pattern-fill area — from the selected paths — and draws it into the RenderAPI it was given,
// after what the scriptal drew; a model's refusal is a JS exception naming the model and the
// parameter; run before a successful chooseModel, or outside a pattern fill, is an error.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "image/image.h"
#include "script/pattern_fill.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

class ModelAPITest : public ScriptTest {
 protected:
  void fill(std::vector<std::string> paths = {}) {
    PatternFillArea area;
    area.width = 800;
    area.height = 600;
    for (const auto& p : paths) area.selectedPaths.push_back(p);
    enterPatternFill(runtime(), area, std::make_shared<const Image>(4, 4));
  }
  // The top-level drawing of `statements`, as the frame's calls.
  std::vector<double> drawing(const std::string& statements) {
    run(statements);
    step();
    return {scene_.frame.data.begin(), scene_.frame.data.end()};
  }
  // The bounding box [minX, minY, maxX, maxY] of the polygons of the last frame.
  std::vector<double> polygonBounds() const {
    std::vector<double> b{1e300, 1e300, -1e300, -1e300};
    const auto& d = scene_.frame.data;
    for (size_t i = 0; i < d.size(); i += commandLength(d, i))
      if (static_cast<Op>(static_cast<int>(d[i])) == Op::Polygon)
        for (int k = 0; k < d[i + 1]; ++k) {
          double x = d[i + 2 + 3 * k], y = d[i + 3 + 3 * k];
          b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y)};
        }
    return b;
  }
};

TEST_F(ModelAPITest, ChooseModelAnswersWhetherAModelHasTheName) {
  fill();
  EXPECT_EQ(eval("ModelAPI.chooseModel('Tree')"), "true");
  EXPECT_EQ(eval("ModelAPI.chooseModel('Nope')"), "false");
  EXPECT_EQ(eval("ModelAPI.chooseModel('../Tree')"), "false");
  EXPECT_EQ(eval("ModelAPI.chooseModel('')"), "false");
  EXPECT_NE(errorOf("ModelAPI.chooseModel(3)").find("ModelAPI.chooseModel: expected a model name (a string), got 3"),
            std::string::npos);
}

TEST_F(ModelAPITest, RunBeforeASuccessfulChooseModelIsAnError) {
  fill();
  EXPECT_NE(errorOf("ModelAPI.run(RenderAPI, {}, 1)").find("ModelAPI.run: no model chosen: call ModelAPI.chooseModel(name) first"),
            std::string::npos);
  run("ModelAPI.chooseModel('Tree'); ModelAPI.chooseModel('Nope')");
  EXPECT_NE(errorOf("ModelAPI.run(RenderAPI, {}, 1)").find("no model chosen"), std::string::npos)
      << "a failed choice leaves no model chosen";
}

TEST_F(ModelAPITest, RunDrawsTheModelIntoTheApiAfterWhatTheScriptalDrew) {
  fill();
  std::vector<double> d = drawing("RenderAPI.Line(0, 0, 1, 1); ModelAPI.chooseModel('Tree'); ModelAPI.run(RenderAPI, {}, 1, false)");
  EXPECT_GT(count(Op::Polygon), 100u) << "stems and leaves";
  size_t firstPolygon = 0, line = 0;
  for (size_t i = 0; i < d.size(); i += commandLength(d, i)) {
    Op op = static_cast<Op>(static_cast<int>(d[i]));
    if (op == Op::Line && !line) line = i + 1;
    if (op == Op::Polygon && !firstPolygon) firstPolygon = i + 1;
  }
  ASSERT_TRUE(line && firstPolygon);
  EXPECT_LT(line, firstPolygon);
  std::vector<double> b = polygonBounds();
  EXPECT_NEAR(b[3], 600, 12) << "from the bottom of the area";
  EXPECT_NEAR((b[0] + b[2]) / 2, 400, 80) << "at its centre";
}

TEST_F(ModelAPITest, AnyObjectWithTheRenderApiMethodsGetsTheDrawingThroughThem) {
  fill();
  run("var made = {Polygon: 0, Color: 0, points: 0};\n"
      "var api = {Line: function () {}, Point: function () {}, Arc: function () {}, Bezier: function () {},\n"
      "  Circle: function () {}, setFrame: function () {}, pushMatrix: function () {}, popMatrix: function () {},\n"
      "  lineWidth: function () {}, setParameter: function () {},\n"
      "  Color: function () { made.Color++ }, Polygon: function (p) { made.Polygon++; made.points += p.length }};\n"
      "ModelAPI.chooseModel('Tree'); ModelAPI.run(api, {}, 1);");
  step();
  EXPECT_EQ(count(Op::Polygon), 0u) << "nothing went to the global RenderAPI";
  double polygons = number("made.Polygon");
  EXPECT_GT(number("made.points"), 1000);
  EXPECT_GT(number("made.Color"), 10);
  start();  // the same seed: the same tree into the global RenderAPI
  fill();
  drawing("ModelAPI.chooseModel('Tree'); ModelAPI.run(RenderAPI, {}, 1)");
  EXPECT_EQ(polygons, double(count(Op::Polygon))) << "the same polygons";
}

TEST_F(ModelAPITest, ALargeDrawingArrivesWhole) {
  // Many trees: the drawing spans many chunks and several flushes of the command buffer.
  write("long.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="800" height="600"><path d="M0 590 L800 590"/></svg>)");
  fill({path("long.svg")});
  drawing("ModelAPI.chooseModel('Tree'); ModelAPI.run(RenderAPI, {arrange: 1, leavesAmount: 100, mTreeType: 15}, 1)");
  EXPECT_GT(scene_.frame.data.size(), size_t(1) << 17);
  std::vector<double> b = polygonBounds();
  EXPECT_LT(b[0], 40);
  EXPECT_GT(b[2], 760);
}

TEST_F(ModelAPITest, TheSameSeedDrawsTheSameTree) {
  fill();
  std::string statements = "ModelAPI.chooseModel('Tree'); ModelAPI.run(RenderAPI, {mTreeType: 19, leavesAmount: 70}, 1)";
  std::vector<double> first = drawing(statements);
  start();
  fill();
  EXPECT_EQ(drawing(statements), first);
}

TEST_F(ModelAPITest, AModelsRefusalNamesTheModelAndTheParameter) {
  fill();
  run("ModelAPI.chooseModel('Tree')");
  EXPECT_NE(errorOf("ModelAPI.run(RenderAPI, {leavesSize: 500}, 1)").find("ModelAPI.run (Tree): leavesSize: expected a number from 0 to 200, got 500"),
            std::string::npos);
  EXPECT_NE(errorOf("ModelAPI.run(RenderAPI, {leavesColor: {red: 1}}, 1)")
                .find("ModelAPI.run (Tree): leavesColor: expected a number, a boolean, a string or a colour"),
            std::string::npos);
  EXPECT_NE(errorOf("ModelAPI.run({}, {}, 1)").find("ModelAPI.run (Tree): the first argument is not a RenderAPI"), std::string::npos);
  EXPECT_NE(errorOf("ModelAPI.run(RenderAPI, 3, 1)").find("the parameters are an object"), std::string::npos);
  EXPECT_NE(errorOf("ModelAPI.run(RenderAPI, {}, -2)").find("the scale is a positive number, got -2"), std::string::npos);
  step();
  EXPECT_EQ(count(Op::Polygon), 0u) << "nothing drawn by the refused runs";
}

TEST_F(ModelAPITest, ColoursMayBeVectorsArraysOrRgbObjects) {
  fill();
  auto tree = [&](const std::string& colour) {
    start();
    fill();
    return drawing("ModelAPI.chooseModel('Tree'); ModelAPI.run(RenderAPI, {leavesColor: " + colour + "}, 1)");
  };
  std::vector<double> vector = tree("new Vector3(0.8, 0.2, 0.1)");
  EXPECT_EQ(tree("[0.8, 0.2, 0.1]"), vector);
  EXPECT_EQ(tree("{r: 0.8, g: 0.2, b: 0.1}"), vector);
  EXPECT_NE(tree("[0.1, 0.2, 0.8]"), vector);
}

TEST_F(ModelAPITest, TheSelectedPathsAreWhereTreesGrow) {
  write("path.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="800" height="600"><path d="M150 400 L220 400"/></svg>)");
  fill({path("path.svg")});
  drawing("ModelAPI.chooseModel('Tree'); ModelAPI.run(RenderAPI, {}, 1)");
  std::vector<double> b = polygonBounds();
  EXPECT_NEAR(b[3], 400, 12) << "on the path";
  EXPECT_NEAR((b[0] + b[2]) / 2, 150, 90) << "at its start";
}

TEST_F(ModelAPITest, OutsideAPatternFillRunIsAnError) {
  run("ModelAPI.chooseModel('Tree')");
  EXPECT_NE(errorOf("ModelAPI.run(RenderAPI, {}, 1)").find("ModelAPI.run (Tree): a model grows in a pattern fill's area"),
            std::string::npos);
}

}  // namespace
}  // namespace deco::test
