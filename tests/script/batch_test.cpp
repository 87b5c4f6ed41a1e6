// A scriptal's modules are produced and rendered in batches, one call into JS per run of
// modules (ScriptRuntime as ModuleBatcher, engine.js's batch loops). These tests pin that a
// batch behaves as calling the modules one by one would, where a module changes the work of
// the ones after it: removing them, stopping the pass, switching their calls off, asking
// whether they were processed, and when the run is longer than one batch.
#include <gtest/gtest.h>

#include "engine/engine.h"
#include "render/command_list.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

using ScriptBatch = ScriptTest;

// Modules named by letter, in a global list `all`; each logs its produce and render into `log`.
constexpr const char* kLetters =
    "var log = [], all = [];\n"
    "function M(name) { this.name = name; all.push(this); Engine.addModule(this); }\n"
    "M.prototype.produce = function () { log.push('p' + this.name); if (this.onProduce) this.onProduce(); };\n"
    "M.prototype.render = function (api) { log.push('r' + this.name); api.Point(0, 0); if (this.onRender) this.onRender(); };\n"
    "['a', 'b', 'c', 'd'].forEach(function (n) { new M(n); });\n";

TEST_F(ScriptBatch, ModuleRemovedByAnEarlierOneInProduceIsNeitherProducedNorDrawn) {
  load("main.js", std::string(kLetters) + "all[0].onProduce = function () { Engine.removeModule(all[2]); };\n");
  step();
  EXPECT_EQ(eval("log.join(' ')"), "pa pb pd ra rb rd");
  EXPECT_EQ(count(Op::Point), 3u);
}

TEST_F(ScriptBatch, ModuleRemovedByAnEarlierOneInRenderIsNotDrawn) {
  load("main.js", std::string(kLetters) + "all[1].onRender = function () { Engine.removeModule(all[3]); };\n");
  step();
  EXPECT_EQ(eval("log.join(' ')"), "pa pb pc pd ra rb rc");
}

TEST_F(ScriptBatch, ModuleRemovingItselfLetsTheOthersRun) {
  load("main.js", std::string(kLetters) + "all[1].onProduce = function () { Engine.removeModule(this); };\n");
  step();
  EXPECT_EQ(eval("log.join(' ')"), "pa pb pc pd ra rc rd");
}

TEST_F(ScriptBatch, StopPassEndsTheProducePassInTheMiddleOfABatch) {
  load("main.js", std::string(kLetters) + "all[1].onProduce = function () { Engine.stopPass(); };\n");
  step();
  EXPECT_EQ(eval("log.join(' ')"), "pa pb ra rb rc rd");
}

TEST_F(ScriptBatch, SwitchingALaterModulesProduceOffTakesEffectInTheSamePass) {
  load("main.js",
       std::string(kLetters) + "all[0].onProduce = function () { Engine.setModuleParameter(all[3], kCall, kProduce, 0); };\n");
  step();
  EXPECT_EQ(eval("log.join(' ')"), "pa pb pc ra rb rc rd");
}

TEST_F(ScriptBatch, ModuleProcessedSeesWhichModulesOfTheBatchRanAlready) {
  load("main.js", std::string(kLetters) +
                      "var seen = [];\n"
                      "all[1].onProduce = function () { seen.push(Engine.moduleProcessed(all[0]), Engine.moduleProcessed(all[2])); };\n");
  step();
  EXPECT_EQ(eval("seen.join()"), "true,false");
}

TEST_F(ScriptBatch, RunsLongerThanOneBatchAreAllCalledInOrder) {
  size_t n = 3 * Engine::kMaxBatch + 7;
  load("main.js",
       "var order = [];\n"
       "function N(i) { this.i = i; Engine.addModule(this); }\n"
       "N.prototype.produce = function () { order.push(this.i); return kDontCallAgain; };\n"
       "N.prototype.render = function (api) { api.Point(this.i, 0); };\n"
       "for (var i = 0; i < " + std::to_string(n) + "; i++) new N(i);\n");
  step();
  EXPECT_EQ(number("order.length"), static_cast<double>(n));
  EXPECT_EQ(number("order.every(function (v, i) { return v === i; }) ? 1 : 0"), 1);
  EXPECT_EQ(count(Op::Point), n);
  EXPECT_EQ(count(Op::BeginModule), n);
}

TEST_F(ScriptBatch, AModuleCalledOnItsOwnIsABatchOfOne) {
  // As an environment will call a module's render (paper Section 7.1) outside the passes.
  load("main.js",
       "function M() { this.frame = new Frame2(); this.frame.setPosition(3, 4); Engine.addModule(this); }\n"
       "M.prototype.produce = function (engine) { produced = engine === Engine; return kDontCallAgain; };\n"
       "M.prototype.render = function (api, byEnvironment) { api.Point(0, byEnvironment ? 1 : 0); };\n"
       "var produced = false;\nvar m = new M();\n");
  Module& m = engine().module(1);
  EXPECT_EQ(m.produce(engine()), CallResult::DontCallAgain);
  EXPECT_EQ(eval("produced"), "true");
  CommandList calls;
  Recorder recorder(calls);
  EXPECT_EQ(m.render(recorder, RenderCall{.applyFrame = true, .byEnvironment = true}), CallResult::CallAgain);
  // The frame was applied around the point, and the second argument said "by environment".
  EXPECT_EQ(recorder.currentFrame().position, (Vector3{0, 0, 0}));
  CommandList expected;
  Recorder want(expected);
  want.pushMatrix();
  Frame at;
  at.position = {3, 4, 0};
  want.multMatrix(at);
  want.point({0, 1, 0});
  want.popMatrix();
  EXPECT_EQ(calls.data, expected.data);
}

}  // namespace
}  // namespace deco::test
