// The Session's other inputs (src/host/session.h): clicks into shapes, replaced and enabled
// symbols, handles picked and dragged, Deactivate's redraw, the recording and its replay, and
// the Collision environment across undo and redo.
#include <gtest/gtest.h>

#include "env/geometry_file.h"
#include "session_test_support.h"

namespace deco::test {
namespace {

using Type = GuiEvent::Type;

class SessionInteraction : public SessionTest {
 protected:
  // Three shapes: a square with a square hole, a disc, and a square drawn over the disc's
  // right half (so the later element wins where they overlap).
  std::filesystem::path shapes() {
    return write("shapes.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
      <path d="M 0 0 L 30 0 L 30 30 L 0 30 Z M 10 10 L 20 10 L 20 20 L 10 20 Z"/>
      <circle cx="60" cy="60" r="20"/>
      <rect x="60" y="40" width="30" height="40"/>
    </svg>)");
  }
};

constexpr const char* kClickProbe = R"JS(
  var clicks = [], started = 0
  function clicked(g) {
    clicks.push(g === null ? null : g.getValue(kGetBoundingBox).map(function (v) { return [v.x, v.y] }))
  }
  Engine.exposeGeometry("Shape", "clicked")
  Engine.setInitialObject({ produce: function () { started++ } })
)JS";

TEST_F(SessionInteraction, AClickHandsTheShapeContainingThePointOrNull) {
  open(kClickProbe);
  session().loadShapes(shapes());
  session().clickInto({5, 5, 0});    // in the first square
  session().clickInto({15, 15, 0});  // in its hole: outside
  session().clickInto({45, 60, 0});  // the disc
  session().clickInto({75, 60, 0});  // where the rectangle covers the disc: the rectangle
  session().clickInto({95, 5, 0});   // nothing
  EXPECT_EQ(js("clicks"), "[[[0,0],[30,30]],null,[[40,40],[80,80]],[[60,40],[90,80]],null]");
  EXPECT_EQ(js("started"), "5");  // the initial object runs at every click
}

TEST_F(SessionInteraction, ShapesAndSymbolsGivenAsSvgTextAreRecordedAndReplayed) {
  open(kClickProbe);
  session().loadShapesSvg(R"(<svg xmlns="http://www.w3.org/2000/svg"><rect x="0" y="0" width="4" height="2"/></svg>)");
  session().clickInto({1, 1, 0});
  session().replaceSymbolSvg(0, R"(<svg xmlns="http://www.w3.org/2000/svg"><circle cx="5" cy="5" r="1"/></svg>)", {});
  EXPECT_EQ(js("clicks"), "[[[0,0],[4,2]],[[4,4],[6,6]]]");  // the symbol callback is `clicked` too
  std::string text = formatEvents(session().recording());
  open(kClickProbe);
  session().replay(parseEvents(text, "recording"), dir_);
  EXPECT_EQ(js("clicks"), "[[[0,0],[4,2]],[[4,4],[6,6]]]");
  EXPECT_THROW(session().loadShapesSvg("not svg"), GeometryFileError);
  session().reload();  // the shapes stay, and the new recording starts with them
  session().clickInto({1, 1, 0});
  EXPECT_EQ(js("clicks"), "[[[0,0],[4,2]]]");
  ASSERT_EQ(session().recording().events.size(), 2u);
  EXPECT_EQ(session().recording().events[0].type, InputEvent::Type::Shapes);
}

TEST_F(SessionInteraction, ReplacedAndEnabledSymbolsReachTheirCallbacks) {
  open(R"JS(
    var calls = []
    function symbol(g, change, color) {
      calls.push([g === null ? null : g.getValue(kGetBoundingBox)[1].x, change, [color.x, color.y, color.z]])
    }
    function enable(on) { calls.push(["enabled", on]) }
    Engine.exposeGeometry("Obstacle", "symbol")
    Engine.exposeGeometry("Leaf", "symbol", "enable")
  )JS");
  auto entries = session().exposed();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_TRUE(entries[1].optional);
  session().replaceSymbol(1, shapes(), {1, 0, 0, 1});
  session().replaceSymbol(1, std::nullopt, {0, 0.5, 1, 1});
  session().enableSymbol(1, false);
  EXPECT_EQ(js("calls"), "[[90,1,[1,0,0]],[null,0,[0,0.5,1]],[\"enabled\",false]]");
  EXPECT_THROW(session().enableSymbol(0, true), ScriptError);  // no enable callback
  EXPECT_THROW(session().replaceSymbol(5, std::nullopt, {}), ScriptError);
}

constexpr const char* kHandles = R"JS(
  Engine.addEnvironment("Brush")
  Engine.setSceneBBox(0, 10, 0, 10)
  var picked = []
  function Handles() {}
  Handles.prototype.render = function (api) {
    api.setParameter(kDecoHandleFlag, 1)
    api.setParameter(kGeometryID, 7)
    api.Circle(new Vector3(2, 2, 0), 0.5)
    api.setParameter(kGeometryID, 0)
    api.pushMatrix()
    api.translate(6, 6)
    api.Polygon([new Vector3(0, 0, 0), new Vector3(2, 0, 0), new Vector3(2, 2, 0), new Vector3(0, 2, 0)])
    api.popMatrix()
    api.setParameter(kDecoInactiveHandle, 1)
    api.Circle(new Vector3(2, 8, 0), 0.5)
    api.setParameter(kDecoInactiveHandle, 0)
    api.setParameter(kDecoHandleFlag, 0)
    api.Circle(new Vector3(8, 2, 0), 0.5)  // not a handle
  }
  var handles = new Handles()
  Engine.addModule(handles)
  function Watch() {}
  Watch.prototype.produce = function () {
    var info = EnvironmentBrush.query(kBrushGetMouseInfo)
    picked.push(info.handle)
    return info.buttondown ? kCallAgain : kDontCallAgain
  }
  Engine.setInitialObject({ produce: function () { Engine.addModule(new Watch()) } })
)JS";

TEST_F(SessionInteraction, APointerDownOnAHandleIsReportedByTheBrushUntilTheButtonGoesUp) {
  open(kHandles);
  auto press = [&](double x, double y) {
    session().pointer(event(Type::PointerDown, x, y));
    session().step();
    session().pointer(event(Type::PointerMove, x + 3, y + 1));  // the drag keeps the handle
    session().step();
    session().pointer(event(Type::PointerUp, x + 3, y + 1));
    session().step();
  };
  press(2.4, 2.3);   // in the disc: its kGeometryID
  press(2.55, 2.0);  // just outside, within the pick radius (1% of the window: 0.1)
  press(7, 7.5);     // in the translated square: no id, the module's id
  press(2, 8);       // an inactive handle: none
  press(8, 2);       // not a handle
  EXPECT_EQ(js("picked"), "[7,7,null,7,7,null,1,1,null,null,null,null,null,null,null]");
}

TEST_F(SessionInteraction, DeactivateReturningOneRedraws) {
  open(R"JS(
    var off = false
    function M() {}
    M.prototype.render = function (api) { if (off) api.Circle(new Vector3(0, 0, 0), 1) }
    Engine.addModule(new M())
    function Deactivate() { off = true; return 1 }
  )JS");
  EXPECT_EQ(svg().find("<circle"), std::string::npos);
  uint64_t frame = session().frameNumber();
  session().deactivate();
  EXPECT_EQ(session().frameNumber(), frame + 1);
  EXPECT_NE(svg().find("<circle"), std::string::npos);
}

TEST_F(SessionInteraction, ReplayingTheRecordingGivesTheSameSceneAndTheSameRecording) {
  open(kDotBrush);
  stroke(1, 1, 6, 2, 5, 2);
  session().step();
  stroke(2, 8, 9, 8, 3, 1);
  ASSERT_TRUE(session().undo());
  stroke(3, 3, 3, 9, 4, 1);
  ASSERT_TRUE(session().undo());
  ASSERT_TRUE(session().redo());
  std::string scene = svg();
  EventLog recording = session().recording();
  std::string text = formatEvents(recording);
  open(kDotBrush);
  session().replay(parseEvents(text, "recording"), dir_);
  EXPECT_EQ(svg(), scene);
  EXPECT_EQ(formatEvents(session().recording()), text);
}

TEST_F(SessionInteraction, UndoSetsCollisionShapesAsideAndRedoBringsThemBack) {
  open(R"JS(
    Engine.addEnvironment("Brush")
    Engine.addEnvironment("Collision")
    Engine.setParameter(kRunSimulation, 1)
    var blocked = []
    // Each stroke stores a disc at the pointer; a disc that collides with a stored one is noted.
    function Disc() {}
    Disc.prototype.produce = function () {
      var p = EnvironmentBrush.query(kBrushGetMouseInfo).mousepos
      EnvironmentCollision.Circle(p, 1)
      blocked.push(EnvironmentCollision.collides(this))
      return kDontCallAgain
    }
    Engine.setInitialObject({ produce: function () { Engine.addModule(new Disc()) } })
    function stored() { return EnvironmentCollision.query("stored").shapes }
  )JS");
  auto tap = [&](double x, double y) {
    session().pointer(event(Type::PointerDown, x, y));
    session().pointer(event(Type::PointerUp, x, y));
    session().step();
  };
  tap(5, 5);
  EXPECT_EQ(js("stored()"), "1");
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(js("stored()"), "0");
  ASSERT_TRUE(session().redo());
  EXPECT_EQ(js("stored()"), "1");
  tap(5.5, 5);  // collides with the redone disc
  ASSERT_TRUE(session().undo());
  tap(20, 20);  // drops the redo branch: its set-aside disc is gone for good
  EXPECT_EQ(js("stored()"), "2");
  EXPECT_EQ(js("blocked"), "[false,true,false]");
}

}  // namespace
}  // namespace deco::test
