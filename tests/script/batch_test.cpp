// A scriptal's modules are produced and rendered in batches, one call into JS per run of
// modules (ScriptRuntime as ModuleBatcher, engine.js's batch loops). These tests pin that a
// batch behaves as calling the modules one by one would, where a module changes the work of
// the ones after it: removing them, stopping the pass, switching their calls off, asking
// whether they were processed, and when the run is longer than one batch. The modules a produce
// batch adds wait in engine.js's queue until C++ looks at the engine (ScriptBatcher): they get
// the ids and places adding them one by one would give, also past the queue's length and at
// the module limit.
#include <gtest/gtest.h>

#include "engine/engine.h"
#include "render/command_list.h"
#include "../support/resident_pages.h"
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

// The engine's module ids, in its list order.
std::string idsInListOrder(Engine& engine) {
  std::string ids;
  for (ModuleId id : engine.moduleIds()) ids += (ids.empty() ? "" : ",") + std::to_string(id);
  return ids;
}

TEST_F(ScriptBatch, ModulesAddedInAProduceBatchGetTheIdsAndPlacesOfTheirCreators) {
  load("main.js",
       "Engine.setParameter(kInsertModule, kKeepInPlace);\n"
       "var made = [], seen = [];\n"
       "function C(name) { this.name = name; }\n"
       "function P(name) { this.name = name; Engine.addModule(this); }\n"
       "P.prototype.produce = function () {\n"
       "  var a = Engine.addModule(new C(this.name + '1')), b = Engine.addModule(new C(this.name + '2'));\n"
       "  made.push(a, b);\n"
       "  if (this.name === 'q') { seen.push(Engine.moduleProcessed(a)); Engine.removeModule(b); }\n"
       "  return kDontCallAgain;\n"
       "};\n"
       "['p', 'q', 'r'].forEach(function (n) { new P(n); });\n"
       "function listed() { return made.filter(function (m) { return m.name !== 'q2'; }); }\n");
  step();
  EXPECT_EQ(eval("seen.join()"), "true");
  // In list order each creator's children follow it: p p1 p2 q q1 r r1 r2, ids 1 4 5 2 6 3 8 9.
  EXPECT_EQ(idsInListOrder(engine()), "1,4,5,2,6,3,8,9");
  EXPECT_EQ(eval("listed().map(function (m) { return Engine.__idOf(m); }).join()"), "4,5,6,8,9");
  EXPECT_EQ(eval("listed().map(function (m) { return Engine.moduleProcessed(m); }).join()"),
            "false,false,false,false,false");
}

// What the runtime's pool of ScriptModules holds, read by a function of the test's own that
// does not go through the engine (the natives do, and so add the queued modules first).
ScriptRuntime* observed = nullptr;
JSValueRef scriptModulesMade(JSContextRef ctx, JSObjectRef, JSObjectRef, size_t, const JSValueRef*, JSValueRef*) {
  return JSValueMakeNumber(ctx, static_cast<double>(observed->modulePool().size()));
}

TEST_F(ScriptBatch, ModulesAddedInAProduceBatchWaitInEngineJsUntilCppLooksAtTheEngine) {
  observed = &runtime();
  JSContextRef ctx = runtime().context();
  js::setProperty(ctx, JSContextGetGlobalObject(ctx), "scriptModulesMade",
                  JSObjectMakeFunctionWithCallback(ctx, js::String("scriptModulesMade"), scriptModulesMade));
  load("main.js",
       "var counts = [];\n"
       "function C() {}\n"
       "function P() { Engine.addModule(this); }\n"
       "P.prototype.produce = function () {\n"
       "  var c = Engine.addModule(new C()); Engine.addModule(new C()); Engine.addModule(new C());\n"
       "  counts.push(scriptModulesMade());\n"
       "  Engine.moduleProcessed(c);\n"
       "  counts.push(scriptModulesMade());\n"
       "  return kDontCallAgain;\n"
       "};\n"
       "new P();\n"
       "counts.push(scriptModulesMade());\n");
  step();
  // No crossing into C++ per Engine.addModule: the three wait until moduleProcessed.
  EXPECT_EQ(eval("counts.join()"), "1,1,4");
  EXPECT_EQ(engine().moduleCount(), 4u);
}

TEST_F(ScriptBatch, AProduceAddingMoreModulesThanTheQueueHoldsGetsThemAllInOrder) {
  load("main.js",
       "var made = [];\n"
       "function C() {}\n"
       "function P() { Engine.addModule(this); }\n"
       "P.prototype.produce = function () {\n"
       "  for (var i = 0; i < 10000; i++) made.push(Engine.addModule(new C()));\n"
       "  return kDontCallAgain;\n"
       "};\n"
       "new P();\n");
  step();
  EXPECT_EQ(engine().moduleCount(), 10001u);
  EXPECT_EQ(number("made.every(function (m, i) { return Engine.__idOf(m) === i + 2; }) ? 1 : 0"), 1);
  std::vector<ModuleId> ids = engine().moduleIds();
  for (size_t i = 0; i < ids.size(); ++i) ASSERT_EQ(ids[i], i + 1);
}

TEST_F(ScriptBatch, TheModuleLimitStopsTheAddThatPassesItInsideAProduceBatch) {
  start({}, EngineLimits{.maxModules = 10});
  load("main.js",
       "var added = 0, error = '';\n"
       "function C() {}\n"
       "function P() { Engine.addModule(this); }\n"
       "P.prototype.produce = function () {\n"
       "  try { for (;;) { Engine.addModule(new C()); added++; } } catch (e) { error = e.message; }\n"
       "  return kDontCallAgain;\n"
       "};\n"
       "new P(); new P();\n");
  step();
  EXPECT_EQ(number("added"), 8);
  EXPECT_EQ(eval("error").rfind("module limit of 10 reached", 0), 0u) << eval("error");
  EXPECT_EQ(engine().moduleCount(), 10u);
}

TEST_F(ScriptBatch, ModulesAddedBeforeAProduceThrowsAreInTheEngine) {
  load("main.js",
       "function C() {}\n"
       "function P() { Engine.addModule(this); }\n"
       "P.prototype.produce = function () { Engine.addModule(new C()); Engine.addModule(new C()); throw new Error('no'); };\n"
       "new P();\n");
  EXPECT_THROW(step(), ScriptError);
  EXPECT_EQ(engine().moduleCount(), 3u);
  EXPECT_EQ(idsInListOrder(engine()), "1,2,3");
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
  CommandList replayed;  // the frame came in its planar form: replayed, the same calls
  Recorder again(replayed);
  replay(calls, again);
  EXPECT_EQ(replayed.data, expected.data);
}

TEST_F(ScriptBatch, AStartUpTakesNoPageOfTheBatchArraysAndABatchTakesTheOnesItWrites) {
  std::span<const int32_t> results = runtime().batcher().results();
  EXPECT_EQ(residentPages(results.data(), results.size_bytes()), 0u);  // the boot and its prelude
  load("main.js", kLetters);
  step();
  EXPECT_EQ(eval("log.join(' ')"), "pa pb pc pd ra rb rc rd");
  EXPECT_EQ(residentPages(results.data(), results.size_bytes()), 1u);  // four modules' results
}

}  // namespace
}  // namespace deco::test
