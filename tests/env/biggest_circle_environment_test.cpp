#include "env/biggest_circle_environment.h"

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "core/constants.h"

namespace deco {
namespace {

// The engine side, faked: records calls and answers them with `answer`.
struct FakeHost : EnvironmentHost {
  struct Call {
    std::string method;
    Args args;
  };
  std::vector<Call> calls;
  std::function<Variant(const Args&)> answer = [](const Args&) { return Variant{}; };
  std::optional<std::pair<Vector3, Vector3>> bounds = std::pair{Vector3{0, 0, 0}, Vector3{100, 100, 0}};
  std::set<ModuleId> modules;

  Variant call(const Callback& callback, const Args& args) override {
    calls.push_back({callback.method, args});
    return answer(args);
  }
  void removeModule(ModuleId id) override { modules.erase(id); }
  bool containsModule(ModuleId id) const override { return modules.count(id) > 0; }
  double random() override { return 0.5; }
  std::optional<std::pair<Vector3, Vector3>> sceneBounds() const override { return bounds; }
  void log(LogLevel, const std::string&) override {}
  std::string resolve(const std::string& name) const override { return name; }
};

struct BiggestCircleEnvironmentTest : ::testing::Test {
  FakeHost host;
  BiggestCircleEnvironment env{"EnvironmentBiggestCircle", host};

