// The studio's scene flattening and per-module diffs (src/studio/scene_flattener.h,
// scene_diff.h): the binary update decoded back and checked against the protocol.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/constants.h"
#include "image/image.h"
#include "render/image_library.h"
#include "render/scene.h"
#include "studio/scene_diff.h"
#include "studio/scene_flattener.h"
#include "../support/test_folder.h"
#include "host/session.h"

namespace deco {
namespace {

// A scene update, decoded as docs/studio-protocol.md describes it.
struct Update {
  uint32_t frame = 0, flags = 0, yDown = 0;
  float box[4]{};
  float zRange[2]{NAN, NAN};  // with kSceneUpdate3D
  std::vector<uint32_t> removed, order;
  struct Module {
    uint32_t id, renderId, flags;
    std::vector<float> ops;
  };
  std::vector<Module> changed;
  std::vector<uint32_t> changedIds() const {
    std::vector<uint32_t> ids;
    for (auto& m : changed) ids.push_back(m.id);
    return ids;
  }
};

Update decode(const std::string& bytes) {
  size_t at = 0;
  auto u32 = [&] {
    EXPECT_LE(at + 4, bytes.size());
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    at += 4;
    return v;
  };
  auto f32 = [&] {
    uint32_t v = u32();
    float f;
    std::memcpy(&f, &v, 4);
    return f;
  };
  Update u;
  EXPECT_EQ(u32(), kSceneUpdateMagic);
  u.frame = u32();
  u.flags = u32();
  uint32_t changed = u32(), removed = u32(), order = u32();
  for (float& b : u.box) b = f32();
  u.yDown = u32();
  if (u.flags & kSceneUpdate3D) u.zRange[0] = f32(), u.zRange[1] = f32();
  for (uint32_t i = 0; i < removed; ++i) u.removed.push_back(u32());
  for (uint32_t i = 0; i < order; ++i) u.order.push_back(u32());
  for (uint32_t i = 0; i < changed; ++i) {
    Update::Module m{u32(), u32(), u32(), {}};
    uint32_t n = u32();
    for (uint32_t k = 0; k < n; ++k) m.ops.push_back(f32());
    u.changed.push_back(std::move(m));
  }
  EXPECT_EQ(at, bytes.size());
  return u;
}

// A frame of modules, each drawing one line from (id, 0) to (id, 1).
Scene lines(const std::vector<ModuleId>& ids) {
  Scene scene;
  SceneRecorder r(scene);
  for (ModuleId id : ids) {
    r.beginModule(id);
    r.line({double(id), 0, 0}, {double(id), 1, 0});
    r.endModule();
  }
  return scene;
}

std::string encode(SceneDiff& diff, const Scene& scene, uint32_t frame = 1) {
  return diff.encode(flattenScene(scene), frame, scene.sceneBBox, false);
}

TEST(SceneDiff, FirstUpdateIsFullInDrawOrder) {
  SceneDiff diff;
  Update u = decode(encode(diff, lines({3, 1, 2}), 7));
  EXPECT_EQ(u.frame, 7u);
  EXPECT_EQ(u.flags, kSceneUpdateFull);
  EXPECT_EQ(u.changedIds(), (std::vector<uint32_t>{3, 1, 2}));
  EXPECT_TRUE(u.removed.empty());
  EXPECT_TRUE(u.order.empty());
  EXPECT_TRUE(std::isnan(u.box[0]));
}

TEST(SceneDiff, UnchangedFrameSendsNothing) {
  SceneDiff diff;
  encode(diff, lines({1, 2, 3}));
  EXPECT_EQ(encode(diff, lines({1, 2, 3}), 2), "");
}

TEST(SceneDiff, AddedModulesAloneAreSent) {
  SceneDiff diff;
  encode(diff, lines({1, 2}));
  Update u = decode(encode(diff, lines({1, 2, 3, 4}), 2));
  EXPECT_EQ(u.flags, 0u);
  EXPECT_EQ(u.changedIds(), (std::vector<uint32_t>{3, 4}));
  EXPECT_TRUE(u.order.empty()) << "appended modules need no order";
}

TEST(SceneDiff, ChangedModuleAloneIsSent) {
  SceneDiff diff;
  encode(diff, lines({1, 2, 3}));
  // Module 2 draws a longer line now.
  Scene changed;
  SceneRecorder r(changed);
  for (ModuleId id : {1, 2, 3}) {
    r.beginModule(id);
    r.line({double(id), 0, 0}, {double(id), id == 2 ? 9.0 : 1.0, 0});
    r.endModule();
  }
  Update u = decode(encode(diff, changed, 2));
  ASSERT_EQ(u.changedIds(), (std::vector<uint32_t>{2}));
  EXPECT_FLOAT_EQ(u.changed[0].ops.back(), 9.0f);
}

TEST(SceneDiff, RemovalSendsTheIdOnly) {
  SceneDiff diff;
  encode(diff, lines({1, 2, 3}));
  Update u = decode(encode(diff, lines({1, 3}), 2));
  EXPECT_TRUE(u.changed.empty());
  EXPECT_EQ(u.removed, (std::vector<uint32_t>{2}));
  EXPECT_TRUE(u.order.empty());
}

TEST(SceneDiff, OrderChangeSendsTheOrder) {
  SceneDiff diff;
  encode(diff, lines({1, 2, 3}));
  Update u = decode(encode(diff, lines({3, 1, 2}), 2));
  EXPECT_TRUE(u.changed.empty());
  EXPECT_EQ(u.order, (std::vector<uint32_t>{3, 1, 2}));
  // A module inserted in the middle: the page could not guess where it goes.
  Update v = decode(encode(diff, lines({3, 4, 1, 2}), 3));
  EXPECT_EQ(v.changedIds(), (std::vector<uint32_t>{4}));
  EXPECT_EQ(v.order, (std::vector<uint32_t>{3, 4, 1, 2}));
}

TEST(SceneDiff, ForgetAllMakesTheNextUpdateFull) {
  SceneDiff diff;
  encode(diff, lines({1, 2}));
  diff.forgetAll();
  Update u = decode(encode(diff, lines({1, 2}), 2));
  EXPECT_EQ(u.flags, kSceneUpdateFull);
  EXPECT_EQ(u.changedIds(), (std::vector<uint32_t>{1, 2}));
}

TEST(SceneDiff, SceneBoxChangeAloneSendsTheHeader) {
  SceneDiff diff;
  Scene scene = lines({1});
  encode(diff, scene);
  scene.sceneBBox = SceneBBox{{-1, -2, 0}, {3, 4, 0}};
  std::string bytes = encode(diff, scene, 2);
  EXPECT_EQ(bytes.size(), kSceneUpdateHeaderBytes);
  Update u = decode(bytes);
  EXPECT_EQ(std::vector<float>(u.box, u.box + 4), (std::vector<float>{-1, -2, 3, 4}));
}

TEST(SceneFlattener, TransformsAreApplied) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  r.multMatrix(Frame::translation({10, 20, 0}));
  r.line({0, 0, 0}, {1, 0, 0});
  r.endModule();
  auto modules = flattenScene(scene);
  ASSERT_EQ(modules.size(), 1u);
  // style (10 floats), then polyline 2 points.
  std::vector<float> expected{2, 2, 10, 20, 11, 20};
  std::vector<float> tail(modules[0].ops.end() - 6, modules[0].ops.end());
  EXPECT_EQ(modules[0].ops[0], 1.0f);
  EXPECT_EQ(modules[0].ops.size(), 16u);
  EXPECT_EQ(tail, expected);
}

TEST(SceneFlattener, InstancesAreDrawnOut) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  r.beginInstance("dot");
  r.point({0, 0, 0});
  r.endInstance();
  r.multMatrix(Frame::translation({5, 0, 0}));
  r.drawInstance("dot");
  r.endModule();
  auto modules = flattenScene(scene);
  ASSERT_EQ(modules.size(), 1u);
  std::vector<std::pair<float, float>> points;
  const auto& ops = modules[0].ops;
  for (size_t i = 0; i < ops.size();) {
    if (ops[i] == 1) i += 10;
    else if (ops[i] == 6) points.emplace_back(ops[i + 1], ops[i + 2]), i += 3;
    else FAIL() << "unexpected op " << ops[i];
  }
  EXPECT_EQ(points, (std::vector<std::pair<float, float>>{{0, 0}, {5, 0}}));
}

