// DisplayList: entries, their kRenderOrder draw order (OnBottom, OnTop, Below / Above a kRenderID
// group), runs carrying kGeometryID and the handle flags, and what draw() replays: handles left
// out unless asked, moved entries starting from their own transform and style — and the SVG,
// PNG, PDF and OBJ targets drawing through it.
#include "render/display_list.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/cairo_target.h"
#include "render/obj_target.h"
#include "core/constants.h"
#include "render/state_tracking_api.h"
#include "render/svg_target.h"

namespace deco {
namespace {

std::vector<uint32_t> orderedIds(const DisplayList& list) {
  std::vector<uint32_t> ids;
  for (size_t i : list.drawOrder()) ids.push_back(list.entries()[i].id);
  return ids;
}

// Records the x of every point it is given, and the transform at each.
struct PointLog : StateTrackingAPI {
  std::vector<double> xs;
  void point(Vector3 p) override { xs.push_back(currentFrame().applyToPoint(p).x); }
};

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(DisplayList, EntriesAreTheModulesAndTheCallsAroundThem) {
  Scene scene;
  SceneRecorder r(scene);
  r.point({0, 0, 0});
  r.beginModule(1);
  r.point({1, 0, 0});
  r.setParameter(k::ModuleID, 77);
  r.point({2, 0, 0});
  r.endModule();
  r.point({3, 0, 0});
  DisplayList list(scene);
  std::vector<uint32_t> ids;
  for (const DisplayEntry& e : list.entries()) ids.push_back(e.id);
  EXPECT_EQ(ids, (std::vector<uint32_t>{kTopLevelId, 1, 77, kAfterModulesId}));
  EXPECT_TRUE(list.inFrameOrder());
  EXPECT_EQ(list.entries().back().end, scene.frame.data.size());
  for (size_t i = 1; i < list.entries().size(); ++i) EXPECT_EQ(list.entries()[i].begin, list.entries()[i - 1].end);
}

TEST(DisplayList, RenderOrderOnTopOnBottomBelowAndAbove) {
  Scene scene;
  SceneRecorder r(scene);
  for (uint32_t id = 1; id <= 6; ++id) {
    r.beginModule(id);
    if (id == 1) r.setParameter(k::RenderOrder, k::RenderOnTop);
    if (id == 2) r.setParameter(k::RenderID, 40);
    if (id == 3) r.setParameter(k::RenderOrder, k::RenderOnBottom);
    if (id == 4) r.setParameter(k::RenderID, 40);
    if (id == 5) r.setParameter(k::RenderBelow, 40);  // RenderAPI.setParameter(kRenderOrder, kRenderBelow, 40)
    if (id == 6) r.setParameter(k::RenderAbove, 99);  // no group 99: stays where it is
    r.point({double(id), 0, 0});
    r.endModule();
  }
  DisplayList list(scene);
  EXPECT_EQ(orderedIds(list), (std::vector<uint32_t>{3, 5, 2, 4, 6, 1}));
  EXPECT_FALSE(list.inFrameOrder());
  EXPECT_EQ(list.entries()[4].placement, DrawPlacement::Below);
  EXPECT_EQ(list.entries()[4].relativeTo, 40u);

  // kRenderAbove a group goes just above its last entry.
  Scene above;
  SceneRecorder a(above);
  for (uint32_t id = 1; id <= 4; ++id) {
    a.beginModule(id);
    if (id == 1) a.setParameter(k::RenderAbove, 7);
    if (id == 2 || id == 3) a.setParameter(k::RenderID, 7);
    a.point({double(id), 0, 0});
    a.endModule();
  }
  EXPECT_EQ(orderedIds(DisplayList(above)), (std::vector<uint32_t>{2, 3, 1, 4}));
}

TEST(DisplayList, AMovedEntryStartsFromItsOwnTransformAndStyle) {
  Scene scene;
  SceneRecorder r(scene);
  r.translate({10, 0, 0});
  r.beginModule(1);
  r.setParameter(k::RenderOrder, k::RenderOnTop);
  r.point({1, 0, 0});  // at x 11
  r.endModule();
  r.translate({100, 0, 0});
  r.beginModule(2);
  r.point({2, 0, 0});  // at x 112
  r.endModule();
  DisplayList list(scene);
  PointLog log;
  list.draw(log, {});
  EXPECT_EQ(log.xs, (std::vector<double>{112, 11}));
}

// A module drawing an inactive line, two handle discs with geometry ids, then plain artwork.
Scene handleScene() {
  Scene scene;
  scene.sceneBBox = SceneBBox{{0, 0, 0}, {10, 10, 0}};
  SceneRecorder r(scene);
  r.beginModule(1);
  r.setParameter(k::DecoHandleFlag, 1);
  r.setParameter(k::DecoInactiveHandle, 1);
  r.line({1, 1, 0}, {5, 5, 0});
  r.setParameter(k::DecoInactiveHandle, 0);
  r.setParameter(k::GeometryID, 1);
  r.circle({1, 1, 0}, 0.5);
  r.setParameter(k::GeometryID, 2);
  r.circle({5, 5, 0}, 0.3);
  r.setParameter(k::GeometryID, 0);
  r.setParameter(k::DecoHandleFlag, 0);
  r.color(ColorKind::Stroke, {1, 0, 0, 1});
  r.polygon(std::vector<Vector3>{{7, 7, 0}, {9, 7, 0}, {8, 9, 0}});
  r.endModule();
  return scene;
}

TEST(DisplayList, RunsCarryTheGeometryIdAndHandleFlags) {
  Scene scene = handleScene();
  DisplayList list(scene);
  ASSERT_EQ(list.entries().size(), 1u);
  EXPECT_TRUE(list.hasHandles());
  EXPECT_EQ(list.entries()[0].flags, kHandleFlag | kInactiveHandleFlag);
  std::vector<std::tuple<int, uint32_t, bool>> drawing;
  for (const DisplayRun& run : list.runsOf(list.entries()[0]))
    if (run.draws) drawing.emplace_back(run.geometryId, run.flags, run.pickable());
  EXPECT_EQ(drawing, (std::vector<std::tuple<int, uint32_t, bool>>{
                         {0, kHandleFlag | kInactiveHandleFlag, false}, {1, kHandleFlag, true}, {2, kHandleFlag, true},
                         {0, 0u, false}}));
}

TEST(DisplayList, TargetsLeaveHandlesOutUnlessAsked) {
  Scene scene = handleScene();
  const OutputOptions plain{.width = 100, .height = 100};
  OutputOptions withHandles = plain;
  withHandles.handles = true;
  std::string svg = renderSvg(scene, plain), all = renderSvg(scene, withHandles);
  EXPECT_EQ(count(svg, "<circle"), 0u);
  EXPECT_EQ(count(svg, "<path"), 1u);  // the artwork's triangle
  EXPECT_EQ(count(all, "<circle"), 2u);
  EXPECT_EQ(count(all, "<path"), 2u);
  // What is left out keeps the transform and style going: the triangle is red either way.
  EXPECT_NE(svg.find("stroke=\"#ff0000\""), std::string::npos);
  EXPECT_NE(renderPng(scene, plain), renderPng(scene, withHandles));
  EXPECT_NE(renderPdf(scene, plain), renderPdf(scene, withHandles));

  // OBJ: a handle polygon is left out too.
  Scene mesh;
  SceneRecorder r(mesh);
  r.setParameter(k::DecoHandleFlag, 1);
  r.polygon(std::vector<Vector3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  r.setParameter(k::DecoHandleFlag, 0);
  r.polygon(std::vector<Vector3>{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
  EXPECT_EQ(count(renderObj(mesh, {}), "\nf "), 1u);
  EXPECT_EQ(count(renderObj(mesh, {.handles = true}), "\nf "), 2u);
}

TEST(DisplayList, TheViewFitsWhatIsDrawn) {
  Scene scene;
  SceneRecorder r(scene);
  r.line({0, 0, 0}, {1, 1, 0});
  r.beginModule(1);
  r.setParameter(k::DecoHandleFlag, 1);
  r.point({100, 100, 0});
  r.endModule();
  Bounds2 shown = geometryBounds(DisplayList(scene), {});
  EXPECT_EQ(shown.max.x, 1);
  EXPECT_EQ(geometryBounds(DisplayList(scene), {.handles = true}).max.x, 100);
}

TEST(DisplayList, SvgFollowsTheRenderOrder) {
  Scene scene;
  scene.sceneBBox = SceneBBox{{0, 0, 0}, {10, 10, 0}};
  SceneRecorder r(scene);
  r.beginModule(1);
  r.setParameter(k::RenderOrder, k::RenderOnTop);
  r.point({1, 1, 0});
  r.endModule();
  r.beginModule(2);
  r.point({2, 2, 0});
  r.endModule();
  std::string svg = renderSvg(scene, {.width = 100, .height = 100});
  EXPECT_LT(svg.find("module-2"), svg.find("module-1"));
}

}  // namespace
}  // namespace deco
