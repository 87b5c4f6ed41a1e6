// Menus through the Session (src/host/session.h, engine/menu.h): a change calls variableUpdated
// and is an undo point; the recording replays it; reload keeps the values; a decoMenu change
// runs the scriptal again with the values preset; a bad value is refused before any change.
#include <gtest/gtest.h>

#include "session_test_support.h"

namespace deco::test {
namespace {

constexpr const char* kMenuModel = R"JS(
  Engine.setSceneBBox(0, 10, 0, 10)
  function Initial() {}
  Engine.makeMenu("Initial", ["Dots", ["icount", 2, "Count:", [0, 10]], ["fradius", 0.5, "Radius:", [0.1, 2]]])
  var updates = []
  function Dot(i) { this.i = i; this.r = Initial.fradius }
  Dot.prototype.render = function (api) { api.Circle(new Vector3(1 + this.i, 5, 0), this.r); return kDontCallAgain }
  function plant() { for (var i = 0; i < Initial.icount; i++) Engine.addModule(new Dot(i)) }
  Initial.variableUpdated = function (name) { updates.push(name); plant() }
  plant()
)JS";

class SessionMenus : public SessionTest {};

TEST_F(SessionMenus, AChangeCallsVariableUpdatedAndIsAnUndoPoint) {
  open(kMenuModel);
  ASSERT_EQ(session().menus().size(), 1u);
  EXPECT_EQ(session().menus()[0].owner, "Initial");
  EXPECT_EQ(session().moduleCount(), 2u);
  session().setMenuValue("Initial", "icount", 3.0);
  session().step();
  EXPECT_EQ(js("updates"), "[\"icount\"]");
  EXPECT_EQ(session().moduleCount(), 5u);
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(session().moduleCount(), 2u);
  EXPECT_EQ(js("Initial.icount"), "2");  // the item's value from before the change
}

// A variableUpdated that clears the modules and plants anew (scriptals/api/menus.js does):
// undo brings back the scene from before the change, not an empty one, and the item's value;
// redo the scene after it; a stroke after the change is undone on its own first.
TEST_F(SessionMenus, UndoOfAChangeThatClearsTheModulesGivesTheSceneFromBeforeIt) {
  std::string replant = std::string(kMenuModel) + R"JS(
    Initial.variableUpdated = function (name) { updates.push(name); Engine.clearModules(); plant() }
  )JS";
  open(replant);
  for (int i = 0; i < 3; ++i) session().step();
  std::string before = svg();
  session().setMenuValue("Initial", "icount", 5.0);
  for (int i = 0; i < 3; ++i) session().step();
  std::string after = svg();
  ASSERT_NE(after, before);
  ASSERT_TRUE(session().canUndo());
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(svg(), before);
  EXPECT_EQ(session().moduleCount(), 2u);
  EXPECT_EQ(js("Initial.icount"), "2");
  EXPECT_EQ(session().menus()[0].items[0].value.value, Variant(2.0).value);
  EXPECT_FALSE(session().canUndo());
  ASSERT_TRUE(session().canRedo());
  ASSERT_TRUE(session().redo());
  EXPECT_EQ(svg(), after);
  EXPECT_EQ(js("Initial.icount"), "5");
  EXPECT_FALSE(session().canRedo());
  // The recording of all this replays to the same scene.
  std::string text = formatEvents(session().recording());
  open(replant);
  session().replay(parseEvents(text, "recording"), dir_);
  EXPECT_EQ(svg(), after);
}

// A slider drag: values that continue the change before them are one undo step, and the
// recording (with "continues") replays to the same scene. A continuation of another item is a
// change of its own.
TEST_F(SessionMenus, ADragOfContinuingValuesIsOneUndoStep) {
  open(kMenuModel);
  session().setMenuValue("Initial", "fradius", 1.0);
  session().step();
  std::string before = svg();
  session().setMenuValue("Initial", "icount", 3.0);
  session().step();
  session().setMenuValue("Initial", "icount", 4.0, 0, true);
  session().step();
  session().setMenuValue("Initial", "icount", 5.0, 0, true);
  session().step();
  std::string after = svg();
  std::string text = formatEvents(session().recording());
  EXPECT_NE(text.find("\"continues\":true"), std::string::npos) << text;
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(svg(), before);
  EXPECT_EQ(js("Initial.icount"), "2");
  EXPECT_EQ(js("Initial.fradius"), "1");
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(js("Initial.fradius"), "0.5");
  EXPECT_FALSE(session().canUndo());
  open(kMenuModel);
  session().replay(parseEvents(text, "recording"), dir_);
  EXPECT_EQ(svg(), after);
  session().setMenuValue("Initial", "fradius", 1.5, 0, true);  // continues icount's drag? no: another item
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(js("Initial.fradius"), "1");
  EXPECT_EQ(js("Initial.icount"), "5");
}

