// The interaction order the shipped tools rely on (src/host/session.h): idle steps with the
// button up before the first stroke; a click or a pointer-down updates the Brush, then calls
// the first exposed geometry's callback (the shape clicked into, or the path being started),
// then the initial object's produce — live and in a replay of the recording alike.
#include <gtest/gtest.h>

#include "session_test_support.h"

namespace deco::test {
namespace {

using Type = GuiEvent::Type;

class SessionOrder : public SessionTest {};

// The shapes to click into: one square, from (1, 1) to (5, 5).
constexpr const char* kSquare = R"(<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">
  <rect x="1" y="1" width="4" height="4"/></svg>)";

// Every host call logs what the Brush said at that moment: a module set up at the top level
// (its produce), the first exposed geometry's callback (with the bounding box it was handed)
// and the initial object's produce.
constexpr const char* kOrderProbe = R"JS(
  Engine.addEnvironment("Brush")
  Engine.setSceneBBox(0, 10, 0, 10)
  var log = []
  function brush() {
    var i = EnvironmentBrush.query(kBrushGetMouseInfo)
    return [i.mousepos.x, i.mousepos.y, i.buttondown]
  }
  var makeNewGroup = false
  function Setup() {}
  Setup.prototype.produce = function () {
    if (!EnvironmentBrush.query(kBrushGetMouseInfo).buttondown) makeNewGroup = true
    log.push(["produce"].concat(brush()))
  }
  Engine.addModule(new Setup())
  function clicked(g) {
    var box = g === null ? null : g.getValue(kGetBoundingBox).map(function (v) { return [v.x, v.y] })
    log.push(["callback"].concat(brush(), [box]))
  }
  Engine.exposeGeometry("Shape", "clicked")
  Engine.setInitialObject({ produce: function () { log.push(["initial", makeNewGroup].concat(brush())) } })
)JS";

TEST_F(SessionOrder, OneIdleStepWithTheButtonUpRunsBeforeTheFirstStrokeOnly) {
  open(kOrderProbe);
  EXPECT_EQ(session().stepCount(), 0u) << "loading runs no step";
  session().pointer(event(Type::PointerDown, 3, 4));
  EXPECT_EQ(session().stepCount(), 1u);
  EXPECT_EQ(js("log[0]"), "[\"produce\",0,0,0]") << "the idle step, with the button up";
  EXPECT_EQ(js("log[2]"), "[\"initial\",true,3,4,1]") << "the state the idle step set up is there";
  session().pointer(event(Type::PointerUp, 3, 4));
  session().pointer(event(Type::PointerDown, 5, 5));
  EXPECT_EQ(session().stepCount(), 1u) << "no idle step before later strokes";
  EXPECT_EQ(session().recording().events.front().steps, 0u) << "the idle step is the host's, not recorded input";
}

TEST_F(SessionOrder, NoIdleStepWhenStepsRanAlready) {
  open(kOrderProbe);
  session().step();
  session().pointer(event(Type::PointerDown, 3, 4));
  EXPECT_EQ(session().stepCount(), 1u);
}

TEST_F(SessionOrder, APointerDownUpdatesTheBrushThenHandsThePathBeingStartedThenRunsTheInitialObject) {
  open(kOrderProbe);
  session().pointer(event(Type::PointerDown, 3, 4));
  EXPECT_EQ(js("log.slice(1)"), "[[\"callback\",3,4,1,[[3,4],[3,4]]],[\"initial\",true,3,4,1]]");
  session().pointer(event(Type::PointerMove, 6, 4));
  session().pointer(event(Type::PointerUp, 6, 4));
  EXPECT_EQ(js("log.length"), "3") << "moves and the pointer-up call neither";
}

TEST_F(SessionOrder, AClickUpdatesTheBrushThenHandsTheShapeThenRunsTheInitialObject) {
  open(kOrderProbe);
  session().loadShapesSvg(kSquare);
  session().clickInto({2, 3, 0});
  EXPECT_EQ(js("log.slice(1)"), "[[\"callback\",2,3,1,[[1,1],[5,5]]],[\"initial\",true,2,3,1]]");
  session().step();
  EXPECT_EQ(js("log[3]"), "[\"produce\",2,3,0]") << "the click is over: the button is up again";
  session().clickInto({8, 8, 0});  // no shape there: null, but still the click's position
  EXPECT_EQ(js("log.slice(4)"), "[[\"callback\",8,8,1,null],[\"initial\",true,8,8,1]]");
}

TEST_F(SessionOrder, AReplayOfTheRecordingRunsTheSameOrder) {
  open(kOrderProbe);
  session().loadShapesSvg(kSquare);
  session().clickInto({2, 3, 0});
  session().step();
  stroke(4, 4, 8, 6, 2, 1);
  std::string log = js("log"), scene = svg();
  std::string text = formatEvents(session().recording());
  open(kOrderProbe);
  session().replay(parseEvents(text, "recording"), dir_);
  EXPECT_EQ(js("log"), log);
  EXPECT_EQ(svg(), scene);
  EXPECT_EQ(formatEvents(session().recording()), text);
}

}  // namespace
}  // namespace deco::test
