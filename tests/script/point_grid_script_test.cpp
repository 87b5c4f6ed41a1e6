// The PointGrid environment as a scriptal sees it (src/env/point_grid_environment.h): the
// spray brush's use — initialize(1, w, h) at each stroke, collides(centre,
// kPointGridAddWhenNoCollision) from environmentPointGrid, removing the module on a collision —
// keeps one symbol per cell however often a place is painted over.
#include <gtest/gtest.h>

#include "script_test_support.h"

namespace deco {
namespace {

class PointGridScript : public test::ScriptTest {
 protected:
  // A "stroke": the grid initialized as the spray's initial object does, then one dot module per
  // position, each asking the grid for its centre as the spray's modules do.
  void stroke(const std::string& positions) {
    run("EnvironmentPointGrid.initialize(1, 10, 10);\n"
        "[" + positions + "].forEach(function (p) { Engine.addModule(new Dot(p[0], p[1])); });");
    step();
  }
};

constexpr const char* kDots =
    "Engine.addEnvironment('PointGrid');\n"
    "Engine.setSceneBBox(0, 10, 0, 10);\n"
    "function Dot(x, y) { this.frame = new Frame2(); this.frame.setPosition(new Vector2(x, y)); }\n"
    "Dot.prototype.produce = function () { return kDontCallAgain; };\n"
    "Dot.prototype.render = function (api) { api.Circle(0.1); };\n"
    "Dot.prototype.environmentPointGrid = function (engine, env) {\n"
    "  if (env.collides(this.frame.position(), kPointGridAddWhenNoCollision)) engine.removeModule(this);\n"
    "  return kDontCallAgain;\n"
    "};\n";

TEST_F(PointGridScript, PaintingOverOnePlaceAgainDoesNotRaiseTheDensity) {
  run(kDots);
  EXPECT_EQ(number("kPointGridAddWhenNoCollision"), 860);
  stroke("[0.5, 0.5], [0.9, 0.1], [1.5, 0.5], [0.2, 0.8]");  // three in cell (0, 0), one in (1, 0)
  EXPECT_EQ(number("EnvironmentPointGrid.query().points"), 2);
  EXPECT_EQ(engine().moduleCount(), 2u) << "the dots in a taken cell removed themselves";
  stroke("[0.6, 0.6], [1.1, 0.9], [2.5, 0.5]");  // a second stroke over the first: only (2, 0) is new
  EXPECT_EQ(number("EnvironmentPointGrid.query().points"), 3);
  EXPECT_EQ(engine().moduleCount(), 3u);
  EXPECT_EQ(eval("[EnvironmentPointGrid.query().width, EnvironmentPointGrid.query().height].join()"), "10,10");
}

TEST_F(PointGridScript, CellsLieOverTheSceneWindowAndContinueBeyondIt) {
  run(kDots + std::string("EnvironmentPointGrid.initialize(0, 5, 2);\n"));  // cells 2 × 5 units
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector2(1, 1), kPointGridAddWhenNoCollision)"), "false");
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector3(1.9, 4.9, 7))"), "true");
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector2(2.1, 1))"), "false") << "the next column";
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector2(1, 5.1))"), "false") << "the next row";
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector2(-1, -1), kPointGridAddWhenNoCollision)"), "false");
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector2(-0.5, -4))"), "true") << "a cell outside the window";
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector2(5, 5))"), "false") << "without the flag nothing is stored";
  EXPECT_EQ(number("EnvironmentPointGrid.query().points"), 2);
  run("EnvironmentPointGrid.initialize(0, 5, 2)");
  EXPECT_EQ(number("EnvironmentPointGrid.query().points"), 0) << "flag 0 empties the grid";
}

TEST_F(PointGridScript, UndoSetsAStrokesPointsAsideAndRedoBringsThemBack) {
  run(kDots);
  stroke("[0.5, 0.5]");
  auto ids = engine().moduleIds();
  DetachedModules undone = engine().detachModules(ids);
  EXPECT_EQ(number("EnvironmentPointGrid.query().points"), 0);
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector2(0.5, 0.5))"), "false") << "undone: the cell is free";
  engine().reattachModules(std::move(undone));
  EXPECT_EQ(eval("EnvironmentPointGrid.collides(new Vector2(0.5, 0.5))"), "true") << "redone: taken again";
  engine().clearModules();
  EXPECT_EQ(number("EnvironmentPointGrid.query().points"), 0) << "removed modules take their points along";
}

TEST_F(PointGridScript, WrongUseNamesTheMethod) {
  run("Engine.addEnvironment('PointGrid')");
  EXPECT_NE(errorOf("EnvironmentPointGrid.initialize(1, 4, 4)").find("EnvironmentPointGrid.initialize: no scene window"), std::string::npos);
  run("Engine.setSceneBBox(0, 1, 0, 1)");
  EXPECT_NE(errorOf("EnvironmentPointGrid.collides(new Vector2(0, 0))").find("EnvironmentPointGrid.collides: call initialize"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentPointGrid.initialize(1, 0, 4)").find("EnvironmentPointGrid.initialize: width must be a number of cells"), std::string::npos);
  run("EnvironmentPointGrid.initialize(1, 4, 4)");
  EXPECT_NE(errorOf("EnvironmentPointGrid.collides(new Vector2(0, NaN))").find("non-finite"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentPointGrid.collides(new Vector2(0, 0), 5)").find("argument 2 must be kPointGridAddWhenNoCollision"), std::string::npos);
}

}  // namespace
}  // namespace deco