// The issue's events file: 30 steps of scriptals/api/menus.js, a menu change with 30 steps,
// undo with 30 steps: the SVG of the first 30 steps, not one without elements.
TEST_F(SessionMenus, UndoAfterAMenuChangeOfTheVineKeepsTheVine) {
  const std::filesystem::path vine = std::filesystem::path(DECO_SOURCE_DIR) / "scriptals/api/menus.js";
  Session s;
  s.load(vine);
  for (int i = 0; i < 30; ++i) s.step();
  std::string grown = renderSvg(s.scene(), OutputOptions{});
  ASSERT_NE(grown.find("<path"), std::string::npos) << grown;
  Session replayed;
  replayed.load(vine);
  replayed.replay(parseEvents(R"({"deco-events": 1, "seed": 1, "events": [
      {"type": "step", "steps": 30},
      {"type": "menu", "owner": "Initial", "name": "iLeaf", "value": 2, "steps": 30},
      {"type": "undo", "steps": 30}]})", "menu-undo.json"), dir_);
  EXPECT_EQ(renderSvg(replayed.scene(), OutputOptions{}), grown);
}

TEST_F(SessionMenus, ABadValueIsRefusedAndNotRecorded) {
  open(kMenuModel);
  EXPECT_THROW(session().setMenuValue("Initial", "icount", 99.0), MenuError);
  EXPECT_THROW(session().setMenuValue("Initial", "nothing", 1.0), MenuError);
  EXPECT_EQ(js("updates"), "[]");
  EXPECT_TRUE(session().recording().events.empty());
}

TEST_F(SessionMenus, TheRecordingReplaysMenuChanges) {
  open(kMenuModel);
  session().setMenuValue("Initial", "fradius", 1.5);
  session().step();
  session().setMenuValue("Initial", "icount", 4.0);
  session().step();
  std::string scene = svg();
  std::string text = formatEvents(session().recording());
  EXPECT_NE(text.find("\"type\":\"menu\""), std::string::npos) << text;
  open(kMenuModel);
  session().replay(parseEvents(text, "recording"), dir_);
  EXPECT_EQ(svg(), scene);
}

TEST_F(SessionMenus, ReloadKeepsTheMenuValues) {
  open(kMenuModel);
  session().setMenuValue("Initial", "icount", 6.0);
  session().reload();
  EXPECT_EQ(js("Initial.icount"), "6");
  EXPECT_EQ(session().moduleCount(), 6u);
  EXPECT_FALSE(session().canUndo());
  EXPECT_TRUE(session().recording().events.empty());
}

TEST_F(SessionMenus, LoadTakesPresetsAndTheRestAsGlobals) {
  auto path = write("m.js", std::string(kMenuModel) + "var other = 1\n");
  Session s;
  s.load(path, {{"icount", "5"}, {"other", "7"}});
  EXPECT_EQ(s.moduleCount(), 5u);
  EXPECT_THROW(s.load(path, {{"nosuch", "1"}}), UnknownPreset);
  EXPECT_EQ(s.moduleCount(), 5u);  // the previous model stays
}

TEST_F(SessionMenus, ADecoMenuChangeRunsTheScriptalAgainWithTheValues) {
  open(R"JS(
    modelParameters = { count: 2 }
    var decoMenu = { menuTitle: "Dots", panels: [ { panelName: "Dots", panelMenu: [
      { itemName: "Count:", itemType: "slider", itemValue: modelParameters.count, itemMin: 1, itemMax: 9, itemStep: 1, varName: "count" } ] } ] }
    Engine.evalFile("_Deco Menu.jsx")
    function run(api, p) { for (var i = 0; i < p.count; i++) api.Circle(new Vector3(i, 0, 0), 0.4) }
    run(RenderAPI, modelParameters, 1)
  )JS");
  auto circles = [&] {
    std::string out = svg();
    size_t n = 0;
    for (size_t at = out.find("<circle"); at != std::string::npos; at = out.find("<circle", at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(circles(), 2u);
  session().setMenuValue("modelParameters", "count", 5.0);
  EXPECT_EQ(circles(), 5u);
  EXPECT_EQ(session().recording().events.size(), 1u);  // kept across the new run
}

}  // namespace
}  // namespace deco::test
