// The Session (src/host/session.h) driven by scripted pointer events: a stroke gives a
// deterministic scene, the Brush answers, the initial object runs per stroke, undo/redo round
// trips are byte-identical, GetUndoData/SetUndoData, Deactivate, runaway steps and failed loads.
#include <gtest/gtest.h>

#include "script/js_handles.h"
#include "session_test_support.h"

namespace deco::test {
namespace {

using Type = GuiEvent::Type;

class SessionCore : public SessionTest {};

TEST_F(SessionCore, KRunSimulationAutoStartsAndAStrokeDrawsAlongThePointer) {
  open(kDotBrush);
  EXPECT_TRUE(session().running());
  EXPECT_EQ(session().moduleCount(), 0u);
  stroke(1, 1, 5, 1, 4);
  // One Tracer plus a Dot per step while the button was down (down + 4 moves), at x = 1..5.
  EXPECT_EQ(session().moduleCount(), 6u);
  std::string out = svg();
  // The scene window 0..10 is 800 px wide: x = 1..5 is cx = 80..400.
  for (const char* cx : {"cx=\"80\"", "cx=\"160\"", "cx=\"240\"", "cx=\"320\"", "cx=\"400\""})
    EXPECT_NE(out.find(cx), std::string::npos) << cx << " in\n" << out;
}

TEST_F(SessionCore, TheSameStrokeGivesTheSameBytes) {
  open(kDotBrush);
  stroke(1, 1, 8, 3, 7);
  std::string first = svg();
  open(kDotBrush);
  stroke(1, 1, 8, 3, 7);
  EXPECT_EQ(svg(), first);
}

TEST_F(SessionCore, TickRunsOnlyWhileRunningOrStroking) {
  open(R"JS(
    Engine.addEnvironment("Brush")
    function Counter() { this.n = 0 }
    Counter.prototype.produce = function () { this.n++ }
    Engine.addModule(new Counter())
  )JS");
  EXPECT_FALSE(session().running());  // no kRunSimulation
  EXPECT_FALSE(session().tick());
  session().pointer(event(Type::PointerDown, 0, 0));
  EXPECT_TRUE(session().tick());
  session().pointer(event(Type::PointerUp, 0, 0));
  EXPECT_FALSE(session().tick());
  session().play();
  EXPECT_TRUE(session().tick());
  session().pause();
  EXPECT_FALSE(session().tick());
  EXPECT_EQ(session().stepCount(), 3u);  // the two ticks and the idle step before the stroke
}

TEST_F(SessionCore, TheBrushReportsPositionButtonDirectionPressureAndBearing) {
  open(R"JS(
    Engine.addEnvironment("Brush")
    var seen = []
    function Probe() {}
    Probe.prototype.produce = function () {
      var i = EnvironmentBrush.query(kBrushGetMouseInfo)
      seen.push([i.mousepos.x, i.mousepos.y, i.buttondown, i.mousedir === null ? null : [i.mousedir.x, i.mousedir.y],
                 i.pressure, i.bearing, i.handle, i.mousepos instanceof Vector3])
    }
    Engine.addModule(new Probe())
  )JS");
  session().step();  // before any event
  GuiEvent down = event(Type::PointerDown, 2, 3, 0.5);
  down.pointer = GuiEvent::Pointer::Pen;  // its pressure on the tools' scale; a mouse's is 0
  down.tiltX = 0, down.tiltY = 30;
  session().pointer(down);
  session().step();
  session().pointer(event(Type::PointerMove, 5, 7));
  session().step();
  session().pointer(event(Type::PointerUp, 5, 7));
  session().step();
  EXPECT_EQ(js("seen"),
            "[[0,0,0,null,0,0,null,true],"
            "[2,3,1,null,50,90,null,true],"
            "[5,7,1,[0.6,0.8],0,0,null,true],"
            "[5,7,0,[0.6,0.8],0,0,null,true]]");
}

// The shipped tools' pressure: 0 (falsy) from a mouse, so that `if (mouseInfo.pressure)` keeps
// the tool's default; a pen's 0…1 on their scale 0…100. An events file says which with
// "pointerType" (mouse when absent: an old file's "pressure" on a mouse event is ignored).
TEST_F(SessionCore, AMouseReportsPressureZeroAndAPenItsPressureOnTheToolsScale) {
  open(R"JS(
    Engine.addEnvironment("Brush")
    var seen = []
    function Probe() {}
    Probe.prototype.produce = function () { seen.push(EnvironmentBrush.query(kBrushGetMouseInfo).pressure) }
    Engine.addModule(new Probe())
  )JS");
  session().replay(parseEvents(R"({"deco-events": 1, "events": [
    {"type": "pointerdown", "x": 1, "y": 1},
    {"type": "pointermove", "x": 2, "y": 1, "pressure": 0.7},
    {"type": "pointerup", "x": 2, "y": 1, "pointerType": "mouse"},
    {"type": "pointerdown", "x": 1, "y": 1, "pointerType": "pen", "pressure": 0.25},
    {"type": "pointermove", "x": 2, "y": 1, "pointerType": "pen"},
    {"type": "pointerup", "x": 2, "y": 1, "pointerType": "pen", "pressure": 0}]})", "pressure.json"), dir_);
  EXPECT_EQ(js("seen.slice(1)"), "[0,0,0,25,100,0]");  // after the idle step
  std::string text = formatEvents(session().recording());
  EXPECT_NE(text.find(R"("pointerType":"pen")"), std::string::npos) << text;
  EventLog again = parseEvents(text, "recording");
  EXPECT_EQ(again.events[3].pointer, GuiEvent::Pointer::Pen);
  EXPECT_EQ(again.events[0].pointer, GuiEvent::Pointer::Mouse);
}

// An events file's "z" puts the pointer off the z = 0 plane: the Brush's mousepos has it (the
// 3D streamers chase it).
TEST_F(SessionCore, AReplayedPointerZReachesTheBrushsMousepos) {
  open(R"JS(
    Engine.addEnvironment("Brush")
    var seen = []
    function Probe() {}
    Probe.prototype.produce = function () { seen.push(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos.z) }
    Engine.addModule(new Probe())
  )JS");
  session().replay(parseEvents(R"({"deco-events": 1, "events": [
    {"type": "pointerdown", "x": 1, "y": 1, "z": 2.5},
    {"type": "pointermove", "x": 2, "y": 1, "z": -1},
    {"type": "pointerup", "x": 2, "y": 1}]})", "z.json"), dir_);
  EXPECT_EQ(js("seen.slice(1)"), "[2.5,-1,0]");  // after the idle step
}