TEST(SceneFlattener, ArcsBecomeBeziersAndShapesTheirOps) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  r.arc(1, 90);
  Vector3 square[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  r.polygon(square);
  r.circle({2, 2, 0}, 0.5);
  r.endModule();
  auto modules = flattenScene(scene);
  const auto& ops = modules[0].ops;
  std::vector<float> opcodes;
  for (size_t i = 0; i < ops.size();) {
    opcodes.push_back(ops[i]);
    switch (static_cast<int>(ops[i])) {
      case 1: i += 10; break;
      case 3: i += 2 + 2 * static_cast<size_t>(ops[i + 1]); break;
      case 4: i += 4; break;
      case 5: i += 9; break;
      default: FAIL() << "unexpected op " << ops[i];
    }
  }
  EXPECT_EQ(opcodes, (std::vector<float>{1, 5, 3, 4}));
  // The arc of radius 1, 90°: from the origin to (1, 1).
  EXPECT_FLOAT_EQ(ops[10 + 7], 1.0f);
  EXPECT_FLOAT_EQ(ops[10 + 8], 1.0f);
}

TEST(SceneFlattener, StyleOpOnlyWhenTheStyleChanges) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  r.color(ColorKind::Stroke, {1, 0, 0, 1});
  r.lineWidth(3);
  r.point({0, 0, 0});
  r.point({1, 0, 0});
  r.color(ColorKind::Stroke, {1, 0, 0, 1});  // the same again
  r.point({2, 0, 0});
  r.color(ColorKind::Fill, {0, 0, 1, 0.5});
  r.point({3, 0, 0});
  r.endModule();
  auto modules = flattenScene(scene);
  const auto& ops = modules[0].ops;
  std::vector<float> expected{1, 1, 0, 0, 1, 0, 0, 0, 0, 3, 6, 0, 0, 6, 1, 0, 6, 2, 0,
                              1, 1, 0, 0, 1, 0, 0, 1, 0.5, 3, 6, 3, 0};
  EXPECT_EQ(ops, expected);
}

