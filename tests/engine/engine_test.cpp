// Tests of deco::Engine's module list and produce pass (src/engine/engine.h; paper Sections 4.1
// and 9.1.1, Appendix A, docs/scriptal-api.md "Engine additions"): call order and return codes,
// modules added and removed during a pass, kInsertModule (Listing 2), moduleProcessed, stopPass,
// kCall for produce, the EngineHooks, the module limit, exception safety, the engine parameters,
// the PRNG. The render pass is tested in engine_render_test.cpp.
#include "engine/engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/constants.h"
#include "engine_test_support.h"

namespace deco::test {
namespace {

class EngineProduce : public EngineFixture {
 protected:
  // A produce that adds modules with these labels (which keep producing) and then stops.
  Behaviour spawner(Labels labels) {
    return {.produce = [this, labels](Engine& e, ProbeModule&) {
      for (const auto& label : labels) spawn(e, log, label);
      return kDont;
    }};
  }
  // a, b, c, where a creates a1 and a2, and c creates c1.
  void addCreators() {
    add("a", spawner({"a1", "a2"}));
    add("b");
    add("c", spawner({"c1"}));
  }
  // A produce that runs `f` the first time only and always asks to be called again.
  static Behaviour firstTime(std::function<void(Engine&)> f) {
    return {.produce = [f](Engine& e, ProbeModule& self) {
      if (self.produceCalls == 1) f(e);
      return kAgain;
    }};
  }
};

TEST_F(EngineProduce, CallsEveryProduceOncePerStepInListOrder) {
  add("a");
  add("b");
  add("c");
  EXPECT_EQ(producedInStep(), (Labels{"a", "b", "c"}));
  EXPECT_EQ(producedInStep(), (Labels{"a", "b", "c"}));
  EXPECT_EQ(engine.stepCount(), 2u);
}

TEST_F(EngineProduce, DontCallAgainStopsProduceInLaterSteps) {
  add("once", {.produceResult = kDont});
  add("always");
  EXPECT_EQ(producedInStep(), (Labels{"once", "always"}));
  EXPECT_EQ(producedInStep(), (Labels{"always"}));
  EXPECT_EQ(producedInStep(), (Labels{"always"}));
}

TEST_F(EngineProduce, ModuleWithoutProduceIsNeverProduced) {
  ModuleId inert = add("inert", {.hasProduce = false});
  add("b");
  EXPECT_FALSE(engine.getModuleCall(inert, k::Produce));
  EXPECT_EQ(producedInStep(), (Labels{"b"}));
  engine.setModuleCall(inert, k::Produce, true);  // there is nothing to call
  EXPECT_FALSE(engine.getModuleCall(inert, k::Produce));
  EXPECT_EQ(producedInStep(), (Labels{"b"}));
}

TEST_F(EngineProduce, ModulesAddedDuringProduceWaitForTheNextStep) {
  ModuleId child = 0;
  std::vector<bool> childProcessed;  // moduleProcessed(child) as seen by each later produce
  add("parent", {.produce = [&](Engine& e, ProbeModule&) {
    child = spawn(e, log, "child");
    childProcessed.push_back(e.moduleProcessed(child));
    return kDont;
  }});
  add("sibling", {.produce = [&](Engine& e, ProbeModule&) {
    childProcessed.push_back(e.moduleProcessed(child));
    return kAgain;
  }});
  EXPECT_EQ(producedInStep(), (Labels{"parent", "sibling"}));
  EXPECT_EQ(childProcessed, (std::vector<bool>{true, true}));
  EXPECT_EQ(listNames(), (Labels{"parent", "sibling", "child"}));
  EXPECT_EQ(producedInStep(), (Labels{"sibling", "child"}));
  EXPECT_EQ(childProcessed.back(), false);  // in step 2 the sibling runs before the child
}

TEST_F(EngineProduce, NewModulesGoToTheEndOfTheListByDefault) {
  addCreators();
  step();
  EXPECT_EQ(listNames(), (Labels{"a", "b", "c", "a1", "a2", "c1"}));
}

TEST_F(EngineProduce, KeepInPlacePutsNewModulesRightAfterTheirCreator) {
  engine.setParameter(k::InsertModule, k::KeepInPlace);
  addCreators();
  step();
  EXPECT_EQ(listNames(), (Labels{"a", "a1", "a2", "b", "c", "c1"}));
}

TEST_F(EngineProduce, ListingTwoUnderKeepInPlaceRewritesTheStringInPlace) {
  engine.setParameter(k::InsertModule, k::KeepInPlace);
  addListingTwoAxiom(engine, log);
  step();
  EXPECT_EQ(joined(listNames()), "[ - F A ] + F A");
  EXPECT_EQ(engine.moduleIds(), (std::vector<ModuleId>{2, 3, 4, 5, 6, 7, 8, 9}));
  step();
  EXPECT_EQ(joined(listNames()), "[ - F [ - F A ] + F A ] + F [ - F A ] + F A");
  // The A with id 5 created 10…17, the A with id 9 created 18…25, each in creation order.
  EXPECT_EQ(engine.moduleIds(), (std::vector<ModuleId>{2, 3, 4, 10, 11, 12, 13, 14, 15, 16, 17, 6, 7, 8,
                                                       18, 19, 20, 21, 22, 23, 24, 25}));
  EXPECT_EQ(engine.moduleCount(), 22u);
}

TEST_F(EngineProduce, ListingTwoWithoutKeepInPlaceAppendsTheSuccessors) {
  addListingTwoAxiom(engine, log);
  step();
  EXPECT_EQ(joined(listNames()), "[ - F A ] + F A");
  step();
  EXPECT_EQ(joined(listNames()), "[ - F ] + F [ - F A ] + F A [ - F A ] + F A");
}

TEST_F(EngineProduce, RemovedModuleIsNeverCalledAgain) {
  add("a");
  ModuleId b = add("b");
  add("c");
  step();
  engine.removeModule(b);
  Log l = step();
  EXPECT_EQ(withPrefix(l, "produce "), (Labels{"a", "c"}));
  EXPECT_EQ(withPrefix(l, "render "), (Labels{"a", "c"}));
  EXPECT_FALSE(engine.contains(b));
  EXPECT_THROW(engine.module(b), EngineError);
  EXPECT_EQ(engine.moduleCount(), 2u);
}

TEST_F(EngineProduce, ModuleRemovedEarlierInThePassIsNotCalled) {
  ModuleId b = 0;
  add("a", firstTime([&](Engine& e) { e.removeModule(b); }));
  b = add("b");
  add("c");
  Log l = step();
  EXPECT_EQ(withPrefix(l, "produce "), (Labels{"a", "c"}));
  EXPECT_EQ(withPrefix(l, "render "), (Labels{"a", "c"}));
  EXPECT_EQ(producedInStep(), (Labels{"a", "c"}));
  EXPECT_EQ(engine.moduleCount(), 2u);
}

TEST_F(EngineProduce, ModuleAddedAndRemovedInOnePassNeverRuns) {
  add("a", firstTime([&](Engine& e) { e.removeModule(spawn(e, log, "ghost")); }));
  Log l = step();
  EXPECT_EQ(l, (Log{"produce a", "render a"}));
  EXPECT_EQ(listNames(), (Labels{"a"}));
  EXPECT_EQ(producedInStep(), (Labels{"a"}));
}

TEST_F(EngineProduce, RemovingTwiceIsHarmless) {
  ModuleId c = 0;
  add("a", firstTime([&](Engine& e) {
    e.removeModule(c);
    e.removeModule(c);  // within the pass
  }));
  add("b");
  c = add("c");
  step();
  EXPECT_NO_THROW(engine.removeModule(c));  // and after it
  EXPECT_EQ(listNames(), (Labels{"a", "b"}));
  EXPECT_EQ(engine.moduleCount(), 2u);
  EXPECT_EQ(producedInStep(), (Labels{"a", "b"}));
}

TEST_F(EngineProduce, RemovingAnIdNeverAddedThrows) {
  add("a");
  EXPECT_THROW(engine.removeModule(0), EngineError);  // ids start at 1
  EXPECT_THROW(engine.removeModule(2), EngineError);
  EXPECT_THROW(engine.removeModule(1000), EngineError);
  EXPECT_EQ(engine.moduleCount(), 1u);
  EXPECT_EQ(producedInStep(), (Labels{"a"}));
}

TEST_F(EngineProduce, ModuleCountCountsLiveModulesAlsoDuringAPass) {
  std::vector<size_t> counts;
  add("a", firstTime([&](Engine& e) {
    counts.push_back(e.moduleCount());
    spawn(e, log, "x");
    counts.push_back(e.moduleCount());
    e.removeModule(1);
    counts.push_back(e.moduleCount());
  }));
  add("b");
  step();
  EXPECT_EQ(counts, (std::vector<size_t>{2, 3, 2}));
  EXPECT_EQ(engine.moduleCount(), 2u);
  EXPECT_EQ(engine.moduleIds().size(), 2u);
}

TEST_F(EngineProduce, ModuleProcessedIsTrueOnceItsProduceRanInThisStep) {
  ModuleId a = 0, b = 0, inert = 0;
  Labels seen;
  auto report = [&](Engine& e, ProbeModule& self) {
    auto bit = [&](ModuleId id) { return e.moduleProcessed(id) ? "1" : "0"; };
    seen.push_back(self.name() + ":" + bit(a) + bit(b) + bit(inert));
    return kAgain;
  };
  a = add("a", {.produce = report});
  b = add("b", {.produce = report});
  inert = add("inert", {.hasProduce = false});
  step();
  step();
  EXPECT_EQ(seen, (Labels{"a:100", "b:110", "a:100", "b:110"}));
  EXPECT_EQ(engine.getModuleParameter(b, k::ModuleProcessed), 1);
  EXPECT_EQ(engine.getModuleParameter(inert, k::ModuleProcessed), 0);
}

TEST_F(EngineProduce, MarkingAModuleProcessedSkipsItsProduceThisStep) {
  ModuleId b = 0;
  add("a", firstTime([&](Engine& e) { e.setModuleParameter(b, k::ModuleProcessed, 1); }));
  b = add("b");
  add("c");
  EXPECT_EQ(producedInStep(), (Labels{"a", "c"}));
  EXPECT_TRUE(engine.moduleProcessed(b));
  EXPECT_EQ(producedInStep(), (Labels{"a", "b", "c"}));  // only this step
}

TEST_F(EngineProduce, StopPassEndsTheProducePassOnly) {
  add("a");
  add("b", firstTime([](Engine& e) { e.stopPass(); }));
  add("c");
  Log l = step();
  EXPECT_EQ(withPrefix(l, "produce "), (Labels{"a", "b"}));
  EXPECT_EQ(withPrefix(l, "render "), (Labels{"a", "b", "c"}));  // the render pass is not stopped
  EXPECT_EQ(producedInStep(), (Labels{"a", "b", "c"}));
}

TEST_F(EngineProduce, ProduceCallDisabledSkipsTheModuleUntilEnabled) {
  add("a");
  ModuleId b = add("b");
  engine.setModuleCall(b, k::Produce, false);
  EXPECT_FALSE(engine.getModuleCall(b, k::Produce));
  EXPECT_EQ(producedInStep(), (Labels{"a"}));
  EXPECT_EQ(producedInStep(), (Labels{"a"}));
  engine.setModuleCall(b, k::Produce, true);
  EXPECT_TRUE(engine.getModuleCall(b, k::Produce));
  EXPECT_EQ(producedInStep(), (Labels{"a", "b"}));
}

TEST_F(EngineProduce, ModuleSwitchingItsOwnProduceOffStaysOffWhateverItReturns) {
  // Shipped scripts set kCall, kProduce, 0 on themselves and then fall off the end of produce
  // (which alone would mean "call again").
  add("self-stopping", {.produce = [](Engine& engine, ProbeModule& self) {
                          engine.setModuleCall(self.id, k::Produce, false);
                          return kAgain;
                        }});
  EXPECT_EQ(producedInStep(), (Labels{"self-stopping"}));
  EXPECT_EQ(producedInStep(), (Labels{}));
  EXPECT_FALSE(engine.active());
}

TEST_F(EngineProduce, ProduceCallEnabledRevivesAModuleThatSaidDontCallAgain) {
  ModuleId once = add("once", {.produceResult = kDont});
  step();
  EXPECT_FALSE(engine.getModuleCall(once, k::Produce));
  EXPECT_TRUE(producedInStep().empty());
  engine.setModuleCall(once, k::Produce, true);
  EXPECT_EQ(producedInStep(), (Labels{"once"}));
  EXPECT_TRUE(producedInStep().empty());
}

TEST_F(EngineProduce, ModuleCallRejectsOtherMethodsAndUnknownModules) {
  ModuleId a = add("a");
  EXPECT_THROW(engine.setModuleCall(a, k::Call, true), EngineError);
  EXPECT_THROW(engine.getModuleCall(a, k::ModuleProcessed), EngineError);
  EXPECT_THROW(engine.setModuleCall(a + 1, k::Produce, true), EngineError);
  EXPECT_THROW(engine.getModuleCall(a + 1, k::Render), EngineError);
}

TEST_F(EngineProduce, ActiveOnlyWhileSomeModuleWantsItsProduce) {
  EXPECT_FALSE(engine.active());
  add("inert", {.hasProduce = false});
  EXPECT_FALSE(engine.active());
  ModuleId once = add("once", {.produceResult = kDont});
  EXPECT_TRUE(engine.active());
  step();
  EXPECT_FALSE(engine.active());
  engine.setModuleCall(once, k::Produce, true);
  EXPECT_TRUE(engine.active());
  engine.removeModule(once);
  EXPECT_FALSE(engine.active());
}

TEST_F(EngineProduce, ClearModulesDuringAPassEmptiesTheList) {
  for (int mode : {k::InsertAtEnd, k::KeepInPlace}) {
    SCOPED_TRACE(mode == k::KeepInPlace ? "kKeepInPlace" : "kInsertAtEnd");
    engine.setParameter(k::InsertModule, mode);
    add("a", {.produce = [&](Engine& e, ProbeModule&) {
      spawn(e, log, "child");
      e.clearModules();
      return kAgain;
    }});
    add("b");
    EXPECT_EQ(producedInStep(), (Labels{"a"}));
    EXPECT_EQ(engine.moduleCount(), 0u);
    EXPECT_TRUE(listNames().empty());
    EXPECT_FALSE(engine.active());
    EXPECT_TRUE(step().empty());
  }
}

TEST_F(EngineProduce, ProducePassOnItsOwnProducesEveryModule) {
  // Engine.produce() of a scriptal that steps itself: each call is one full produce pass.
  add("a");
  add("b", spawner({"x"}));
  engine.producePass();
  EXPECT_EQ(withPrefix(log, "produce "), (Labels{"a", "b"}));
  log.clear();
  engine.producePass();
  EXPECT_EQ(withPrefix(log, "produce "), (Labels{"a", "x"}));
}

TEST_F(EngineProduce, RenderPassInsideProduceLeavesTheProducePassIntact) {
  // Engine.render(api) from a produce method: the list must not change under the produce pass.
  CommandList inner;
  Recorder innerTarget(inner);
  add("a", firstTime([&](Engine& e) {
    e.renderPass(innerTarget);
    for (int i = 0; i < 100; ++i) spawn(e, log, "x");  // would be produced now if the list grew
  }));
  add("b");
  EXPECT_EQ(producedInStep(), (Labels{"a", "b"}));
  EXPECT_EQ(engine.moduleCount(), 102u);
  EXPECT_EQ(listNames().at(2), "x");
}

TEST_F(EngineProduce, ProducePassInsideAPassThrows) {
  add("a", firstTime([](Engine& e) { e.producePass(); }));
  EXPECT_THROW(step(), EngineError);
  EXPECT_EQ(producedInStep(), (Labels{"a"}));
}

// --- EngineHooks ---

class LoggingHooks : public EngineHooks {
 public:
  explicit LoggingHooks(Log& log) : log_(log) {}
  std::function<void()> onStartEach;
  void startEach() override {
    log_.push_back("startEach");
    if (onStartEach) onStartEach();
  }
  void startEachRender(RenderAPI& api) override {
    log_.push_back("startEachRender");
    api.point({1, 1, 0});
  }
  void endEachRender(RenderAPI& api) override {
    log_.push_back("endEachRender");
    api.point({2, 2, 0});
  }