TEST_F(SessionCore, TheBrushRefusesOtherQueriesByName) {
  open(R"JS(
    Engine.addEnvironment("Brush")
    var error = null
    try { EnvironmentBrush.query(12345) } catch (e) { error = String(e.message) }
  )JS");
  EXPECT_NE(js("error").find("unknown query 12345"), std::string::npos) << js("error");
}

TEST_F(SessionCore, AnEnvironmentAddedWithKEnvDontProcessEventsGetsNoEvents) {
  open(R"JS(
    Engine.addEnvironment("Brush", "Quiet", kEnvDontProcessEvents)
    function info() { return Quiet.query(kBrushGetMouseInfo) }
  )JS");
  session().pointer(event(Type::PointerDown, 4, 4));
  EXPECT_EQ(js("[info().mousepos.x, info().buttondown]"), "[0,0]");
}

TEST_F(SessionCore, TheInitialObjectRunsAtTheStartOfEachStroke) {
  open(kDotBrush);
  EXPECT_EQ(js("strokes"), "0");
  stroke(1, 1, 2, 2);
  stroke(1, 1, 2, 2);
  EXPECT_EQ(js("strokes"), "2");
  session().pointer(event(Type::PointerMove, 3, 3));  // a hover is no interaction
  EXPECT_EQ(js("strokes"), "2");
}

TEST_F(SessionCore, UndoGivesTheSceneBeforeTheStrokeAndRedoTheSceneBeforeTheUndo) {
  open(kDotBrush);
  std::vector<std::string> scenes{svg()};
  for (int i = 0; i < 3; ++i) {
    stroke(1 + i, 1, 1 + i, 8, 5);
    scenes.push_back(svg());
  }
  EXPECT_TRUE(session().canUndo());
  for (int i = 3; i > 0; --i) {
    ASSERT_TRUE(session().undo());
    EXPECT_EQ(svg(), scenes[i - 1]) << "undo to before stroke " << i;
  }
  EXPECT_FALSE(session().undo());
  for (int i = 1; i <= 3; ++i) {
    ASSERT_TRUE(session().redo());
    EXPECT_EQ(svg(), scenes[i]) << "redo of stroke " << i;
  }
  EXPECT_FALSE(session().redo());
}

