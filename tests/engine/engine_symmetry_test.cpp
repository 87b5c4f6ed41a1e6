// Symmetry modules in the engine's render pass (engine.h, "Symmetry"): members drawn once and
// repeated as instances under each matrix, nesting, removal in render, children joining their
// parent's symmetry, tilings clipped to the sceneBBox, and the errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "engine/engine.h"
#include "engine_test_support.h"
#include "render/scene.h"

namespace deco::test {
namespace {

// The points a Scene draws, in scene coordinates, with its instances expanded.
class PointCollector : public TextAPI {
 public:
  PointCollector(const Scene& scene, Log& scratch) : TextAPI(scratch), scene_(scene) {}
  std::vector<std::string> points;

  void point(Vector3 p) override { points.push_back(xy(currentFrame().applyToPoint(p))); }
  void beginInstance(const std::string&) override {}
  void drawInstance(const std::string& id) override {
    pushMatrix();
    replay(scene_.instances.at(id), *this);
    popMatrix();
  }

 private:
  const Scene& scene_;
};

class EngineSymmetry : public EngineFixture {
 protected:
  ModuleId addSymmetry(int type, std::vector<double> numbers, const Frame& frame = {}) {
    ModuleId id = add("symmetry", {.hasProduce = false, .hasRender = false});
    engine.setSymmetry(id, Symmetry(type, std::move(numbers), frame));
    return id;
  }
  static Behaviour drawsPoint(double x, double y) {
    return {.draw = [x, y](RenderAPI& api) { return api.point({x, y, 0}), kAgain; }, .hasProduce = false};
  }
  // One step into a Scene; the points it draws, sorted.
  std::vector<std::string> stepPoints() {
    log.clear();
    Scene scene;
    SceneRecorder recorder(scene);
    engine.step(recorder);
    Log scratch;
    PointCollector collect(scene, scratch);
    replay(scene.frame, collect);
    std::sort(collect.points.begin(), collect.points.end());
    return collect.points;
  }
};

TEST_F(EngineSymmetry, MembersAreDrawnOnceAndRepeatedUnderEachMatrix) {
  ModuleId s = addSymmetry(k::SymmetryRotation, {4});
  ModuleId m = add("m", drawsPoint(1, 0));
  engine.setModuleSymmetry(m, s);
  EXPECT_EQ(engine.moduleSymmetry(m), s);
  step();
  std::string id = "deco-symmetry-" + std::to_string(s);
  EXPECT_EQ(decode(frame), (Log{"begin 1", "push", "mult", "beginInstance " + id, "point (1,0)", "endInstance", "pop",
                                "push", "mult", "drawInstance " + id, "pop", "push", "mult", "drawInstance " + id, "pop",
                                "push", "mult", "drawInstance " + id, "pop", "end"}));
  EXPECT_EQ(withPrefix(log, "render "), Labels{"m"});
  EXPECT_EQ(stepPoints(), (Labels{"(-1,0)", "(0,-1)", "(0,1)", "(1,0)"}));
}

TEST_F(EngineSymmetry, MembersRenderBeforeTheRestAndTheSymmetryDrawsInItsPlace) {
  add("before", drawsPoint(5, 5));
  ModuleId s = addSymmetry(k::SymmetryLineReflection, {});
  ModuleId m = add("m", drawsPoint(1, 0));
  add("after", drawsPoint(6, 6));
  engine.setModuleSymmetry(m, s);
  Log calls = step();
  EXPECT_EQ(withPrefix(calls, "render "), (Labels{"m", "before", "after"}));
  Labels modules = withPrefix(decode(frame), "begin ");
  EXPECT_EQ(modules, (Labels{"1", "2", "4"}));
}

// As without a symmetry, the transform one member leaves carries over to the next (paper
// Listing 2's turtle): the members are replayed in list order inside each copy.
TEST_F(EngineSymmetry, MembersStateCarriesOverInsideEachCopy) {
  ModuleId s = addSymmetry(k::SymmetryRotation, {2});
  ModuleId move = add("move", {.draw = [](RenderAPI& api) { return api.multMatrix(Frame::translation({1, 0, 0})), kAgain; },
                               .hasProduce = false});
  ModuleId dot = add("dot", drawsPoint(0, 0.5));
  engine.setModuleSymmetry(move, s);
  engine.setModuleSymmetry(dot, s);
  EXPECT_EQ(stepPoints(), (Labels{"(-1,-0.5)", "(1,0.5)"}));
}

TEST_F(EngineSymmetry, NestedSymmetriesMultiplyTheirCopies) {
  ModuleId outer = addSymmetry(k::SymmetryTranslation, {2, 10});
  ModuleId inner = addSymmetry(k::SymmetryRotation, {3});
  ModuleId m = add("m", drawsPoint(1, 0));
  engine.setModuleSymmetry(inner, outer);
  engine.setModuleSymmetry(m, inner);
  EXPECT_EQ(stepPoints(), (Labels{"(-0.5,-0.866025)", "(-0.5,0.866025)", "(1,0)", "(11,0)",
                                  "(9.5,-0.866025)", "(9.5,0.866025)"}));
  EXPECT_THROW(engine.setModuleSymmetry(outer, inner), EngineError);  // it would contain itself
  EXPECT_THROW(engine.setModuleSymmetry(outer, outer), EngineError);
}

TEST_F(EngineSymmetry, MemberRemovedInItsRenderLosesEveryCopy) {
  ModuleId s = addSymmetry(k::SymmetryRotation, {6});
  ModuleId keep = add("keep", drawsPoint(1, 0));
  ModuleId gone = 0;
  gone = add("gone", {.draw = [this, &gone](RenderAPI& api) {
                        api.point({2, 0, 0});
                        engine.removeModule(gone);
                        return kAgain;
                      },
                      .hasProduce = false});
  engine.setModuleSymmetry(keep, s);
  engine.setModuleSymmetry(gone, s);
  auto points = stepPoints();
  EXPECT_EQ(points.size(), 6u);
  for (const auto& p : points) EXPECT_EQ(p.find("(2,"), std::string::npos) << p;
}

TEST_F(EngineSymmetry, ModulesAddedByAMemberJoinItsSymmetry) {
  ModuleId s = addSymmetry(k::SymmetryPointReflection, {});
  ModuleId child = 0;
  ModuleId parent = add("parent", {.produce =
                                       [this, &child](Engine& e, ProbeModule&) {
                                         child = spawn(e, log, "child", drawsPoint(0, 3));
                                         return kDont;
                                       },
                                   .hasRender = false});
  ModuleId outsider = add("outsider", drawsPoint(7, 7));
  engine.setModuleSymmetry(parent, s);
  EXPECT_EQ(stepPoints(), (Labels{"(0,-3)", "(0,3)", "(7,7)"}));
  EXPECT_EQ(engine.moduleSymmetry(child), s);
  EXPECT_EQ(engine.moduleSymmetry(outsider), 0u);
  engine.setModuleSymmetry(child, 0);
  EXPECT_EQ(stepPoints(), (Labels{"(0,3)", "(7,7)"}));
}

TEST_F(EngineSymmetry, RemovingTheSymmetryDrawsItsMembersPlainly) {
  ModuleId s = addSymmetry(k::SymmetryRotation, {2});
  ModuleId m = add("m", drawsPoint(1, 0));
  engine.setModuleSymmetry(m, s);
  EXPECT_EQ(stepPoints().size(), 2u);
  engine.removeModule(s);
  EXPECT_EQ(stepPoints(), Labels{"(1,0)"});
  EXPECT_EQ(engine.moduleSymmetry(m), 0u);
}

TEST_F(EngineSymmetry, TilingsAreClippedToTheSceneWindow) {
  ModuleId s = addSymmetry(k::SymmetryWallpaperP1, {1});
  ModuleId m = add("m", drawsPoint(0.5, 0.5));
  engine.setModuleSymmetry(m, s);
  try {
    step();
    ADD_FAILURE() << "a tiling without a window must be refused";
  } catch (const EngineError& e) {
    EXPECT_STREQ(e.what(),
                 "kSymmetryWallpaperP1 (module 1) clips its copies to the scene's window: call Engine.setSceneBBox first");
  }
  engine.setSceneBBox({{0, 0, 0}, {3, 2, 0}});
  EXPECT_EQ(stepPoints(), (Labels{"(0.5,0.5)", "(0.5,1.5)", "(1.5,0.5)", "(1.5,1.5)", "(2.5,0.5)", "(2.5,1.5)"}));
  engine.setSymmetry(s, Symmetry(k::SymmetryWallpaperP1, {1e-4}));
  try {
    step();
    ADD_FAILURE() << "a window with 9·10^8 copies must be refused";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("kSymmetryWallpaperP1: the window holds too many copies of the motif"),
              std::string::npos);
    EXPECT_NE(std::string(e.what()).find("(module 1)"), std::string::npos);
  }
}

// The motif a tiling clips by includes the copies of the symmetries inside it: here the point
// and its half-turn image at x = -1, without which the copy at x = 8 would be left out.
TEST_F(EngineSymmetry, ATilingMeasuresTheCopiesInsideIt) {
  ModuleId tiling = addSymmetry(k::SymmetryWallpaperP1, {4});
  ModuleId inner = addSymmetry(k::SymmetryPointReflection, {});
  ModuleId m = add("m", drawsPoint(1, 0.5));
  engine.setModuleSymmetry(inner, tiling);
  engine.setModuleSymmetry(m, inner);
  engine.setSceneBBox({{0, 0, 0}, {8, 1, 0}});
  EXPECT_EQ(stepPoints(), (Labels{"(-1,-0.5)", "(1,0.5)", "(3,-0.5)", "(5,0.5)", "(7,-0.5)", "(9,0.5)"}));
}

TEST_F(EngineSymmetry, OnlySymmetriesTakeMembers) {
  ModuleId plain = add("plain", drawsPoint(0, 0));
  ModuleId m = add("m", drawsPoint(1, 0));
  try {
    engine.setModuleSymmetry(m, plain);
    ADD_FAILURE();
  } catch (const EngineError& e) {
    EXPECT_STREQ(e.what(), "module 1 (plain) is not a symmetry");
  }
  EXPECT_THROW(engine.setModuleSymmetry(m, 99), EngineError);
}

}  // namespace
}  // namespace deco::test
