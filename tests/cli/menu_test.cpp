// `deco menu`: a scriptal's menu items as `--set` takes them, and as JSON for a host that shows
// them as a dialog (apps/inkscape/make_inx.py), with what input the scriptal takes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/cli_folder.h"

namespace deco::test {
namespace {

class Menu : public CliFolder {};

const std::string kSource = DECO_SOURCE_DIR;

TEST_F(Menu, ListsEachItemAsSetTakesIt) {
  CliRun r = deco("menu '" + kSource + "/scriptals/api/menus.js'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("Initial parameters (Initial)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--set iangle=25   Branch angle: (integer -180…180)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--set vcolor=0.15,0.45,0.2 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--set iLeaf=3   Leaf shape: (choice: None, Round, Star)"), std::string::npos) << r.out;
  // An environment's item is OWNER.NAME, as --set needs it.
  CliRun wong = deco("menu '" + kSource + "/scriptals/paper/wong.js'");
  ASSERT_EQ(wong.exitCode, 0) << wong.err;
  EXPECT_NE(wong.out.find("--set EnvironmentBiggestCircle.minRadius=6 "), std::string::npos) << wong.out;
}

TEST_F(Menu, JsonSaysWhatTheScriptalTakes) {
  CliRun menus = deco("menu '" + kSource + "/scriptals/api/menus.js' --json");
  ASSERT_EQ(menus.exitCode, 0) << menus.err;
  nlohmann::json m = nlohmann::json::parse(menus.out);
  ASSERT_FALSE(m["panels"].empty());
  EXPECT_EQ(m["panels"][0]["owner"], "Initial");
  nlohmann::json leaf;
  for (const nlohmann::json& item : m["panels"][0]["items"])
    if (item["name"] == "iLeaf") leaf = item;
  EXPECT_EQ(leaf["type"], "choice");
  EXPECT_EQ(leaf["value"], 3);
  EXPECT_EQ(leaf["choices"], nlohmann::json({"None", "Round", "Star"}));
  EXPECT_EQ(m["exposedGeometry"], nlohmann::json::array());
  EXPECT_EQ(m["initialObject"], false);

  nlohmann::json fill = nlohmann::json::parse(deco("menu '" + kSource + "/scriptals/fill/flower-fill.js' --json").out);
  ASSERT_EQ(fill["exposedGeometry"].size(), 1u);
  EXPECT_EQ(fill["exposedGeometry"][0]["callback"], true);

  nlohmann::json brush = nlohmann::json::parse(deco("menu '" + kSource + "/scriptals/tools/flower-brush.js' --json").out);
  EXPECT_EQ(brush["initialObject"], true);
  EXPECT_EQ(brush["sceneBBox"], nlohmann::json({0.0, 0.0, 20.0, 15.0}));
  EXPECT_EQ(brush["sceneYDown"], false);
}

// A brush exposes its symbols (and sets an initial object): it is not a fill, so the text does
// not ask for a shape to fill.
TEST_F(Menu, SaysWhetherTheExposedGeometryIsAShapeToFillOrAToolsSymbols) {
  CliRun fill = deco("menu '" + kSource + "/scriptals/fill/flower-fill.js'");
  ASSERT_EQ(fill.exitCode, 0) << fill.err;
  EXPECT_NE(fill.out.find("takes a shape to fill: --boundary SHAPE.svg"), std::string::npos) << fill.out;
  CliRun tree = deco("menu '" + kSource + "/scriptals/tools/tree-brush.js'");
  ASSERT_EQ(tree.exitCode, 0) << tree.err;
  EXPECT_EQ(tree.out.find("takes a shape to fill"), std::string::npos) << tree.out;
  EXPECT_NE(tree.out.find("an interactive tool: strokes and clicks come from --events FILE.json"), std::string::npos) << tree.out;
  EXPECT_NE(tree.out.find("exposed geometry: Leaf, Flower / fruit ("), std::string::npos) << tree.out;
}

TEST_F(Menu, AScriptalThatFailsToLoadIsItsError) {
  write("broken.js", "Engine.makeMenu(this, ['T', ['fx', 1, 'X', [0, 2]]])\nundefinedThing()\n");
  CliRun r = deco("menu broken.js --json");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("broken.js:2"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(deco("menu missing.js").exitCode, 2);
}

}  // namespace
}  // namespace deco::test
