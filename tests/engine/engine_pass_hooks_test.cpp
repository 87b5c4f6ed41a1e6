// The EngineHooks that Topology needs (src/engine/engine.h), driven by native modules: the
// produce pass is bracketed by beginProducePass / endProducePass (every step, and producePass
// on its own; end still inside the pass, not after a produce threw), and removeModule /
// clearModules report the modules that leave.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine_test_support.h"

namespace deco::test {
namespace {

// Logs the pass and removal hooks into the fixture's log, with whether the engine is still in
// the produce pass.
class PassHooks : public EngineHooks {
 public:
  PassHooks(Engine& engine, Log& log) : engine_(engine), log_(log) {}
  void beginProducePass() override { log_.push_back(std::string("begin") + (engine_.inProducePass() ? " in pass" : "")); }
  void endProducePass() override {
    log_.push_back(std::string("end") + (engine_.inProducePass() ? " in pass" : ""));
    if (onEnd) onEnd();
  }
  void moduleRemoved(ModuleId id) override { log_.push_back("removed " + std::to_string(id)); }
  void modulesCleared(ModuleId end) override { log_.push_back("cleared below " + std::to_string(end)); }
  std::function<void()> onEnd;

 private:
  Engine& engine_;
  Log& log_;
};

class EnginePassHooks : public EngineFixture {
 protected:
  void SetUp() override { engine.setHooks(&hooks); }
  void TearDown() override { engine.setHooks(nullptr); }
  PassHooks hooks{engine, log};
};

TEST_F(EnginePassHooks, BracketEveryProducePass) {
  add("a");
  add("b");
  EXPECT_EQ(step(), (Log{"begin in pass", "produce a", "produce b", "end in pass", "render a", "render b"}));
  log.clear();
  engine.producePass();
  EXPECT_EQ(log, (Log{"begin in pass", "produce a", "produce b", "end in pass"}));
}

TEST_F(EnginePassHooks, RunWithoutModulesAndAfterStopPass) {
  EXPECT_EQ(step(), (Log{"begin in pass", "end in pass"}));
  add("a", {.produce = [](Engine& e, ProbeModule&) { e.stopPass(); return kAgain; }});
  add("b");
  EXPECT_EQ(step(), (Log{"begin in pass", "produce a", "end in pass", "render a", "render b"}));
}

TEST_F(EnginePassHooks, EndIsNotCalledWhenAProduceThrows) {
  add("a", {.produce = [](Engine&, ProbeModule&) -> CallResult { throw std::runtime_error("boom"); }});
  log.clear();
  EXPECT_THROW(engine.producePass(), std::runtime_error);
  EXPECT_EQ(log, (Log{"begin in pass", "produce a"}));
}

TEST_F(EnginePassHooks, ModulesRemovedAtTheEndOfThePassAreGoneBeforeTheNext) {
  ModuleId a = add("a");
  ModuleId b = add("b");
  hooks.onEnd = [&] { engine.removeModule(b); };  // as deferred removals are applied
  log.clear();
  engine.producePass();
  EXPECT_EQ(log, (Log{"begin in pass", "produce a", "produce b", "end in pass", "removed " + std::to_string(b)}));
  hooks.onEnd = nullptr;
  EXPECT_FALSE(engine.contains(b));
  EXPECT_TRUE(engine.contains(a));
  EXPECT_EQ(producedInStep(), (Labels{"a"}));
}

TEST_F(EnginePassHooks, RemovalsAreReportedOnceAndClearingReportsTheIdRange) {
  ModuleId a = add("a");
  add("b", {.produce = [a](Engine& e, ProbeModule&) { e.removeModule(a); return kAgain; }});
  log.clear();
  engine.producePass();
  EXPECT_EQ(log, (Log{"begin in pass", "produce a", "produce b", "removed " + std::to_string(a), "end in pass"}));
  log.clear();
  engine.removeModule(a);  // removed already: nothing to report
  EXPECT_TRUE(log.empty());
  add("c");
  engine.clearModules();
  EXPECT_EQ(log, (Log{"cleared below " + std::to_string(engine.idEnd())}));
  EXPECT_EQ(engine.idEnd(), 4u);
}

}  // namespace
}  // namespace deco::test
