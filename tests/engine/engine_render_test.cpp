// Tests of deco::Engine's render pass (src/engine/engine.h; paper Sections 7, 7.2, 7.3 and
// Appendix A): modules drawn in list order between beginModule(id)/endModule, module ids,
// when render is called and when saved calls (kModuleSaveRenderCalls) are replayed instead,
// kIncrementalRender, kCall for render, stopPass, kApplyFrame / kModuleApplyFrame, and
// RenderAPI state flowing from one module to the next (paper Listing 2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/constants.h"
#include "engine/engine.h"
#include "engine_test_support.h"
#include "render/scene.h"

namespace deco::test {
namespace {

class EngineRender : public EngineFixture {
 protected:
  // A render that draws the line (0,0)-(0,n) on its n-th call, so that each call's output
  // differs from the last one and a replay is told apart from a new call.
  static Behaviour countingLine(CallResult result, bool hasProduce = false) {
    return {.draw = [result, n = 0](RenderAPI& api) mutable {
              api.line({0, 0, 0}, {0, static_cast<double>(++n), 0});
              return result;
            },
            .hasProduce = hasProduce};
  }
  static Behaviour drawsPoint(double x) {
    return {.draw = [x](RenderAPI& api) { return api.point({x, 0, 0}), kAgain; }};
  }
  static Behaviour unitLine(std::optional<Frame> frame = {}) {
    return {.draw = [](RenderAPI& api) { return api.line({0, 0, 0}, {0, 1, 0}), kAgain; },
            .hasProduce = false,
            .frame = frame};
  }
  static Behaviour turns(double degrees, std::optional<Frame> frame = {}) {
    return {.draw = [degrees](RenderAPI& api) { return api.multMatrix(Frame::rotation(degrees, {0, 0, 1})), kAgain; },
            .hasProduce = false,
            .frame = frame};
  }
  // A module at (10, 0) drawing the unit line along its heading.
  ModuleId addFramed(const std::string& label) { return add(label, unitLine(Frame::translation({10, 0, 0}))); }

