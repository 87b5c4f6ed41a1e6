// Tests of the engine's ModuleBatcher protocol (src/engine/module.h, engine.h): modules that
// share a batcher are produced and rendered through it in runs, and that must be
// indistinguishable from calling them one by one — same call order, same list, same frames,
// same moduleProcessed answers — including when a module changes the pending work (removes
// another, stops the pass) and the batch ends early, and when a call throws.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/constants.h"
#include "engine/engine.h"
#include "engine_test_support.h"

namespace deco::test {
namespace {

// Calls the modules of a run in a loop, as the script runtime's JS side does, ending the run
// after a module that asked for it (as engine.js does on removeModule of another, stopPass…).
class LoopBatcher : public ModuleBatcher {
 public:
  void requestBreak() { break_ = true; }
  int produceRuns = 0, renderRuns = 0;

  void produceBatch(Engine& engine, std::span<Module* const> modules, std::span<CallResult> results,
                    size_t& called) override {
    ++produceRuns;
    break_ = false;
    for (size_t k = 0; k < modules.size(); ++k) {
      engine.enterBatchItem(k);
      results[k] = modules[k]->produce(engine);
      called = k + 1;
      if (std::exchange(break_, false)) return;
    }
  }
  void renderBatch(std::span<Module* const> modules, std::span<const RenderCall> calls, RenderBatchSink& sink,
                   std::span<CallResult> results, size_t& called) override {
    ++renderRuns;
    break_ = false;
    for (size_t k = 0; k < modules.size(); ++k) {
      results[k] = modules[k]->render(sink.beginItem(k), calls[k]);
      sink.endItem(k, results[k]);
      called = k + 1;
      if (std::exchange(break_, false)) return;
    }
  }

 private:
  bool break_ = false;
};

class BatchedProbe : public ProbeModule {
 public:
  BatchedProbe(std::string label, Log& log, Behaviour b, LoopBatcher* batcher)
      : ProbeModule(std::move(label), log, std::move(b)), batcher_(batcher) {}
  ModuleBatcher* batcher() override { return batcher_; }

 private:
  LoopBatcher* batcher_;
};

// Runs each scenario twice, with plain probes and with batched ones, for comparison.
class EngineBatch : public EngineFixture, public ::testing::WithParamInterface<bool> {
 protected:
  bool batched() const { return GetParam(); }
  ModuleId addProbe(const std::string& label, Behaviour b = {}) { return spawnProbe(engine, label, std::move(b)); }
  ModuleId spawnProbe(Engine& e, const std::string& label, Behaviour b = {}) {
    std::unique_ptr<ProbeModule> m;
    if (batched())
      m = std::make_unique<BatchedProbe>(label, log, std::move(b), &batcher);
    else
      m = std::make_unique<ProbeModule>(label, log, std::move(b));
    ProbeModule* raw = m.get();
    raw->id = e.addModule(std::move(m));
    return raw->id;
  }

  // Paper Listing 2's A, spawning batched or plain symbols like itself.
  Behaviour symbolA() {
    return {.produce =
                [this](Engine& e, ProbeModule& self) {
                  for (std::string s : {"[", "-", "F", "A", "]", "+", "F", "A"})
                    spawnProbe(e, s, s == "A" ? symbolA() : listingTwoSymbol(s));
                  e.removeModule(self.id);
                  return kDont;
                },
            .hasRender = false};
  }

  LoopBatcher batcher;
};

TEST_P(EngineBatch, ListingTwoGrowsTheSameListAndDrawsTheSameFrames) {
  engine.setParameter(k::InsertModule, k::KeepInPlace);
  addProbe("F", listingTwoSymbol("F"));
  addProbe("A", symbolA());
  step();
  step();
  step();
  EXPECT_EQ(joined(listNames()), "F [ - F [ - F [ - F A ] + F A ] + F [ - F A ] + F A ] + F [ - F [ - F A ] + F A ] "
                                 "+ F [ - F A ] + F A");
  Log lines;
  for (const auto& call : decode(frame))
    if (call.rfind("line", 0) == 0) lines.push_back(call);
  EXPECT_EQ(lines.size(), 15u);
  // The frame of the plain run, pinned by the tests of the render pass: the first segments.
  EXPECT_EQ(lines[0], "line (0,0)-(0,1)");
  if (batched()) {
    EXPECT_GT(batcher.produceRuns, 0);
    EXPECT_GT(batcher.renderRuns, 0);
  }
}

TEST_P(EngineBatch, ModuleProcessedTellsModulesBeforeFromModulesAfter) {
  ModuleId a = 0, c = 0;
  std::vector<bool> answers;
  a = addProbe("a", {.produce = [&](Engine& e, ProbeModule&) {
                 answers.push_back(e.moduleProcessed(c));
                 return kAgain;
               }});
  addProbe("b");
  c = addProbe("c", {.produce = [&](Engine& e, ProbeModule&) {
                 answers.push_back(e.moduleProcessed(a));
                 return kAgain;
               }});
  step();
  EXPECT_EQ(answers, (std::vector<bool>{false, true}));
}

TEST_P(EngineBatch, ModuleRemovedByAnEarlierOneIsNotProduced) {
  ModuleId c = 0;
  addProbe("a", {.produce = [&](Engine& e, ProbeModule&) {
             e.removeModule(c);
             batcher.requestBreak();
             return kAgain;
           }});
  addProbe("b");
  c = addProbe("c");
  addProbe("d");
  EXPECT_EQ(producedInStep(), (Labels{"a", "b", "d"}));
  EXPECT_EQ(joined(listNames()), "a b d");
}

TEST_P(EngineBatch, StopPassEndsTheBatchToo) {
  addProbe("a");
  addProbe("b", {.produce = [&](Engine& e, ProbeModule&) {
             e.stopPass();
             batcher.requestBreak();
             return kAgain;
           }});
  addProbe("c");
  EXPECT_EQ(producedInStep(), (Labels{"a", "b"}));
  EXPECT_EQ(producedInStep(), (Labels{"a", "b"}));
}

TEST_P(EngineBatch, ResultsOfTheModulesBeforeAThrowAreKept) {
  bool throwing = true;
  addProbe("once", {.produceResult = kDont});
  addProbe("thrower", {.produce = [&](Engine&, ProbeModule&) -> CallResult {
             if (throwing) throw std::runtime_error("boom");
             return kAgain;
           }});
  addProbe("after");
  EXPECT_THROW(step(), std::runtime_error);
  throwing = false;
  EXPECT_EQ(producedInStep(), (Labels{"thrower", "after"}));  // "once" said kDontCallAgain
}

TEST_P(EngineBatch, AModuleReplayingItsCallsStaysInItsPlaceBetweenCalledOnes) {
  addProbe("first", {.draw = [](RenderAPI& api) { return api.point({1, 0, 0}), kAgain; }, .hasProduce = false});
  addProbe("still", {.draw = [](RenderAPI& api) { return api.point({2, 0, 0}), kDont; }, .hasProduce = false});
  addProbe("last", {.draw = [](RenderAPI& api) { return api.point({3, 0, 0}), kAgain; }, .hasProduce = false});
  step();
  CommandList first = frame;
  EXPECT_EQ(renderedInStep(), (Labels{"first", "last"}));
  EXPECT_EQ(decode(frame), decode(first));
}

INSTANTIATE_TEST_SUITE_P(OneByOneAndBatched, EngineBatch, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Batched" : "OneByOne"; });

}  // namespace
}  // namespace deco::test