TEST(SceneFlattener, IdentityRenderIdHandlesAndPlacement) {
  Scene scene;
  SceneRecorder r(scene);
  r.point({9, 9, 0});  // top-level
  r.beginModule(1);
  r.setParameter(k::RenderOrder, k::RenderOnTop);
  r.point({0, 0, 0});
  r.endModule();
  r.beginModule(2);
  r.setParameter(k::RenderID, 4);
  r.setParameter(k::DecoHandleFlag, 1);
  r.point({1, 0, 0});
  r.endModule();
  r.beginModule(3);
  r.setParameter(k::ModuleID, 77);
  r.point({2, 0, 0});
  r.endModule();
  r.beginModule(2);  // a repeat of module 2 adds to it
  r.point({1, 1, 0});
  r.endModule();
  r.point({8, 8, 0});  // after the modules: the environments' drawing
  auto modules = flattenScene(scene);
  std::vector<uint32_t> ids;
  for (auto& m : modules) ids.push_back(m.id);
  EXPECT_EQ(ids, (std::vector<uint32_t>{kTopLevelId, 1, 2, 77, kAfterModulesId}));
  EXPECT_EQ(modules[2].renderId, 4u);
  EXPECT_EQ(modules[2].flags, kWireHandle);
  EXPECT_EQ(modules[2].ops.size(), 2u + 10 + 3 + 2 + 10 + 3);  // pick 1, its point; pick 0 (the repeat is no handle), its point
  EXPECT_EQ(drawOrder(modules), (std::vector<uint32_t>{kTopLevelId, 2, 77, kAfterModulesId, 1}));
  // The full update lists them in draw order.
  SceneDiff diff;
  Update u = decode(diff.encode(modules, 1, std::nullopt, true));
  EXPECT_EQ(u.changedIds(), (std::vector<uint32_t>{kTopLevelId, 2, 77, kAfterModulesId, 1}));
  EXPECT_EQ(u.yDown, 1u);
  EXPECT_EQ(u.changed[1].flags, kWireHandle);
  EXPECT_EQ(u.changed[1].renderId, 4u);
}

bool sameOps(const std::vector<ModuleOps>& a, const std::vector<ModuleOps>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].id != b[i].id || a[i].ops != b[i].ops || a[i].renderId != b[i].renderId || a[i].flags != b[i].flags ||
        a[i].drawRank != b[i].drawRank)
      return false;
  return true;
}