  void registerCreate() { env.delayedQuery({k::BigCircleSetCreateMethod}, Callback{ObjectRef{7, {}}, "create", {}}); }
  void findCircle() {
    env.beginEnvironmentPass();
    env.send({k::BigCircleFindCircle});
    env.endEnvironmentPass();
  }
  void disc(ModuleId id, Vector2 c, double r) {
    host.modules.insert(id);
    env.beginModule(id);
    env.circle({c.x, c.y, 0}, r);
    env.endModule();
  }
  double answerNumber(const Args& answer, const std::string& name) {
    for (size_t i = 0; i + 1 < answer.size(); i += 2)
      if (*answer[i].get<std::string>() == name) {
        if (const bool* b = answer[i + 1].get<bool>()) return *b;
        return *answer[i + 1].get<double>();
      }
    ADD_FAILURE() << "no " << name;
    return 0;
  }
};

TEST_F(BiggestCircleEnvironmentTest, TheFirstCircleGoesToCreateWithNoModule) {
  registerCreate();
  findCircle();
  ASSERT_EQ(host.calls.size(), 1u);
  const auto& call = host.calls[0];
  EXPECT_EQ(call.method, "create");
  ASSERT_EQ(call.args.size(), 3u);
  EXPECT_TRUE(call.args[0].isNull());
  EXPECT_NEAR(call.args[1].get<VectorValue>()->v.x, 50, 1e-6);
  EXPECT_NEAR(call.args[1].get<VectorValue>()->v.y, 50, 1e-6);
  EXPECT_NEAR(*call.args[2].get<double>(), 50, 1e-6);
}

TEST_F(BiggestCircleEnvironmentTest, TheSearchWaitsForTheEndOfThePass) {
  registerCreate();
  env.beginEnvironmentPass();
  env.send({k::BigCircleFindCircle});
  env.send({k::BigCircleFindCircle});
  EXPECT_TRUE(host.calls.empty());
  disc(1, {50, 50}, 10);  // arrives later in the same pass, and counts
  env.endEnvironmentPass();
  ASSERT_EQ(host.calls.size(), 2u);  // module 1 declined (null), then the null module
  EXPECT_EQ(*host.calls[0].args[0].get<ModuleRef>(), ModuleRef{1});
  EXPECT_LT(*host.calls[0].args[2].get<double>(), 40);
  env.endEnvironmentPass();  // no new request: nothing
  EXPECT_EQ(host.calls.size(), 2u);
}

TEST_F(BiggestCircleEnvironmentTest, NearModulesAreAskedNearestFirstUntilOneAccepts) {
  registerCreate();
  // A small box whose largest circle touches both discs.
  env.query({k::BigCircleSetBoundary, VectorValue{{0, 0, 0, 0}, 3}, VectorValue{{100, 40, 0, 0}, 3}});
  disc(5, {20, 20}, 12);
  disc(3, {80, 20}, 12);
  host.answer = [](const Args& args) {
    const ModuleRef* m = args[0].get<ModuleRef>();
    return m && m->id == 3 ? Variant{ModuleRef{42}} : Variant{};
  };
  findCircle();
  ASSERT_GE(host.calls.size(), 1u);
  std::vector<ModuleId> asked;
  for (const auto& c : host.calls) asked.push_back(c.args[0].get<ModuleRef>()->id);
  EXPECT_EQ(asked.back(), 3u);
  Args answer = env.query({k::BigCircleGetCircle});
  EXPECT_EQ(answerNumber(answer, "count"), 1);
  EXPECT_EQ(answerNumber(answer, "found"), 1);
}

TEST_F(BiggestCircleEnvironmentTest, ADeclinedCircleIsFilledSoTheNextSearchMovesOn) {
  registerCreate();
  findCircle();
  findCircle();
  ASSERT_EQ(host.calls.size(), 2u);
  double first = *host.calls[0].args[2].get<double>(), second = *host.calls[1].args[2].get<double>();
  EXPECT_NEAR(first, 50, 1e-6);
  EXPECT_LT(second, first);
  EXPECT_EQ(answerNumber(env.query({k::BigCircleGetCircle}), "count"), 0);
}

TEST_F(BiggestCircleEnvironmentTest, StopsBelowTheThreshold) {
  registerCreate();
  env.query({k::BigCircleSetMinRadius, 60});
  findCircle();
  EXPECT_TRUE(host.calls.empty());
  EXPECT_EQ(answerNumber(env.query({k::BigCircleGetCircle}), "done"), 1);
  EXPECT_TRUE(env.setParamValue("minRadius", 10.0));
  findCircle();
  EXPECT_EQ(host.calls.size(), 1u);
}

TEST_F(BiggestCircleEnvironmentTest, RemovedModulesFreeTheirSpace) {
  disc(1, {50, 50}, 20);
  double blocked = env.findCircle()->radius;
  EXPECT_LT(blocked, 40);
  env.removeModule(1);
  EXPECT_NEAR(env.findCircle()->radius, 50, 1e-6);
}

TEST_F(BiggestCircleEnvironmentTest, GeometryArrivesInSceneCoordinates) {
  env.beginModule(1);
  env.pushMatrix();
  env.multMatrix(Frame::translation({50, 50, 0}));
  env.line({-50, 0, 0}, {50, 0, 0});  // y = 50 across the box
  env.popMatrix();
  env.endModule();
  EXPECT_NEAR(env.findCircle()->radius, 25, 1e-6);
}

TEST_F(BiggestCircleEnvironmentTest, CentresInsideFilledShapesAreNotCandidates) {
  disc(1, {50, 50}, 45);  // a big filled disc: the space inside it is not free
  auto c = env.findCircle();
  ASSERT_TRUE(c);
  EXPECT_GT((c->center - Vector2{50, 50}).length(), 45);
}

// The ornament loop of Listing 3, with C++ standing in for the scriptal: each circle gets a
// disc 0.9 times its size, rendered into the environment as a new module. Discs never overlap
// and the radii never grow.
TEST_F(BiggestCircleEnvironmentTest, FillingCirclesGivesDisjointShrinkingDiscs) {
  registerCreate();
  struct Placed {
    Vector2 c;
    double r;
  };
  std::vector<Placed> placed;
  ModuleId next = 100;
  host.answer = [&](const Args& args) {
    Vector3 c = args[1].get<VectorValue>()->xyz();
    double r = 0.9 * *args[2].get<double>();
    placed.push_back({c.xy(), r});
    disc(++next, c.xy(), r);
    return Variant{ModuleRef{next}};
  };
  env.query({k::BigCircleSetMinRadius, 2});
  for (int step = 0; step < 400 && answerNumber(env.query({k::BigCircleGetCircle}), "done") == 0; ++step)
    findCircle();
  ASSERT_GT(placed.size(), 20u);
  for (size_t i = 1; i < placed.size(); ++i) EXPECT_LE(placed[i].r - placed[i - 1].r, 1e-6) << i;  // ties, to the grid's precision
  for (size_t i = 0; i < placed.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      EXPECT_GE((placed[i].c - placed[j].c).length(), placed[i].r + placed[j].r - 1e-6) << i << " " << j;
}

TEST_F(BiggestCircleEnvironmentTest, BadInputGetsAMessage) {
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const EnvironmentError& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message([&] { findCircle(); }),
            "BiggestCircle: kBigCircleFindCircle before a create method was registered with "
            "delayedQuery(kBigCircleSetCreateMethod, object, \"create\")");
  EXPECT_EQ(message([&] { env.query({999}); }),
            "BiggestCircle.query: unknown query 999 (expected kBigCircleFindCircle, kBigCircleGetCircle, "
            "kBigCircleSetMinRadius or kBigCircleSetBoundary)");
  EXPECT_EQ(message([&] { env.query({"find"}); }), "BiggestCircle.query: argument 1 must be a number");
  EXPECT_EQ(message([&] { env.query({k::BigCircleSetMinRadius, -1}); }),
            "BiggestCircle: minRadius must be a number ≥ 0");
  EXPECT_EQ(message([&] { env.setParamValue("tolerance", 0.0); }), "BiggestCircle: tolerance must be a number > 0");
  EXPECT_EQ(message([&] { env.line({NAN, 0, 0}, {1, 1, 0}); }),
            "BiggestCircle: a primitive has a non-finite coordinate");
  EXPECT_EQ(message([&] { env.delayedQuery({k::BigCircleFindCircle}, Callback{ObjectRef{1, {}}, "create", {}}); }),
            "BiggestCircle.delayedQuery: the only delayed query is kBigCircleSetCreateMethod");
  host.bounds.reset();
  EXPECT_EQ(message([&] { env.findCircle(); }),
            "BiggestCircle: no boundary: call Engine.setSceneBBox or query(kBigCircleSetBoundary, min, max)");
}

}  // namespace
}  // namespace deco
