// The Flash-style host of src/host/model_runner.h, through the one model runner and the Session:
// a scriptal with an initial object runs with kIncrementalRender on (unless it sets it), so a
// module that renders and then removes itself stays drawn, and undo of its stroke takes the
// drawing away; kIncrementalRender 0 redraws each pass; kCommandNextFrame[, kEmptyFrame] makes
// timeline frames (copies, or empty), cut between render passes (also from StartEachRender,
// which still sees the last pass's frame); kRenderAPIname is "Flash";
// undo drops the timeline frames of the step it undoes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/constants.h"
#include "host/model_runner.h"
#include "render/command_list.h"
#include "session_test_support.h"

namespace deco::test {
namespace {

// The circles a frame draws.
size_t circles(const CommandList& frame) {
  size_t n = 0;
  const auto& d = frame.data;
  for (size_t i = 0; i < d.size(); i += commandLength(d, i)) n += static_cast<int>(d[i]) == static_cast<int>(Op::Circle);
  return n;
}

// Every produce adds a Dot; a Dot draws one circle and removes itself in that render.
constexpr const char* kDots = R"(
function Dot(x) { this.x = x }
Dot.prototype.render = function (api) { api.Circle(new Vector3(this.x, 0, 0), 0.5); Engine.removeModule(this); return kDontCallAgain }
function Source() { this.n = 0 }
Source.prototype.produce = function (engine) { engine.addModule(new Dot(this.n++)); return this.n < 4 ? kCallAgain : kDontCallAgain }
)";

class FlashHost : public SessionTest {
 protected:
  ModelRunner& load(const std::string& source) {
    runner_ = std::make_unique<ModelRunner>(ModelOptions{});
    runner_->load(write("model.js", source));
    return *runner_;
  }
  // The number of circles of each timeline frame.
  std::vector<size_t> timelineCircles(Scene& scene) {
    std::vector<size_t> out;
    for (size_t i = 0; i < runner_->timelineSize(); ++i)
      runner_->visitTimelineFrame(scene, i, [&](const Scene& s) { out.push_back(circles(s.frame)); });
    return out;
  }
  std::unique_ptr<ModelRunner> runner_;
};

TEST_F(FlashHost, AnInitialObjectTurnsIncrementalRenderOnUnlessTheScriptalSetsIt) {
  EXPECT_EQ(load("Engine.setInitialObject({ produce: function () {} })").engine().getParameter(k::IncrementalRender), 1);
  EXPECT_EQ(load("var x = 1").engine().getParameter(k::IncrementalRender), 0);
  EXPECT_EQ(load("Engine.setParameter(kIncrementalRender, 0)\nEngine.setInitialObject({ produce: function () {} })")
                .engine().getParameter(k::IncrementalRender), 0);
}

TEST_F(FlashHost, AModuleThatRendersThenRemovesItselfStaysDrawn) {
  ModelRunner& runner = load(std::string(kDots) + "Engine.addModule(new Source)\nEngine.setInitialObject({ produce: function () {} })\n");
  Scene scene;
  runner.run(scene, RunLength{6, 10, ""});
  EXPECT_EQ(circles(scene.frame), 4u);  // every dot, though none is left in the engine
  EXPECT_EQ(runner.engine().moduleCount(), 1u);
}

TEST_F(FlashHost, WithIncrementalRenderOffARemovedModuleVanishes) {
  ModelRunner& runner = load(std::string(kDots) + "Engine.addModule(new Source)\nEngine.setParameter(kIncrementalRender, 0)\n"
                                                  "Engine.setInitialObject({ produce: function () {} })\n");
  Scene scene;
  runner.run(scene, RunLength{6, 10, ""});
  EXPECT_EQ(circles(scene.frame), 0u);
}

TEST_F(FlashHost, UndoOfAStrokeTakesItsRetainedDrawingsAway) {
  open(std::string(kDots) + "Engine.addEnvironment(\"Brush\")\n"
                            "Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Source) } })\n");
  stroke(0, 0, 1, 1, 1, 3);
  stroke(2, 2, 3, 3, 1, 3);
  EXPECT_EQ(circles(session().scene().frame), 8u);
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(circles(session().scene().frame), 4u);  // the second stroke's dots, their modules long gone
  ASSERT_TRUE(session().redo());
  EXPECT_EQ(circles(session().scene().frame), 8u);
}

// Each step one Dot; StartEach ends the frame (before this step's pass) once one was drawn.
std::string frames(const std::string& command) {
  return std::string(kDots) + "Engine.addModule(new Source)\nEngine.setInitialObject({ produce: function () {} })\n"
         "var drawn = 0\nvar name = RenderAPI.getParameter(kRenderAPIname)\n"
         "function StartEach() { if (drawn++) RenderAPI.command(" + command + ") }\n";
}

TEST_F(FlashHost, NextFrameWithEmptyFrameStartsEachFrameEmpty) {
  ModelRunner& runner = load(frames("kCommandNextFrame, kEmptyFrame"));
  Scene scene;
  runner.run(scene, RunLength{4, 10, ""});
  EXPECT_EQ(timelineCircles(scene), (std::vector<size_t>{1, 1, 1, 1}));
  EXPECT_EQ(circles(scene.frame), 1u);  // -o: the last frame
}

TEST_F(FlashHost, NextFrameAloneStartsEachFrameAsACopy) {
  ModelRunner& runner = load(frames("kCommandNextFrame"));
  Scene scene;
  runner.run(scene, RunLength{4, 10, ""});
  EXPECT_EQ(timelineCircles(scene), (std::vector<size_t>{1, 2, 3, 4}));
}

TEST_F(FlashHost, NextFrameFromARenderEndsTheFrameAfterThatPass) {
  ModelRunner& runner = load(std::string(kDots) + "Engine.addModule(new Source)\nEngine.setParameter(kIncrementalRender, 1)\n"
                             "function EndEachRender() { RenderAPI.command(kCommandNextFrame, kEmptyFrame) }\n");
  Scene scene;
  runner.run(scene, RunLength{3, 10, ""});
  // Each pass's dot, then the empty frame the last command started.
  EXPECT_EQ(timelineCircles(scene), (std::vector<size_t>{1, 1, 1, 0}));
}

TEST_F(FlashHost, NextFrameFromStartEachRenderEndsTheFrameWithTheLastPass) {
  // Each step one module more, each drawing a circle, and StartEachRender one of its own before
  // it ends the frame (from the second pass on): the cut still holds the pass before, whose
  // memory the new frame takes over only once its modules draw.
  ModelRunner& runner = load(R"(function G() {}
G.prototype.produce = function () { Engine.addModule(new G); return kDontCallAgain }
G.prototype.render = function (api) { api.Circle(1) }
Engine.addModule(new G)
var passes = 0
function StartEachRender(api) { if (passes++) RenderAPI.command(kCommandNextFrame); api.Circle(2) }
)");
  Scene scene;
  runner.run(scene, RunLength{3, 10, ""});
  EXPECT_EQ(timelineCircles(scene), (std::vector<size_t>{3, 4, 5}));
}

TEST_F(FlashHost, AScriptalThatMakesNoFrameHasNoTimelineAndTheRendererIsFlash) {
  ModelRunner& runner = load(std::string(kDots) + "Engine.addModule(new Source)\nvar name = RenderAPI.getParameter(kRenderAPIname)\n");
  Scene scene;
  runner.run(scene, RunLength{4, 10, ""});
  EXPECT_EQ(runner.timelineSize(), 0u);
  runner.runtime().evaluate("if (name !== 'Flash') throw new Error(name)", "check.js");
}

TEST_F(FlashHost, UndoDropsTheTimelineFramesOfTheStep) {
  open(std::string(kDots) + "Engine.addEnvironment(\"Brush\")\nvar drawn = 0\n"
                            "function StartEach() { if (drawn++) RenderAPI.command(kCommandNextFrame) }\n"
                            "Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Source) } })\n");
  stroke(0, 0, 1, 1, 1, 2);
  size_t afterFirst = session().timelineSize();
  EXPECT_GT(afterFirst, 0u);
  stroke(2, 2, 3, 3, 1, 2);
  EXPECT_GT(session().timelineSize(), afterFirst);
  ASSERT_TRUE(session().undo());
  EXPECT_EQ(session().timelineSize(), afterFirst);
}

}  // namespace
}  // namespace deco::test