// Frame `f` of a scene whose module 2 moves with f (a translation before it, outside its group,
// shifts module 3 too), module 4 draws an instance, module 5 sets its renderId.
Scene movingScene(int f) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  r.pushMatrix();
  r.multMatrix(Frame::translation({1, 0, 0}));
  r.circle({0, 0, 0}, 1);
  r.popMatrix();
  r.endModule();
  r.beginModule(2);
  r.line({double(f), 0, 0}, {double(f), 1, 0});
  r.endModule();
  if (f >= 2) r.translate({0, 1, 0});  // from frame 2 on, what follows moves
  r.beginModule(3);
  r.point({3, 3, 0});
  r.endModule();
  r.beginModule(4);
  r.beginInstance("i");
  r.point({0, 0, 0});
  r.endInstance();
  r.endModule();
  r.beginModule(5);
  r.setParameter(k::RenderID, 9);
  r.color(ColorKind::Stroke, {0, 1, 0, 1});
  r.point({5, 5, 0});
  r.endModule();
  return scene;
}

TEST(SceneFlattener, ReusesUnchangedModulesAndGivesWhatAFreshFlattenGives) {
  SceneFlattener cached;
  for (int f = 0; f < 4; ++f) {
    Scene scene = movingScene(f);
    const auto& ops = cached.flatten(scene);
    EXPECT_TRUE(sameOps(ops, flattenScene(scene))) << "frame " << f;
    // Frame 0: nothing to reuse. Frame 1: 1, 3 and 5 (2 moved, 4 has an instance). Frame 2:
    // 1 only (3 and 5 start under a new transform). Frame 3: 1, 3, 5.
    size_t expected[] = {0, 3, 1, 3};
    EXPECT_EQ(cached.reused(), expected[f]) << "frame " << f;
  }
}

}  // namespace
}  // namespace deco

namespace deco {
namespace {

// A module drawing an Image (RenderAPI::image) gives one op 8 — its key and the pixel-to-scene
// map — and one new image for the host to send; the next frame drawing it again gives none.
TEST(SceneFlattener, ImageOpAndItsImageOnce) {
  auto picture = std::make_shared<Image>(3, 2);
  picture->at(1, 1) = Rgba{1, 0, 0, 1};
  auto frame = [&] {
    Scene scene;
    scene.images = std::make_shared<ImageLibrary>();
    uint32_t id = scene.images->add(picture);
    SceneRecorder r(scene);
    r.beginModule(4);
    r.translate({10, 20, 0});
    r.image(id);
    r.endModule();
    return scene;
  };
  SceneFlattener flattener;
  Scene first = frame();
  const std::vector<ModuleOps>& modules = flattener.flatten(first);
  ASSERT_EQ(modules.size(), 1u);
  const std::vector<float> ops = modules[0].ops;  // a copy: the next flatten() replaces the lists
  auto image = std::find(ops.begin(), ops.end(), float(WireOp::Image));
  ASSERT_NE(image, ops.end());
  ASSERT_EQ(ops.end() - image, 8);  // the module's last op: opcode, key, 6 map floats
  auto news = flattener.takeNewImages();
  ASSERT_EQ(news.size(), 1u);
  EXPECT_EQ(float(news[0].first), image[1]);
  EXPECT_EQ(news[0].second->width(), 3);
  EXPECT_EQ(news[0].second->height(), 2);
  EXPECT_EQ(news[0].second->at(1, 1), (Rgba{1, 0, 0, 1}));
  // Pixel (u, v) lands at (u + 10, v + 20): the translation, no scale.
  EXPECT_EQ(std::vector<float>(image + 2, image + 8), (std::vector<float>{1, 0, 0, 1, 10, 20}));

  Scene second = frame();
  const std::vector<ModuleOps>& again = flattener.flatten(second);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].ops, ops);
  EXPECT_TRUE(flattener.takeNewImages().empty());
}