 private:
  Log& log_;
};

class EngineHookCalls : public EngineFixture {
 protected:
  void SetUp() override { engine.setHooks(&hooks); }
  LoggingHooks hooks{log};
};

TEST_F(EngineHookCalls, StartEachPrecedesProduceAndTheRenderHooksBracketTheRenderPass) {
  add("a");
  add("b");
  const Log expected{"startEach",       "produce a", "produce b",    "startEachRender",
                     "render a",        "render b",  "endEachRender"};
  EXPECT_EQ(step(), expected);
  EXPECT_EQ(step(), expected);
}

TEST_F(EngineHookCalls, RenderHooksDrawIntoTheTargetAroundTheModules) {
  add("a", {.hasProduce = false});
  step();
  EXPECT_EQ(decode(frame), (Log{"point (1,1)", "begin 1", "end", "point (2,2)"}));
}

TEST_F(EngineHookCalls, ModulesAddedInStartEachAreProducedInThatStep) {
  // StartEach runs before the produce pass: what it adds is not "created during the pass".
  hooks.onStartEach = [&] {
    if (engine.stepCount() == 1) spawn(engine, log, "new");
  };
  add("old");
  EXPECT_EQ(withPrefix(step(), "produce "), (Labels{"old", "new"}));
}

// --- The module limit ---

class EngineModuleLimit : public EngineFixture {
 protected:
  void SetUp() override { engine.setLimits({.maxModules = 3}); }
};

TEST_F(EngineModuleLimit, AddingBeyondTheLimitThrowsAndNamesTheOption) {
  add("a");
  add("b");
  add("c");
  try {
    add("d");
    FAIL() << "no EngineError at the limit";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("--max-modules"), std::string::npos) << e.what();
  }
  EXPECT_EQ(engine.moduleCount(), 3u);
  EXPECT_EQ(listNames(), (Labels{"a", "b", "c"}));
}

TEST_F(EngineModuleLimit, EngineStaysUsableAfterTheLimit) {
  ModuleId a = add("a", {.produce = [&](Engine& e, ProbeModule&) {
    for (int i = 0; i < 5; ++i) spawn(e, log, "x");
    return kAgain;
  }});
  add("b");
  EXPECT_THROW(step(), EngineError);  // the third module hits the limit
  EXPECT_EQ(listNames(), (Labels{"a", "b", "x"}));
  engine.removeModule(a);
  EXPECT_EQ(producedInStep(), (Labels{"b", "x"}));
  add("y");
  EXPECT_EQ(listNames(), (Labels{"b", "x", "y"}));
}

// --- Exceptions from produce ---

class EngineProduceThrows : public EngineFixture {
 protected:
  // a creates x and y, then throws a std::runtime_error the first time; b comes after a.
  void addThrowingCreator() {
    add("a", {.produce = [&](Engine& e, ProbeModule& self) {
      spawn(e, log, "x");
      spawn(e, log, "y");
      if (self.produceCalls == 1) throw std::runtime_error("produce failed");
      return kDont;
    }});
    add("b");
  }
  // Steps once, expecting the exception of addThrowingCreator's a.
  void expectThrowingStep() {
    try {
      step();
      FAIL() << "step() did not propagate the exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "produce failed");
    }
  }
};

TEST_F(EngineProduceThrows, ExceptionLeavesTheListConsistent) {
  addThrowingCreator();
  expectThrowingStep();
  EXPECT_EQ(listNames(), (Labels{"a", "b", "x", "y"}));
  EXPECT_EQ(engine.moduleCount(), 4u);
  EXPECT_FALSE(engine.moduleProcessed(3));  // the pass is over
  add("z");                                 // outside a pass: straight into the list
  EXPECT_EQ(listNames(), (Labels{"a", "b", "x", "y", "z"}));
  // a asks to be called again (it never returned); x and y are produced now.
  EXPECT_EQ(producedInStep(), (Labels{"a", "b", "x", "y", "z"}));
  EXPECT_EQ(engine.moduleCount(), 7u);
}

TEST_F(EngineProduceThrows, ExceptionUnderKeepInPlaceKeepsTheChildrenInPlace) {
  engine.setParameter(k::InsertModule, k::KeepInPlace);
  addThrowingCreator();
  expectThrowingStep();
  EXPECT_EQ(listNames(), (Labels{"a", "x", "y", "b"}));
  EXPECT_EQ(engine.moduleCount(), 4u);
  EXPECT_EQ(producedInStep(), (Labels{"a", "x", "y", "b"}));
  EXPECT_EQ(listNames(), (Labels{"a", "x", "y", "x", "y", "b"}));
}

// --- Parameters ---

class EngineParameters : public EngineFixture {};

TEST_F(EngineParameters, DefaultsAreThoseOfAppendixA) {
  EXPECT_EQ(engine.getParameter(k::ApplyFrame), 1);
  EXPECT_EQ(engine.getParameter(k::InsertModule), k::InsertAtEnd);
  EXPECT_EQ(engine.getParameter(k::RandomEnvironment), 0);
  EXPECT_EQ(engine.getParameter(k::IncrementalRender), 0);
  EXPECT_EQ(engine.getParameter(k::RunSimulation), 0);
  EXPECT_EQ(engine.getParameter(k::NumSimulationSteps), 0);
  EXPECT_EQ(engine.getParameter(k::Cancelled), 0);
}

TEST_F(EngineParameters, EveryParameterRoundTrips) {
  struct Case {
    int parameter;
    double value;
  };
  const Case cases[] = {{k::ApplyFrame, 0},        {k::ApplyFrame, 1},          {k::InsertModule, k::KeepInPlace},
                        {k::InsertModule, k::InsertAtEnd}, {k::RandomEnvironment, 1}, {k::RandomEnvironment, 0},
                        {k::IncrementalRender, 1}, {k::IncrementalRender, 0},   {k::RunSimulation, 1},
                        {k::RunSimulation, 0},     {k::NumSimulationSteps, 1000}, {k::NumSimulationSteps, 0},
                        {k::Cancelled, 1},         {k::Cancelled, 0}};
  for (const Case& c : cases) {
    engine.setParameter(c.parameter, c.value);
    EXPECT_EQ(engine.getParameter(c.parameter), c.value) << "parameter " << c.parameter;
  }
}

TEST_F(EngineParameters, FlagsTakeAnyNonZeroValueAsOn) {
  for (int flag : {k::ApplyFrame, k::RandomEnvironment, k::IncrementalRender, k::RunSimulation, k::Cancelled}) {
    engine.setParameter(flag, 0);
    engine.setParameter(flag, 2);
    EXPECT_EQ(engine.getParameter(flag), 1) << "parameter " << flag;
  }
}

TEST_F(EngineParameters, UnknownParameterThrows) {
  for (int p : {0, 100, 108, 999, k::ModuleProcessed, k::Call, k::ModuleID}) {
    EXPECT_THROW(engine.setParameter(p, 1), EngineError) << p;
    EXPECT_THROW(engine.getParameter(p), EngineError) << p;
  }
}

TEST_F(EngineParameters, InsertModuleRejectsOtherValuesAndKeepsItsSetting) {
  engine.setParameter(k::InsertModule, k::KeepInPlace);
  for (double v : {0.0, 1.0, 119.0, 122.0, std::nan("")})
    EXPECT_THROW(engine.setParameter(k::InsertModule, v), EngineError) << v;
  EXPECT_EQ(engine.getParameter(k::InsertModule), k::KeepInPlace);
}

TEST_F(EngineParameters, NumSimulationStepsRejectsNegativeAndNaN) {
  engine.setParameter(k::NumSimulationSteps, 7);
  EXPECT_THROW(engine.setParameter(k::NumSimulationSteps, -1), EngineError);
  EXPECT_THROW(engine.setParameter(k::NumSimulationSteps, std::nan("")), EngineError);
  EXPECT_EQ(engine.getParameter(k::NumSimulationSteps), 7);
}

TEST_F(EngineParameters, ModuleParametersRoundTrip) {
  ModuleId m = add("m");
  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleApplyFrame), 1);  // follows the engine …
  engine.setParameter(k::ApplyFrame, 0);
  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleApplyFrame), 0);
  engine.setModuleParameter(m, k::ModuleApplyFrame, 1);  // … until set
  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleApplyFrame), 1);
  engine.setModuleParameter(m, k::ModuleApplyFrame, 0);
  engine.setParameter(k::ApplyFrame, 1);
  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleApplyFrame), 0);

  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleSaveRenderCalls), 1);
  engine.setModuleParameter(m, k::ModuleSaveRenderCalls, 0);
  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleSaveRenderCalls), 0);
  engine.setModuleParameter(m, k::ModuleSaveRenderCalls, 1);
  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleSaveRenderCalls), 1);

  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleDontUndo), 0);
  engine.setModuleParameter(m, k::ModuleDontUndo, 1);
  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleDontUndo), 1);

  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleProcessed), 0);
  engine.setModuleParameter(m, k::ModuleProcessed, 1);
  EXPECT_EQ(engine.getModuleParameter(m, k::ModuleProcessed), 1);

  EXPECT_TRUE(engine.getModuleCall(m, k::Produce));
  EXPECT_TRUE(engine.getModuleCall(m, k::Render));
  engine.setModuleCall(m, k::Render, false);
  EXPECT_FALSE(engine.getModuleCall(m, k::Render));
}

