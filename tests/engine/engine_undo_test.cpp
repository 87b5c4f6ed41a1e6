// Engine::detachModules / reattachModules / discardModules (src/engine/engine.h), the engine's
// side of undo and redo: detached modules leave the list (hooks and environments told),
// keep their state, and come back under their ids at their place in the list; environments
// hear suspendModule, resumeModule and, for discarded ones, removeModule.
#include <gtest/gtest.h>

#include "../env/null_host.h"
#include "engine_test_support.h"

namespace deco::test {
namespace {

class Listening : public Environment {
 public:
  Listening(test::NullHost& host, Log& log) : Environment("Listening", host), log_(log) {}
  Args query(const Args&) override { return {}; }
  void removeModule(ModuleId id) override { log_.push_back("removed " + std::to_string(id)); }
  void suspendModule(ModuleId id) override { log_.push_back("suspended " + std::to_string(id)); }
  void resumeModule(ModuleId id) override { log_.push_back("resumed " + std::to_string(id)); }

 private:
  Log& log_;
};

class CountingHooks : public EngineHooks {
 public:
  std::vector<ModuleId> removed;
  void moduleRemoved(ModuleId id) override { removed.push_back(id); }
};

class EngineUndo : public EngineFixture {
 protected:
  void SetUp() override { engine.addEnvironment(std::make_unique<Listening>(host, events)); }
  test::NullHost host;
  Log events;
};

// A symmetry's group is kept beside the engine's record of it (Engine::Rare): it goes and
// comes back with the detached module.
TEST_F(EngineUndo, ADetachedSymmetryComesBackAsOne) {
  ModuleId s = add("s"), m = add("m");
  engine.setSymmetry(s, Symmetry(k::SymmetryRotation, {4}, Frame{}));
  engine.setModuleSymmetry(m, s);
  DetachedModules detached = engine.detachModules(std::vector<ModuleId>{s});
  EXPECT_EQ(engine.moduleSymmetry(m), 0u);
  engine.reattachModules(std::move(detached));
  EXPECT_EQ(engine.moduleSymmetry(m), s);
  ModuleId other = add("other");
  engine.setModuleSymmetry(other, s);  // it is a symmetry still: it takes a member
  EXPECT_EQ(engine.moduleSymmetry(other), s);
}

TEST_F(EngineUndo, DetachedModulesLeaveAndComeBackAtTheirPlaceWithTheirState) {
  ModuleId a = add("a"), b = add("b"), c = add("c"), d = add("d");
  step();
  int bProduced = probe(b).produceCalls;
  CountingHooks hooks;
  engine.setHooks(&hooks);
  DetachedModules detached = engine.detachModules(std::vector<ModuleId>{b, d, 99});
  engine.setHooks(nullptr);
  EXPECT_EQ(detached.size(), 2u);
  EXPECT_EQ(hooks.removed, (std::vector<ModuleId>{b, d}));
  EXPECT_EQ(events, (Log{"suspended 2", "suspended 4"}));
  EXPECT_FALSE(engine.contains(b));
  EXPECT_EQ(engine.moduleCount(), 2u);
  EXPECT_EQ(producedInStep(), (std::vector<std::string>{"a", "c"}));
  ModuleId e = add("e");
  engine.reattachModules(std::move(detached));
  EXPECT_TRUE(detached.empty());
  EXPECT_EQ(listNames(), (std::vector<std::string>{"a", "b", "c", "d", "e"}));
  EXPECT_TRUE(engine.contains(b));
  EXPECT_EQ(probe(b).produceCalls, bProduced);  // the same module, not a new one
  EXPECT_EQ(probe(b).id, b);
  EXPECT_EQ(engine.moduleCount(), 5u);
  EXPECT_EQ(events, (Log{"suspended 2", "suspended 4", "resumed 2", "resumed 4"}));
  (void)a, (void)c, (void)e;
}

TEST_F(EngineUndo, AModuleWhosePredecessorIsGoneComesBackAtTheEnd) {
  ModuleId a = add("a"), b = add("b");
  add("c");
  DetachedModules detached = engine.detachModules(std::vector<ModuleId>{b});
  engine.removeModule(a);
  add("d");
  engine.reattachModules(std::move(detached));
  EXPECT_EQ(listNames(), (std::vector<std::string>{"c", "d", "b"}));
}

TEST_F(EngineUndo, TheFirstModuleComesBackAtTheFront) {
  ModuleId a = add("a");
  add("b");
  DetachedModules detached = engine.detachModules(std::vector<ModuleId>{a});
  engine.reattachModules(std::move(detached));
  EXPECT_EQ(listNames(), (std::vector<std::string>{"a", "b"}));
}

TEST_F(EngineUndo, DiscardedModulesAreRemovedForGood) {
  ModuleId a = add("a");
  DetachedModules detached = engine.detachModules(std::vector<ModuleId>{a});
  engine.discardModules(std::move(detached));
  EXPECT_EQ(events, (Log{"suspended 1", "removed 1"}));
  EXPECT_FALSE(engine.contains(a));
  EXPECT_EQ(engine.moduleCount(), 0u);
}

TEST_F(EngineUndo, NotDuringAPass) {
  ModuleId first = 0;
  first = add("a", {.produce = [&](Engine& e, ProbeModule&) {
    EXPECT_THROW(e.detachModules(std::vector<ModuleId>{first}), EngineError);
    return CallResult::DontCallAgain;
  }});
  step();
  EXPECT_TRUE(engine.contains(first));
}

}  // namespace
}  // namespace deco::test