// The page picks handles by the server's rule, so it must know which shapes are pickable: a Pick op
// (1 / 0) before the shapes where that changes, in handle modules only.
TEST(SceneFlattener, PickOpsMarkThePickableShapesOfHandleModules) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  r.setParameter(k::DecoHandleFlag, 1);
  r.setParameter(k::DecoInactiveHandle, 1);
  r.line({0, 0, 0}, {1, 0, 0});  // shown, not pickable
  r.setParameter(k::DecoInactiveHandle, 0);
  r.circle({0, 0, 0}, 1);
  r.circle({1, 0, 0}, 1);  // still pickable: no second Pick op
  r.setParameter(k::DecoHandleFlag, 0);
  r.point({2, 2, 0});
  r.endModule();
  r.beginModule(2);
  r.point({3, 3, 0});  // a plain module has none
  r.endModule();
  auto modules = flattenScene(scene);
  ASSERT_EQ(modules.size(), 2u);
  std::vector<float> expected{1, 0, 0, 0, 1, 0, 0, 0, 0, 1,  // style
                              2, 2, 0, 0, 1, 0,                // polyline
                              9, 1, 4, 0, 0, 1, 4, 1, 0, 1,    // pick 1, two circles
                              9, 0, 6, 2, 2};                  // pick 0, a point
  EXPECT_EQ(modules[0].ops, expected);
  EXPECT_EQ(std::count(modules[1].ops.begin(), modules[1].ops.end(), 9.0f), 0);
}

// The document (src/host/model_runner.h): a module that draws and removes itself in the same
// render is on the page after the stroke, and undo takes it off (its id in `removed`).
TEST(SceneDiff, ARetainedDrawingIsSentAndUndoRemovesIt) {
  std::filesystem::path dir = test::makeTestFolder();
  std::ofstream(dir / "dots.js") << R"(Engine.addEnvironment("Brush")
function Dot() {}
Dot.prototype.render = function (api) { api.Circle(new Vector3(1, 1, 0), 0.5); Engine.removeModule(this); return kDontCallAgain }
Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Dot) } })
)";
  Session session;
  session.load(dir / "dots.js");
  SceneDiff diff;
  SceneFlattener flattener;
  auto update = [&] {  // an update that changes nothing is empty
    std::string bytes = diff.encode(flattener.flatten(session.scene()), 1, std::nullopt, false);
    return bytes.empty() ? Update{} : decode(bytes);
  };
  update();
  GuiEvent down;
  down.type = GuiEvent::Type::PointerDown;
  session.pointer(down);
  session.step();
  GuiEvent up = down;
  up.type = GuiEvent::Type::PointerUp;
  session.pointer(up);
  session.step();
  ASSERT_EQ(session.moduleCount(), 0u);  // the dot removed itself
  Update drawn = update();
  ASSERT_EQ(drawn.changed.size(), 1u);
  uint32_t dot = drawn.changed[0].id;
  EXPECT_TRUE(update().changed.empty());  // it stays: later frames change nothing
  session.step();
  EXPECT_TRUE(update().removed.empty());
  ASSERT_TRUE(session.undo());
  EXPECT_EQ(update().removed, (std::vector<uint32_t>{dot}));
  std::filesystem::remove_all(dir);
}

}  // namespace

// 3D scenes (docs/studio-protocol.md, "3D scenes"): what render/scene3d.h calls 3D arrives as 3D
// ops, module by module.
namespace {

std::string encode3D(SceneDiff& diff, SceneFlattener& flattener, const Scene& scene, uint32_t frame = 1) {
  const std::vector<ModuleOps>& modules = flattener.flatten(scene);
  return diff.encode(modules, frame, scene.sceneBBox, false, flattener.is3D());
}

// A unit quad mesh (two triangles) in module 1, raised by `lift`, a line in module 2 and, with
// `lit`, a red point light at (0, 5, 0) under a translation by 1 in x.
Scene meshScene(double lift, bool lit = false, std::optional<Material> material = std::nullopt) {
  Scene scene;
  SceneRecorder r(scene);
  const Vector3 positions[] = {{0, 0, lift}, {1, 0, lift}, {1, 1, lift}, {0, 1, lift}};
  const Vector3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const uint32_t triangles[] = {0, 1, 2, 0, 2, 3};
  r.beginModule(1);
  if (material) r.material(MaterialFace::FrontAndBack, material);
  r.mesh({positions, normals, triangles});
  r.endModule();
  r.beginModule(2);
  r.line({0, 0, 0}, {0, 0, 2});
  r.endModule();
  if (lit) {
    r.pushMatrix();
    r.multMatrix(Frame::translation({1, 0, 0}));
    Light light;
    light.position = {0, 5, 0, 1};
    light.diffuse = {1, 0, 0, 1};
    r.light(0, light);
    r.popMatrix();
  }
  return scene;
}

const Update::Module* moduleOf(const Update& u, uint32_t id) {
  for (const Update::Module& m : u.changed)
    if (m.id == id) return &m;
  return nullptr;
}

}  // namespace