TEST_F(SessionCore, ANewStrokeAfterUndoDropsTheRedoBranch) {
  open(kDotBrush);
  stroke(1, 1, 1, 8);
  stroke(2, 1, 2, 8);
  ASSERT_TRUE(session().undo());
  EXPECT_TRUE(session().canRedo());
  stroke(3, 1, 3, 8);
  EXPECT_FALSE(session().canRedo());
  EXPECT_FALSE(session().redo());
  std::string out = svg();
  EXPECT_NE(out.find("cx=\"80\""), std::string::npos);  // x = 1
  EXPECT_EQ(out.find("cx=\"160\""), std::string::npos);  // x = 2, undone
  EXPECT_NE(out.find("cx=\"240\""), std::string::npos);  // x = 3
}

TEST_F(SessionCore, UndoDataIsStoredWithEachStepAndHandedBack) {
  open(kDotBrush);
  stroke(1, 1, 2, 2);
  stroke(1, 1, 2, 2);
  EXPECT_EQ(js("strokes"), "2");
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(js("strokes"), "1");
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(js("strokes"), "0");
  ASSERT_TRUE(session().redo());
  EXPECT_EQ(js("strokes"), "1");
}

TEST_F(SessionCore, KModuleDontUndoModulesStayAndKCommandNewGroupIsAnUndoPoint) {
  open(R"JS(
    Engine.addEnvironment("Brush")
    Engine.setParameter(kRunSimulation, 1)
    function Dot(x) { this.x = x }
    Dot.prototype.render = function (api) { api.Circle(new Vector3(this.x, 0, 0), 0.5) }
    // Each stroke: a Dot that stays (kModuleDontUndo), then a new group, then two Dots.
    var n = 0
    Engine.setInitialObject({ produce: function () {
      var keep = new Dot(100 + n)
      Engine.addModule(keep)
      Engine.setModuleParameter(keep, kModuleDontUndo, 1)
      RenderAPI.command(kCommandNewGroup)
      Engine.addModule(new Dot(10 * n + 1))
      RenderAPI.command(kCommandNewGroup)
      Engine.addModule(new Dot(10 * n + 2))
      n++
    } })
  )JS");
  session().pointer(event(Type::PointerDown, 0, 0));
  session().pointer(event(Type::PointerUp, 0, 0));
  EXPECT_EQ(session().moduleCount(), 3u);
  ASSERT_TRUE(session().undo());  // the last group: Dot 2
  EXPECT_EQ(session().moduleCount(), 2u);
  ASSERT_TRUE(session().undo());  // Dot 1
  EXPECT_EQ(session().moduleCount(), 1u);
  EXPECT_FALSE(session().undo());  // the kept Dot 100 is not undone
  EXPECT_EQ(session().moduleCount(), 1u);
}

TEST_F(SessionCore, KCommandNewGroupInEveryRenderKeepsTheRedoBranch) {
  open(std::string(kDotBrush) + R"JS(
    Dot.prototype.render = function (api) { api.Circle(this.p, this.r); RenderAPI.command(kCommandNewGroup) }
  )JS");
  stroke(1, 1, 1, 8);
  stroke(2, 1, 2, 8);
  std::string two = svg();
  ASSERT_TRUE(session().undo());  // renders, sending kCommandNewGroup: no new module, no new step
  EXPECT_TRUE(session().canRedo());
  ASSERT_TRUE(session().redo());
  EXPECT_EQ(svg(), two);
}

TEST_F(SessionCore, DeactivateIsCalledOnTheModelBeingReplaced) {
  open(R"JS(
    function Deactivate() { Engine.message("deactivated") }
  )JS");
  session().load(write("other.js", "var x = 1"));
  ASSERT_EQ(logs_.size(), 1u);
  EXPECT_EQ(logs_[0], "deactivated");
}