TEST_F(EngineParameters, UnknownModuleParameterOrModuleThrows) {
  ModuleId m = add("m");
  for (int p : {0, k::Call, k::ApplyFrame, k::Produce, 999}) {
    EXPECT_THROW(engine.setModuleParameter(m, p, 1), EngineError) << p;
    EXPECT_THROW(engine.getModuleParameter(m, p), EngineError) << p;
  }
  EXPECT_THROW(engine.setModuleParameter(m + 1, k::ModuleApplyFrame, 1), EngineError);
  EXPECT_THROW(engine.getModuleParameter(m + 1, k::ModuleApplyFrame), EngineError);
  EXPECT_THROW(engine.moduleProcessed(m + 1), EngineError);
}

// --- The PRNG ---

// Six steps of a model whose modules branch once or twice as engine.prng() says; returns the list.
Labels randomGrowth(uint32_t seed) {
  Engine engine;
  Log log;
  engine.prng().reseed(seed);
  std::function<CallResult(Engine&, ProbeModule&)> grow = [&](Engine& e, ProbeModule&) {
    uint32_t n = 1 + e.prng().below(2);
    for (uint32_t i = 0; i < n; ++i) spawn(e, log, std::to_string(e.prng().below(1000)), {.produce = grow});
    return kDont;
  };
  spawn(engine, log, "seed", {.produce = grow});
  CommandList frame;
  Recorder target(frame);
  for (int i = 0; i < 6; ++i) engine.step(target);
  Labels names;
  for (ModuleId id : engine.moduleIds()) names.push_back(engine.module(id).name());
  return names;
}

TEST(EnginePrng, IsDeterministicForASeed) {
  Engine a, b;
  a.prng().reseed(42);
  b.prng().reseed(42);
  bool differsFromSeed43 = false;
  Engine c;
  c.prng().reseed(43);
  for (int i = 0; i < 100; ++i) {
    double v = a.prng().nextDouble();
    EXPECT_EQ(b.prng().nextDouble(), v);
    differsFromSeed43 |= c.prng().nextDouble() != v;
  }
  EXPECT_TRUE(differsFromSeed43);
}

TEST(EnginePrng, StartsFromSeedOne) {
  Engine engine;
  Prng one(1);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(engine.prng().nextUint32(), one.nextUint32());
}

TEST(EnginePrng, AModelDrawingFromItGrowsTheSameForTheSameSeed) {
  Labels first = randomGrowth(7);
  EXPECT_GT(first.size(), 1u);
  EXPECT_EQ(randomGrowth(7), first);
  EXPECT_NE(randomGrowth(8), first);
}

}  // namespace
}  // namespace deco::test