  // Steps and checks that the frame is the one `previous` holds, call for call.
  void expectStepRepeats(const CommandList& previous) {
    step();
    EXPECT_EQ(decode(frame), decode(previous));
    EXPECT_EQ(frame.data, previous.data);
    EXPECT_EQ(frame.strings, previous.strings);
  }
  // Steps and checks that module `id` drew its line of length `length`.
  void expectStepDraws(ModuleId id, int length) {
    step();
    EXPECT_EQ(decode(frame), (Log{"begin " + std::to_string(id), "line (0,0)-(0," + std::to_string(length) + ")", "end"}));
  }
};

TEST_F(EngineRender, DrawsModulesInListOrderBetweenBeginAndEndModule) {
  EXPECT_EQ(add("a", drawsPoint(1)), 1u);
  EXPECT_EQ(add("b", drawsPoint(2)), 2u);
  EXPECT_EQ(add("c", drawsPoint(3)), 3u);
  step();
  EXPECT_EQ(decode(frame), (Log{"begin 1", "point (1,0)", "end", "begin 2", "point (2,0)", "end", "begin 3",
                                "point (3,0)", "end"}));
}

TEST_F(EngineRender, IdsFollowCreationOrderAndAreNotReused) {
  add("a", drawsPoint(1));
  ModuleId b = add("b", drawsPoint(2));
  engine.removeModule(b);
  EXPECT_EQ(add("c", drawsPoint(3)), 3u);
  step();
  EXPECT_EQ(decode(frame), (Log{"begin 1", "point (1,0)", "end", "begin 3", "point (3,0)", "end"}));
}

TEST_F(EngineRender, ModuleWithoutRenderIsNotDrawn) {
  add("a", drawsPoint(1));
  add("invisible", {.hasRender = false});
  add("c", drawsPoint(3));
  EXPECT_EQ(renderedInStep(), (Labels{"a", "c"}));
  EXPECT_EQ(decode(frame), (Log{"begin 1", "point (1,0)", "end", "begin 3", "point (3,0)", "end"}));
}

TEST_F(EngineRender, ModuleRemovedEarlierInTheRenderPassIsNotDrawn) {
  ModuleId b = 0;
  add("a", {.draw = [&](RenderAPI&) { return engine.removeModule(b), kAgain; }});
  b = add("b", drawsPoint(2));
  add("c", drawsPoint(3));
  EXPECT_EQ(renderedInStep(), (Labels{"a", "c"}));
  EXPECT_EQ(decode(frame), (Log{"begin 1", "end", "begin 3", "point (3,0)", "end"}));
  EXPECT_EQ(listNames(), (Labels{"a", "c"}));
}

TEST_F(EngineRender, ModulesCreatedInThisStepAreDrawnInIt) {
  add("parent", {.produce = [this](Engine& e, ProbeModule&) {
    spawn(e, log, "child", drawsPoint(2));
    return kDont;
  }});
  EXPECT_EQ(renderedInStep(), (Labels{"parent", "child"}));
}

TEST_F(EngineRender, DontCallAgainReplaysTheSavedCallsInLaterFrames) {
  ModuleId m = add("still", countingLine(kDont));
  expectStepDraws(m, 1);
  CommandList first = frame;
  expectStepRepeats(first);
  expectStepRepeats(first);
  EXPECT_EQ(probe(m).renderCalls, 1);
}

TEST_F(EngineRender, WithoutSavedCallsRenderIsCalledEveryFrame) {
  ModuleId m = add("unsaved", countingLine(kDont));
  engine.setModuleParameter(m, k::ModuleSaveRenderCalls, 0);
  expectStepDraws(m, 1);
  expectStepDraws(m, 2);
  expectStepDraws(m, 3);
}

TEST_F(EngineRender, SwitchingSavedCallsOffDropsWhatWasSaved) {
  ModuleId m = add("m", countingLine(kDont));
  expectStepDraws(m, 1);
  engine.setModuleParameter(m, k::ModuleSaveRenderCalls, 0);
  expectStepDraws(m, 2);
  engine.setModuleParameter(m, k::ModuleSaveRenderCalls, 1);
  expectStepDraws(m, 3);  // nothing saved yet: called
  CommandList third = frame;
  expectStepRepeats(third);
}

TEST_F(EngineRender, ModuleWhoseProduceRanIsRenderedAgain) {
  // Its render says kDontCallAgain; its produce runs in steps 1 and 2, not in step 3.
  Behaviour growTwice = countingLine(kDont, /*hasProduce=*/true);
  growTwice.produce = [](Engine&, ProbeModule& self) { return self.produceCalls < 2 ? kAgain : kDont; };
  ModuleId m = add("growing", growTwice);
  expectStepDraws(m, 1);
  expectStepDraws(m, 2);
  CommandList second = frame;
  expectStepRepeats(second);
  EXPECT_EQ(probe(m).produceCalls, 2);
  EXPECT_EQ(probe(m).renderCalls, 2);
}

TEST_F(EngineRender, RenderCallDisabledReplaysTheSavedCalls) {
  ModuleId m = add("m", countingLine(kAgain));
  expectStepDraws(m, 1);
  CommandList first = frame;
  engine.setModuleCall(m, k::Render, false);
  expectStepRepeats(first);
  expectStepRepeats(first);
  engine.setModuleCall(m, k::Render, true);
  expectStepDraws(m, 2);
  expectStepDraws(m, 3);  // it said kCallAgain
}

TEST_F(EngineRender, RenderCallEnabledCallsADontCallAgainRenderOnceMore) {
  ModuleId m = add("m", countingLine(kDont));
  expectStepDraws(m, 1);
  engine.setModuleCall(m, k::Render, true);
  expectStepDraws(m, 2);
  CommandList second = frame;
  expectStepRepeats(second);
}

TEST_F(EngineRender, RenderCallDisabledStaysOffAlsoWhenItsProduceRuns) {
  // Paper Appendix A: with kCall, kRender, 0 the render "will not be called unless it is set to
  // 1 again" — a module whose produce runs every step included.
  ModuleId m = add("m", countingLine(kAgain, /*hasProduce=*/true));
  expectStepDraws(m, 1);
  CommandList first = frame;
  engine.setModuleCall(m, k::Render, false);
  EXPECT_FALSE(engine.getModuleCall(m, k::Render));
  expectStepRepeats(first);
  EXPECT_EQ(probe(m).renderCalls, 1);
  EXPECT_EQ(probe(m).produceCalls, 2);
}

TEST_F(EngineRender, IncrementalRenderKeepsModulesWhoseCallsAreNotSaved) {
  // The frame is redrawn every step, so a module drawn once must still be in later frames.
  engine.setParameter(k::IncrementalRender, 1);
  ModuleId m = add("m", countingLine(kAgain));
  engine.setModuleParameter(m, k::ModuleSaveRenderCalls, 0);
  expectStepDraws(m, 1);
  CommandList first = frame;
  expectStepRepeats(first);
  EXPECT_EQ(probe(m).renderCalls, 1);
}

TEST_F(EngineRender, IncrementalRenderCallsRenderOnceUntilReenabled) {
  engine.setParameter(k::IncrementalRender, 1);
  // Even asking to be called again, with its produce running every step.
  ModuleId m = add("m", countingLine(kAgain, /*hasProduce=*/true));
  expectStepDraws(m, 1);
  CommandList first = frame;
  expectStepRepeats(first);
  expectStepRepeats(first);
  engine.setModuleCall(m, k::Render, true);
  expectStepDraws(m, 2);
  CommandList second = frame;
  expectStepRepeats(second);
  EXPECT_EQ(probe(m).renderCalls, 2);
  EXPECT_EQ(probe(m).produceCalls, 5);
}

TEST_F(EngineRender, StopPassEndsTheRenderPass) {
  add("a", drawsPoint(1));
  add("b", {.draw = [this](RenderAPI&) {
    if (engine.stepCount() == 1) engine.stopPass();
    return kAgain;
  }});
  add("c", drawsPoint(3));
  EXPECT_EQ(renderedInStep(), (Labels{"a", "b"}));
  EXPECT_EQ(decode(frame), (Log{"begin 1", "point (1,0)", "end", "begin 2", "end"}));
  EXPECT_EQ(renderedInStep(), (Labels{"a", "b", "c"}));
}

const Log kFramed{"push", "mult", "line (10,0)-(10,1)", "pop"};
const Log kUnframed{"line (0,0)-(0,1)"};

// The frame of modules `ids` as `begin id, body…, end` per module.
Log modules(std::initializer_list<std::pair<ModuleId, Log>> parts) {
  Log out;
  for (const auto& [id, body] : parts) {
    out.push_back("begin " + std::to_string(id));
    out.insert(out.end(), body.begin(), body.end());
    out.push_back("end");
  }
  return out;
}

TEST_F(EngineRender, ModuleFrameIsPushedMultipliedAndPoppedByDefault) {
  addFramed("m");
  step();
  EXPECT_EQ(decode(frame), modules({{1, kFramed}}));
}

TEST_F(EngineRender, ApplyFrameOffDrawsInTheParentFrame) {
  engine.setParameter(k::ApplyFrame, 0);
  addFramed("m");
  step();
  EXPECT_EQ(decode(frame), modules({{1, kUnframed}}));
}

TEST_F(EngineRender, ModuleApplyFrameOverridesTheEngine) {
  ModuleId a = addFramed("a");
  ModuleId b = addFramed("b");
  engine.setParameter(k::ApplyFrame, 0);
  engine.setModuleParameter(a, k::ModuleApplyFrame, 1);
  step();
  EXPECT_EQ(decode(frame), modules({{a, kFramed}, {b, kUnframed}}));
  engine.setParameter(k::ApplyFrame, 1);
  engine.setModuleParameter(a, k::ModuleApplyFrame, 0);
  step();
  EXPECT_EQ(decode(frame), modules({{a, kUnframed}, {b, kFramed}}));
}

TEST_F(EngineRender, AppliedFrameShowsInTheRecordersTransform) {
  std::vector<Frame> seen;
  Frame at = Frame::translation({3, 4, 0}) * Frame::rotation(30, {0, 0, 1});
  add("m", {.draw = [&](RenderAPI& api) { return seen.push_back(api.currentFrame()), kAgain; }, .frame = at});
  CommandList out;
  Recorder recorder(out);
  engine.step(recorder);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], at);
  EXPECT_EQ(recorder.state().ctm(), Frame::identity());  // popped after the module
}

