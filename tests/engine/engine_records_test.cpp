// Tests of the engine's module records (src/engine/engine_internal.h, kept in a ChunkedPool):
// adding and removing modules allocates no record per module, the place of a removed module's
// record serves a later one while ids stay unique, and a module made during a produce pass
// goes into a reused place as well; an environment pass goes down the list without a copy of it.
#define DECO_DEFINE_ALLOCATION_COUNTER
#include "../support/allocation_counter.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "../env/null_host.h"
#include "engine/engine.h"
#include "engine_test_support.h"

namespace deco::test {
namespace {

class EngineRecords : public EngineFixture {
 protected:
  // Modules without produce or render (made before the count starts).
  std::vector<std::unique_ptr<Module>> quietModules(size_t n) {
    std::vector<std::unique_ptr<Module>> modules;
    for (size_t i = 0; i < n; ++i)
      modules.push_back(std::make_unique<ProbeModule>("m", log, Behaviour{.hasProduce = false, .hasRender = false}));
    return modules;
  }
  // Adds them all; returns the operator new calls made meanwhile, and their ids in `ids`.
  size_t addAll(std::vector<std::unique_ptr<Module>>& modules, std::vector<ModuleId>& ids) {
    ids.reserve(ids.size() + modules.size());
    size_t before = allocationCount();
    for (auto& m : modules) ids.push_back(engine.addModule(std::move(m)));
    return allocationCount() - before;
  }
};

constexpr size_t kMany = 20000;

TEST_F(EngineRecords, AddingAndRemovingModulesAllocatesNoRecordPerModule) {
  auto modules = quietModules(kMany);
  std::vector<ModuleId> ids;
  // What grows is amortised: the id table and the list double, the pool takes a chunk per 4096.
  EXPECT_LT(addAll(modules, ids), 100u);
  size_t before = allocationCount();
  for (ModuleId id : ids) engine.removeModule(id);
  EXPECT_EQ(allocationCount() - before, 0u);
  engine.producePass();  // the list drops them
  EXPECT_EQ(engine.moduleCount(), 0u);
  auto more = quietModules(kMany);
  std::vector<ModuleId> moreIds;
  EXPECT_LT(addAll(more, moreIds), 60u);  // no chunk now: the removed records' places serve
}

// An environment that does nothing on its own.
class QuietEnvironment : public Environment {
 public:
  explicit QuietEnvironment(NullHost& host) : Environment("quiet", host) {}
  Args query(const Args&) override { return {}; }
};

TEST_F(EngineRecords, AnEnvironmentPassInListOrderCopiesNoList) {
  NullHost host;
  engine.addEnvironment(std::make_unique<QuietEnvironment>(host));
  auto modules = quietModules(kMany);
  std::vector<ModuleId> ids;
  addAll(modules, ids);
  engine.producePass();  // each module's environment call: DontCallAgain (the default)
  size_t before = allocationCount();
  engine.producePass();  // the pass goes down the list and calls nobody
  EXPECT_EQ(allocationCount() - before, 0u);
}

TEST_F(EngineRecords, AReusedRecordGetsANewIdAndTheOldIdStaysGone) {
  ModuleId a = add("a"), b = add("b"), c = add("c");
  engine.removeModule(b);
  engine.removeModule(a);
  step();  // the records of a and b are free now
  ModuleId d = add("d"), e = add("e");
  EXPECT_EQ(d, c + 1);
  EXPECT_EQ(e, c + 2);
  EXPECT_FALSE(engine.contains(a));
  EXPECT_FALSE(engine.contains(b));
  EXPECT_THROW(engine.module(b), EngineError);
  EXPECT_THROW(engine.setModuleParameter(a, k::ModuleDontUndo, 1), EngineError);
  engine.removeModule(a);  // removed already: harmless, and d and e stay
  EXPECT_EQ(listNames(), (Labels{"c", "d", "e"}));
  EXPECT_EQ(probe(d).name(), "d");
  EXPECT_EQ(probe(e).name(), "e");
  EXPECT_EQ(engine.idEnd(), e + 1);
}

TEST_F(EngineRecords, ModulesMadeInAPassTakeFreedRecordsAndJoinTheEnd) {
  ModuleId a = add("a", {.produceResult = kDont});
  ModuleId b = add("b", {.produceResult = kDont});
  engine.removeModule(a);
  step();
  ModuleId made = 0;
  add("maker", {.produce = [&](Engine& e, ProbeModule&) {
                  made = spawn(e, log, "child", {.produceResult = kDont});
                  e.removeModule(b);
                  return kDont;
                }});
  EXPECT_EQ(producedInStep(), (Labels{"maker"}));
  EXPECT_EQ(listNames(), (Labels{"maker", "child"}));
  EXPECT_EQ(made, engine.idEnd() - 1);
  EXPECT_EQ(producedInStep(), (Labels{"child"}));
}

}  // namespace
}  // namespace deco::test