TEST_F(SessionCore, ARunawayStepIsStoppedAndTheSceneAndUndoHistoryAreKept) {
  SessionOptions options;
  options.stepTimeLimitSeconds = 0.2;
  open(std::string(kDotBrush) + R"JS(
    var hang = false
    function Hang() {}
    Hang.prototype.produce = function () { if (hang) for (;;) {} }
    Engine.addModule(new Hang())
  )JS", options);
  stroke(1, 1, 3, 3);
  std::string before = svg();
  uint64_t frame = session().frameNumber();
  session().runtime().evaluate("hang = true", "test");
  session().pointer(event(Type::PointerDown, 5, 5));
  EXPECT_THROW(session().tick(), ScriptError);
  EXPECT_FALSE(session().running());
  EXPECT_FALSE(session().strokeInProgress());
  EXPECT_FALSE(session().tick());  // it does not run into the runaway again on its own
  EXPECT_EQ(svg(), before);
  EXPECT_EQ(session().frameNumber(), frame);
  session().runtime().evaluate("hang = false", "test");
  EXPECT_TRUE(session().canUndo());
  ASSERT_TRUE(session().undo());  // the stroke that started the runaway
  ASSERT_TRUE(session().undo());  // the first stroke
  EXPECT_EQ(session().moduleCount(), 1u);  // only Hang, from the load
}

TEST_F(SessionCore, KeyPressesAreRecordedAsTheirCharacter) {
  open(kDotBrush);
  GuiEvent key;
  key.type = Type::KeyDown;
  key.key = 0xE9;  // é
  session().key(key, 40);
  key.type = Type::KeyUp;
  session().key(key, 41);  // a release is not recorded: the replay presses and releases
  ASSERT_EQ(session().recording().events.size(), 1u);
  EXPECT_EQ(session().recording().events[0].key, "é");
  EXPECT_EQ(session().recording().events[0].t, 40);
  GuiEvent move = event(Type::PointerMove, 0, 0);
  EXPECT_THROW(session().key(move), std::invalid_argument);
  EXPECT_THROW(session().pointer(key), std::invalid_argument);
}

TEST_F(SessionCore, ResetRunsTheScriptalAgainFromScratch) {
  open(kDotBrush);
  std::string initial = svg();
  stroke(1, 1, 3, 3);
  session().reset();
  EXPECT_EQ(session().moduleCount(), 0u);
  EXPECT_EQ(js("strokes"), "0");
  EXPECT_EQ(svg(), initial);
  EXPECT_FALSE(session().canUndo());
  EXPECT_TRUE(session().recording().events.empty());
}

TEST_F(SessionCore, AFailedLoadKeepsThePreviousModel) {
  open(kDotBrush);
  stroke(1, 1, 3, 3);
  std::string before = svg();
  EXPECT_THROW(session().load(write("broken.js", "var x = (")), ScriptError);
  EXPECT_THROW(session().load(dir_ / "missing.js"), InputError);
  EXPECT_EQ(svg(), before);
  EXPECT_EQ(session().scriptal().filename(), "model.js");
  ASSERT_TRUE(session().undo());
  stroke(4, 4, 5, 5);
  EXPECT_GT(session().moduleCount(), 0u);
}

}  // namespace
}  // namespace deco::test

namespace deco::test {
namespace {

// What a host's first run offers (Session::inputNeed): the library's fills, brushes and models.
// A fill of the tool library has a Brush (it reads the click) and is still a click into a
// shape; a brush exposing its symbols is a stroke tool.
class SessionInputNeed : public SessionTest {
 protected:
  Session::InputNeed needOf(const std::string& scriptal) {
    SessionOptions options;
    options.log = [](LogLevel, const std::string&) {};
    std::filesystem::path library = std::filesystem::path(DECO_SOURCE_DIR) / "scriptals";
    options.files.allowReadingFolder(library);  // as the studio allows its library (the tools' svg/ and lib/)
    Session s(std::move(options));
    s.load(library / scriptal);
    return s.inputNeed();
  }
};

TEST_F(SessionInputNeed, FillsAreClicksIntoAShapeAndBrushesStrokes) {
  using N = Session::InputNeed;
  EXPECT_EQ(needOf("tools/vine-fill.js"), N::Click);
  EXPECT_EQ(needOf("tools/grid-fill.js"), N::Click);
  EXPECT_EQ(needOf("studio/click-to-fill.js"), N::Click);
  EXPECT_EQ(needOf("fill/flower-fill.js"), N::Boundary);
  EXPECT_EQ(needOf("tools/tree-brush.js"), N::Stroke);   // exposes Leaf, with default art
  EXPECT_EQ(needOf("tools/flower-brush.js"), N::Stroke);
  EXPECT_EQ(needOf("tools/particles.js"), N::Stroke);    // optional symbols (checkboxes)
  EXPECT_EQ(needOf("paper/tree.js"), N::None);
}

}  // namespace
}  // namespace deco::test
