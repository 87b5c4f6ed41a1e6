// The engine's environment pass (engine.h): after each produce pass, every module's
// environment(engine, index) in list order — or, under kRandomEnvironment, in an order drawn
// from the engine's seeded Prng — with DontCallAgain ending a module's calls for that
// environment; begin/endEnvironmentPass around them; removal notices; environments' render.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "../env/null_host.h"
#include "core/constants.h"
#include "engine/engine.h"
#include "render/command_list.h"

namespace deco {
namespace {

using Log = std::vector<std::string>;

class Recording : public Environment {
 public:
  Recording(std::string name, test::NullHost& host, Log& log) : Environment(std::move(name), host), log_(log) {}
  Args query(const Args&) override { return {}; }
  void beginEnvironmentPass() override { log_.push_back(objectName() + " begin"); }
  void endEnvironmentPass() override { log_.push_back(objectName() + " end"); }
  void removeModule(ModuleId id) override { log_.push_back(objectName() + " removed " + std::to_string(id)); }
  bool render(RenderAPI& api) override {
    api.point({1, 2, 0});
    return true;
  }

 private:
  Log& log_;
};

// Fails at the end of every environment pass, as an environment whose own work goes wrong.
class FailingAtEnd : public Environment {
 public:
  FailingAtEnd(std::string name, test::NullHost& host) : Environment(std::move(name), host) {}
  Args query(const Args&) override { return {}; }
  void endEnvironmentPass() override { throw EnvironmentError("Failing: no boundary"); }
};

// Logs "<label>@<environment index>"; returns CallAgain `again` times, then DontCallAgain.
class Visitor : public NativeModule {
 public:
  Visitor(std::string label, Log& log, int again = 0, std::function<void(Engine&)> also = {})
      : label_(std::move(label)), log_(log), again_(again), also_(std::move(also)) {}
  bool hasRender() const override { return false; }
  std::string name() const override { return label_; }
  CallResult environment(Engine& engine, size_t index) override {
    log_.push_back(label_ + "@" + std::to_string(index));
    if (also_) also_(engine);
    return again_-- > 0 ? CallResult::CallAgain : CallResult::DontCallAgain;
  }

 private:
  std::string label_;
  Log& log_;
  int again_;
  std::function<void(Engine&)> also_;
};

class EnvironmentPass : public ::testing::Test {
 protected:
  ModuleId add(const std::string& label, int again = 0, std::function<void(Engine&)> also = {}) {
    return engine.addModule(std::make_unique<Visitor>(label, log, again, std::move(also)));
  }
  size_t environment(const std::string& name) {
    return engine.addEnvironment(std::make_unique<Recording>(name, host, log));
  }
  Log step() {
    log.clear();
    CommandList frame;
    Recorder target(frame);
    engine.step(target);
    return log;
  }
  // The order of the modules' calls for environment 0 in one step.
  std::vector<std::string> order() {
    std::vector<std::string> visits;
    for (const auto& line : step())
      if (line.ends_with("@0")) visits.push_back(line.substr(0, line.size() - 2));
    return visits;
  }

