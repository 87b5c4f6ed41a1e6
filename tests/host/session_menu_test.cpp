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
  EXPECT_EQ(js("Initial.icount"), "3");  // the item keeps its value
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