TEST_F(EngineRender, TransformOfAModuleWithoutFrameCarriesOverToTheNext) {
  add("turn", turns(90));
  add("line", unitLine());
  step();
  EXPECT_EQ(decode(frame), modules({{1, {"mult"}}, {2, {"line (0,0)-(-1,0)"}}}));
}

TEST_F(EngineRender, OnlyTheAutomaticFrameIsPoppedAfterAModule) {
  // The turn happens inside the framed module's push/pop: it ends with the module.
  add("framed turn", turns(90, Frame::translation({10, 0, 0})));
  add("line", unitLine());
  step();
  EXPECT_EQ(decode(frame), modules({{1, {"push", "mult", "mult", "pop"}}, {2, kUnframed}}));
}

TEST_F(EngineRender, ListingTwoBracketsAndTurnsActOnTheFollowingModules) {
  engine.setParameter(k::InsertModule, k::KeepInPlace);
  addListingTwoAxiom(engine, log);
  step();  // [ -(25) F A ] +(35) F A
  auto deg = [](double d) { return d * std::numbers::pi / 180; };
  Log lines = withPrefix(decode(frame), "line ");
  EXPECT_EQ(lines, (Log{"(0,0)-" + xy({std::sin(deg(25)), std::cos(deg(25)), 0}),
                        "(0,0)-" + xy({-std::sin(deg(35)), std::cos(deg(35)), 0})}));
}

TEST_F(EngineRender, ReplayedInstanceDefinitionsRebuildTheSameScene) {
  ModuleId m = add("flower", {.draw = [](RenderAPI& api) {
                                api.beginInstance("flower");
                                api.circle({0, 0, 0}, 1);
                                api.endInstance();
                                return kDont;
                              },
                              .hasProduce = false});
  Scene scene;
  SceneRecorder recorder(scene);
  recorder.beginFrame();
  engine.step(recorder);
  Scene first = scene;
  ASSERT_EQ(scene.instances.count("flower"), 1u);
  EXPECT_EQ(decode(scene.frame), modules({{m, {"drawInstance flower"}}}));
  recorder.beginFrame();
  engine.step(recorder);
  EXPECT_EQ(probe(m).renderCalls, 1);
  EXPECT_EQ(scene.frame.data, first.frame.data);
  EXPECT_EQ(scene.frame.strings, first.frame.strings);
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_EQ(scene.instances["flower"].data, first.instances["flower"].data);
}

}  // namespace
}  // namespace deco::test