  test::NullHost host;
  Engine engine;
  Log log;
};

TEST_F(EnvironmentPass, CallsEachModuleInListOrderBetweenBeginAndEnd) {
  environment("EnvironmentA");
  environment("EnvironmentB");
  add("m1");
  add("m2");
  EXPECT_EQ(step(), (Log{"EnvironmentA begin", "m1@0", "m2@0", "EnvironmentA end", "EnvironmentB begin", "m1@1",
                         "m2@1", "EnvironmentB end"}));
}

TEST_F(EnvironmentPass, DontCallAgainStopsAModuleForThatEnvironmentOnly) {
  environment("EnvironmentA");
  add("once");
  add("twice", 1);
  EXPECT_EQ(order(), (std::vector<std::string>{"once", "twice"}));
  EXPECT_EQ(order(), (std::vector<std::string>{"twice"}));
  EXPECT_EQ(order(), (std::vector<std::string>{}));
  add("late");  // a new module gets its calls
  EXPECT_EQ(order(), (std::vector<std::string>{"late"}));
}

TEST_F(EnvironmentPass, RandomOrderIsDrawnFromTheSeededGenerator) {
  auto orderFor = [](uint32_t seed, bool random) {
    Engine engine;
    test::NullHost host;
    Log log;
    engine.addEnvironment(std::make_unique<Recording>("EnvironmentA", host, log));
    for (int i = 0; i < 12; ++i) engine.addModule(std::make_unique<Visitor>(std::to_string(i), log));
    engine.setParameter(k::RandomEnvironment, random);
    engine.prng().reseed(seed);
    CommandList frame;
    Recorder target(frame);
    engine.step(target);
    return log;
  };
  Log listOrder = orderFor(1, false);
  EXPECT_EQ(orderFor(1, true), orderFor(1, true));
  EXPECT_NE(orderFor(1, true), orderFor(2, true));
  EXPECT_NE(orderFor(1, true), listOrder);
  Log sorted = orderFor(1, true), expected = listOrder;
  std::sort(sorted.begin(), sorted.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(sorted, expected) << "every module once";
}

TEST_F(EnvironmentPass, RemovalTellsEveryEnvironmentAndSkipsTheModule) {
  environment("EnvironmentA");
  environment("EnvironmentB");
  ModuleId second = 0;
  add("first", 0, [&](Engine& e) {
    if (e.contains(second)) e.removeModule(second);
  });
  second = add("second");
  EXPECT_EQ(step(), (Log{"EnvironmentA begin", "first@0", "EnvironmentA removed 2", "EnvironmentB removed 2",
                         "EnvironmentA end", "EnvironmentB begin", "first@1", "EnvironmentB end"}));
  add("third");
  log.clear();
  engine.clearModules();
  EXPECT_EQ(log, (Log{"EnvironmentA removed 1", "EnvironmentB removed 1", "EnvironmentA removed 3",
                      "EnvironmentB removed 3"}));
}

TEST_F(EnvironmentPass, StopPassEndsTheCallsButNotTheEnvironmentsPass) {
  environment("EnvironmentA");
  environment("EnvironmentB");
  add("stopper", 0, [](Engine& e) { e.stopPass(); });
  add("after");
  EXPECT_EQ(step(), (Log{"EnvironmentA begin", "stopper@0", "EnvironmentA end"}));
}

TEST_F(EnvironmentPass, ModulesCreatedInThePassWaitForTheNext) {
  environment("EnvironmentA");
  add("parent", 0, [&](Engine&) { add("child"); });
  EXPECT_EQ(order(), (std::vector<std::string>{"parent"}));
  EXPECT_EQ(order(), (std::vector<std::string>{"child"}));
}

TEST_F(EnvironmentPass, EnvironmentsRenderAfterTheModulesAndNamesAreUnique) {
  environment("EnvironmentA");
  CommandList frame;
  Recorder target(frame);
  engine.step(target);
  ASSERT_EQ(frame.data.size(), 4u);
  EXPECT_EQ(frame.data[0], static_cast<double>(Op::Point));
  EXPECT_THROW(environment("EnvironmentA"), EngineError);
  EXPECT_EQ(engine.findEnvironment("EnvironmentA"), std::optional<size_t>(0));
  EXPECT_EQ(engine.findEnvironment("EnvironmentB"), std::nullopt);
}

TEST_F(EnvironmentPass, EventsGoToEnvironmentsThatTakeThem) {
  struct Listener : Recording {
    using Recording::Recording;
    int events = 0;
    bool sendEvent(const GuiEvent&) override { return ++events > 0; }
  };
  auto a = std::make_unique<Listener>("EnvironmentA", host, log);
  auto b = std::make_unique<Listener>("EnvironmentB", host, log);
  Listener *pa = a.get(), *pb = b.get();
  engine.addEnvironment(std::move(a));
  engine.addEnvironment(std::move(b), nullptr, false);
  EXPECT_TRUE(engine.sendEvent(GuiEvent{}));
  EXPECT_EQ(pa->events, 1);
  EXPECT_EQ(pb->events, 0);
}

TEST_F(EnvironmentPass, AnEnvironmentsOwnErrorIsAnEngineErrorNamingItAndTheCall) {
  engine.addEnvironment(std::make_unique<FailingAtEnd>("EnvironmentFailing", host));
  add("m1");
  try {
    step();
    ADD_FAILURE() << "no error";
  } catch (const EngineError& e) {
    EXPECT_STREQ(e.what(), "EnvironmentFailing (end of the environment pass): Failing: no boundary");
  }
}

}  // namespace
}  // namespace deco
