// The document (src/engine/engine.h, "The document"; paper Section 7.3): under
// kIncrementalRender a removed module's drawing stays in every later render pass, also when it
// removed itself in the render that drew it, in its symmetry's copies too; undo (detachModules)
// takes such drawings away and redo brings them back; clearDrawings empties the document; with
// kIncrementalRender off modules redraw each pass and a removed one's drawing goes with it.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/constants.h"
#include "engine/engine.h"
#include "engine_test_support.h"
#include "render/scene.h"

namespace deco::test {
namespace {

class EngineDocument : public EngineFixture {
 protected:
  // A module that draws a point at (x, 0), then removes itself, in the same render.
  ModuleId addParticle(double x) {
    auto id = std::make_shared<ModuleId>(0);
    *id = add("particle", {.draw = [this, x, id](RenderAPI& api) {
                             api.point({x, 0, 0});
                             engine.removeModule(*id);
                             return kDont;
                           },
                           .hasProduce = false});
    return *id;
  }
  static Behaviour drawsPoint(double x) {
    return {.draw = [x](RenderAPI& api) { return api.point({x, 0, 0}), kAgain; }, .hasProduce = false};
  }
  static Log drawn(ModuleId id, double x) {
    return {"begin " + std::to_string(id), "point (" + num(x) + ",0)", "end"};
  }
  static Log both(Log a, const Log& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }
};

TEST_F(EngineDocument, AModuleThatRemovesItselfInItsRenderStaysDrawn) {
  engine.setParameter(k::IncrementalRender, 1);
  ModuleId p = addParticle(1);
  ModuleId q = add("stays", drawsPoint(2));
  step();
  EXPECT_EQ(decode(frame), both(drawn(p, 1), drawn(q, 2)));
  EXPECT_FALSE(engine.contains(p));
  EXPECT_EQ(engine.moduleCount(), 1u);
  step();  // at its place in the list, pass after pass
  EXPECT_EQ(decode(frame), both(drawn(p, 1), drawn(q, 2)));
  step();
  EXPECT_EQ(decode(frame), both(drawn(p, 1), drawn(q, 2)));
}

TEST_F(EngineDocument, AModuleRemovedFromOutsideKeepsItsLastDrawing) {
  engine.setParameter(k::IncrementalRender, 1);
  ModuleId roof = add("roof", drawsPoint(3));
  step();
  engine.removeModule(roof);
  step();
  EXPECT_EQ(decode(frame), drawn(roof, 3));
}

TEST_F(EngineDocument, WithoutIncrementalRenderModulesRedrawAndARemovedOneVanishes) {
  ModuleId p = addParticle(1);
  ModuleId q = add("stays", drawsPoint(2));
  step();
  EXPECT_EQ(decode(frame), both(drawn(p, 1), drawn(q, 2)));
  EXPECT_EQ(renderedInStep(), (Labels{"stays"}));  // redrawn, the removed one is gone
  EXPECT_EQ(decode(frame), drawn(q, 2));
  EXPECT_EQ(probe(q).renderCalls, 2);
}

TEST_F(EngineDocument, UndoTakesARetainedDrawingAwayAndRedoBringsItBack) {
  engine.setParameter(k::IncrementalRender, 1);
  ModuleId q = add("stays", drawsPoint(2));
  ModuleId p = addParticle(1);
  step();
  EXPECT_TRUE(engine.undoable(p));
  DetachedModules undone = engine.detachModules(std::vector<ModuleId>{p});
  EXPECT_EQ(undone.size(), 1u);
  EXPECT_EQ(engine.moduleCount(), 1u);  // only live modules count
  step();
  EXPECT_EQ(decode(frame), drawn(q, 2));
  engine.reattachModules(std::move(undone));
  EXPECT_EQ(engine.moduleCount(), 1u);
  step();
  EXPECT_EQ(decode(frame), both(drawn(q, 2), drawn(p, 1)));
}

TEST_F(EngineDocument, DontUndoCoversRetainedDrawings) {
  engine.setParameter(k::IncrementalRender, 1);
  ModuleId p = addParticle(1);
  engine.setModuleParameter(p, k::ModuleDontUndo, 1);
  step();
  EXPECT_FALSE(engine.undoable(p));
  EXPECT_FALSE(engine.undoable(99));
}

TEST_F(EngineDocument, ClearDrawingsEmptiesTheDocumentUntilModulesRenderAgain) {
  engine.setParameter(k::IncrementalRender, 1);
  addParticle(1);
  ModuleId q = add("stays", drawsPoint(2));
  step();
  engine.clearDrawings();
  step();
  EXPECT_EQ(decode(frame), (Log{"begin " + std::to_string(q), "end"}));
  engine.setModuleCall(q, k::Render, true);
  step();
  EXPECT_EQ(decode(frame), drawn(q, 2));
}

TEST_F(EngineDocument, ClearModulesTakesTheDrawingsToo) {
  engine.setParameter(k::IncrementalRender, 1);
  addParticle(1);
  step();
  engine.clearModules();
  step();
  EXPECT_EQ(decode(frame), Log{});
}

TEST_F(EngineDocument, ARetainedSymmetryMemberKeepsEveryCopy) {
  engine.setParameter(k::IncrementalRender, 1);
  ModuleId s = add("symmetry", {.hasProduce = false, .hasRender = false});
  engine.setSymmetry(s, Symmetry(k::SymmetryRotation, {4}, Frame{}));
  ModuleId p = addParticle(2);
  engine.setModuleSymmetry(p, s);
  for (int pass = 0; pass < 2; ++pass) {
    Scene scene;
    SceneRecorder recorder(scene);
    engine.step(recorder);
    Log text = decode(scene.frame);
    EXPECT_EQ(std::count(text.begin(), text.end(), "drawInstance deco-symmetry-1"), 4) << "pass " << pass;
    ASSERT_EQ(scene.instances.count("deco-symmetry-1"), 1u);
    Log copy = decode(scene.instances.at("deco-symmetry-1"));
    EXPECT_EQ(std::count(copy.begin(), copy.end(), "point (2,0)"), 1) << "pass " << pass;
  }
}

TEST_F(EngineDocument, TheHostsDefaultGivesWayToTheScriptalsValue) {
  engine.setIncrementalRenderDefault(true);
  EXPECT_EQ(engine.getParameter(k::IncrementalRender), 1);
  Engine other;
  other.setParameter(k::IncrementalRender, 0);
  other.setIncrementalRenderDefault(true);
  EXPECT_EQ(other.getParameter(k::IncrementalRender), 0);
}

}  // namespace
}  // namespace deco::test