TEST(SceneDiff3D, AMeshArrivesAsAMeshOpAfterItsMaterial) {
  SceneDiff diff;
  SceneFlattener flattener;
  Material gold;
  gold.diffuse = {0.9, 0.7, 0.1, 1};
  gold.shininess = 40;
  Update u = decode(encode3D(diff, flattener, meshScene(0, false, gold)));
  EXPECT_TRUE(flattener.is3D());
  EXPECT_EQ(u.flags, kSceneUpdateFull | kSceneUpdate3D);
  EXPECT_TRUE(std::isnan(u.zRange[0])) << "no setSceneBBox with a z range";
  const Update::Module* m = moduleOf(u, 1);
  ASSERT_NE(m, nullptr);
  const std::vector<float>& ops = m->ops;
  ASSERT_GE(ops.size(), 35u + 3 + 24 + 6);
  EXPECT_EQ(ops[0], float(int(WireOp::Material)));
  EXPECT_FLOAT_EQ(ops[1 + 4], 0.9f) << "front diffuse r";
  EXPECT_FLOAT_EQ(ops[1 + 16], 40.0f) << "front shininess";
  EXPECT_FLOAT_EQ(ops[1 + 17 + 16], 40.0f) << "back shininess (FrontAndBack)";
  size_t at = 35;
  EXPECT_EQ(ops[at], float(int(WireOp::Mesh)));
  EXPECT_EQ(ops[at + 1], 4.0f);
  EXPECT_EQ(ops[at + 2], 2.0f);
  EXPECT_EQ(ops.size(), at + 3 + 4 * 6 + 2 * 3);
  EXPECT_EQ(std::vector<float>(ops.end() - 6, ops.end()), (std::vector<float>{0, 1, 2, 0, 2, 3}));
  const Update::Module* line = moduleOf(u, 2);
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(line->ops[0], float(int(WireOp::Style)));
  EXPECT_EQ(std::vector<float>(line->ops.begin() + 10, line->ops.end()),
            (std::vector<float>{float(int(WireOp::Segment)), 0, 0, 0, 0, 0, 2}));
}

TEST(SceneDiff3D, MeshPositionsAndNormalsAreInSceneCoordinates) {
  Scene scene;
  SceneRecorder r(scene);
  const Vector3 positions[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Vector3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const uint32_t triangles[] = {0, 1, 2};
  r.beginModule(1);
  r.multMatrix(Frame::translation({5, 0, 0}));
  Frame twice = Frame::identity();
  twice.right = {2, 0, 0}, twice.heading = {0, 2, 0}, twice.up = {0, 0, 2};
  r.multMatrix(twice);
  r.mesh({positions, normals, triangles});
  r.endModule();
  SceneFlattener flattener;
  const std::vector<ModuleOps>& modules = flattener.flatten(scene);
  ASSERT_EQ(modules.size(), 1u);
  const std::vector<float>& ops = modules[0].ops;
  size_t at = 35;  // after the Material op
  ASSERT_EQ(ops[at], float(int(WireOp::Mesh)));
  EXPECT_EQ(std::vector<float>(ops.begin() + at + 3, ops.begin() + at + 12), (std::vector<float>{5, 0, 0, 7, 0, 0, 5, 2, 0}));
  EXPECT_EQ(std::vector<float>(ops.begin() + at + 12, ops.begin() + at + 15), (std::vector<float>{0, 0, 1})) << "unit normal";
}

TEST(SceneDiff3D, APolygonOffThePlaneMakesTheSceneAFacet) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginModule(1);
  const Vector3 square[] = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  r.polygon(square);
  r.endModule();
  SceneFlattener flattener;
  const std::vector<ModuleOps>& modules = flattener.flatten(scene);
  EXPECT_TRUE(flattener.is3D());
  ASSERT_EQ(modules.size(), 1u);
  const std::vector<float>& ops = modules[0].ops;
  ASSERT_EQ(ops.size(), 35u + 5 + 12);
  EXPECT_EQ(std::vector<float>(ops.begin() + 35, ops.begin() + 40),
            (std::vector<float>{float(int(WireOp::Facet)), 4, 0, 0, 1}));
  // The same square on the plane is 2D: a Polygon op, no Material.
  Scene flat;
  SceneRecorder f(flat);
  f.beginModule(1);
  const Vector3 plane[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  f.polygon(plane);
  f.endModule();
  const std::vector<ModuleOps>& flatOps = flattener.flatten(flat);
  EXPECT_FALSE(flattener.is3D());
  ASSERT_EQ(flatOps.size(), 1u);
  EXPECT_EQ(flatOps[0].ops[10], float(int(WireOp::Polygon)));
}

TEST(SceneDiff3D, LightsArriveInTheirModuleWhereTheyWerePlaced) {
  SceneDiff diff;
  SceneFlattener flattener;
  Update u = decode(encode3D(diff, flattener, meshScene(0, true)));
  const Update::Module* lights = moduleOf(u, kLightsId);
  ASSERT_NE(lights, nullptr);
  ASSERT_EQ(lights->ops.size(), 18u);
  EXPECT_EQ(lights->ops[0], float(int(WireOp::Light)));
  EXPECT_EQ(std::vector<float>(lights->ops.begin() + 1, lights->ops.begin() + 6), (std::vector<float>{0, 1, 5, 0, 1}))
      << "index 0, a point light at (1, 5, 0): its position under the transform at the call";
  EXPECT_EQ(std::vector<float>(lights->ops.begin() + 9, lights->ops.begin() + 12), (std::vector<float>{1, 0, 0}))
      << "diffuse red";
  EXPECT_EQ(u.changedIds().back(), kLightsId) << "drawn last";
  // The light goes away: its module is removed, the rest is unchanged.
  Update gone = decode(encode3D(diff, flattener, meshScene(0, false), 2));
  EXPECT_EQ(gone.removed, (std::vector<uint32_t>{kLightsId}));
  EXPECT_TRUE(gone.changed.empty());
}

TEST(SceneDiff3D, OnlyTheChangedModuleIsSentAndAMaterialChangeCounts) {
  SceneDiff diff;
  SceneFlattener flattener;
  encode3D(diff, flattener, meshScene(0));
  EXPECT_EQ(encode3D(diff, flattener, meshScene(0), 2), "") << "an unchanged 3D frame sends nothing";
  Update moved = decode(encode3D(diff, flattener, meshScene(3), 3));
  EXPECT_EQ(moved.flags, kSceneUpdate3D);
  EXPECT_EQ(moved.changedIds(), (std::vector<uint32_t>{1}));
  Material red;
  red.diffuse = {1, 0, 0, 1};
  Update recoloured = decode(encode3D(diff, flattener, meshScene(3, false, red), 4));
  EXPECT_EQ(recoloured.changedIds(), (std::vector<uint32_t>{1}));
}

TEST(SceneDiff3D, TurningFrom2DTo3DAndBackSendsAFullUpdate) {
  SceneDiff diff;
  SceneFlattener flattener;
  Scene flat = lines({1, 2});
  encode3D(diff, flattener, flat);
  Update solid = decode(encode3D(diff, flattener, meshScene(0), 2));
  EXPECT_EQ(solid.flags, kSceneUpdateFull | kSceneUpdate3D);
  Update back = decode(encode3D(diff, flattener, flat, 3));
  EXPECT_EQ(back.flags, kSceneUpdateFull);
  EXPECT_FALSE(flattener.is3D());
  EXPECT_EQ(back.changed[0].ops[10], float(int(WireOp::Polyline))) << "2D ops again";
}

TEST(SceneDiff3D, ASceneBoxWithAZRangeMakesLinesA3DSceneAndIsSent) {
  Scene scene = lines({1});
  scene.sceneBBox = SceneBBox{{-1, -2, -3}, {1, 2, 3}};
  SceneDiff diff;
  SceneFlattener flattener;
  Update u = decode(encode3D(diff, flattener, scene));
  EXPECT_TRUE(u.flags & kSceneUpdate3D);
  EXPECT_EQ(u.zRange[0], -3.0f);
  EXPECT_EQ(u.zRange[1], 3.0f);
  EXPECT_EQ(u.changed[0].ops[10], float(int(WireOp::Segment)));
}

}  // namespace deco
