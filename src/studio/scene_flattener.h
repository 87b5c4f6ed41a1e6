// Scene flattening for the studio's wire format (docs/studio-protocol.md, "Ops"): the encoder of a
// Scene's DisplayList (render/display_list.h) for the page. Each entry's drawing goes into the op
// list of its module id, in scene coordinates — every transform applied, instances and symmetry
// copies drawn out, arcs and Béziers as cubic Béziers — with the entry's kRenderID group and
// handle flags, and each module's rank in the display list's draw order. It draws exactly what
// the SVG export draws with handles (both go through PathCanvas), entries in frame order.
//
// Entries with the same id (a group that repeats an id, the calls between groups and after
// them: kAfterModulesId) append to that id's first op list; a module's draw rank is that of its
// first entry in the draw order.
//
// 3D scenes (render/scene3d.h says which) are flattened into 3D ops instead (docs/studio-protocol.md,
// "3D scenes"), what render/scene3d.h collects, module by module: polygons as Facet ops, meshes
// as Mesh ops (in scene coordinates, normals transformed), lines as Segment ops, each surface
// after a Material op when the materials change, and the scene's lights (render/lighting.h
// sceneLights) as the Light ops of the module kLightsId, drawn last. Circles, points, arcs, Béziers
// and images are 2D drawing and are left out, as in the shaded PNG. A frame is flattened in the
// mode of the previous one (3D at once when setSceneBBox has a z range), and once more in the
// other mode when it turns out otherwise.
//
// SceneFlattener keeps the previous frame's op lists: a module whose recorded calls, transform and
// style at its start are the same as in the previous frame (and that draws no instances and
// leaves the matrix stack as it found it) gets its previous ops back without being flattened
// again; its calls are still followed for the transform and style they leave behind.
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "render/display_list.h"
#include "render/scene.h"
#include "render/tinted_images.h"
#include "studio/wire_ops.h"

namespace deco {

// Module flags on the wire: the display list's entry flags.
inline constexpr uint32_t kWireHandle = kHandleFlag;                  // kDecoHandleFlag
inline constexpr uint32_t kWireInactiveHandle = kInactiveHandleFlag;  // kDecoInactiveHandle

// The module id of a 3D scene's lights (Light ops).
inline constexpr uint32_t kLightsId = 0xfffffffeu;

struct ModuleOps {
  uint32_t id = 0;
  uint32_t renderId = 0;  // kRenderID, 0 none
  uint32_t flags = 0;
  size_t drawRank = 0;  // its place in the display list's draw order (kRenderOrder applied)
  std::vector<float> ops;
  uint64_t hash = 0;  // hashModule (scene_diff.h) once SceneFlattener computed it; 0: not yet
  bool solid = false;  // it draws a mesh or a polygon off the z = 0 plane: the scene is 3D
};

class SceneFlattener {
 public:
  SceneFlattener();
  ~SceneFlattener();
  // The op lists of `scene`, valid until the next call. Throws CommandStreamError for a
  // malformed scene (and then forgets the previous frame).
  const std::vector<ModuleOps>& flatten(const Scene& scene);
  // How many modules the last flatten() took from the previous frame as they were.
  size_t reused() const { return reused_; }
  // Whether the last flatten() found the scene 3D (its ops are 3D ops).
  bool is3D() const { return is3D_; }
  // The images (RenderAPI::image, tinted as drawn) that Image ops refer to for the first time since
  // this flattener was made, by key: a host sends each once, before the ops that use it.
  std::vector<std::pair<uint32_t, const Image*>> takeNewImages() { return std::exchange(newImages_, {}); }

 private:
  struct Cached {
    uint64_t key;
    size_t index;  // into previous_
  };
  std::vector<ModuleOps> current_, previous_;
  std::unordered_map<uint32_t, Cached> cache_, nextCache_;
  size_t reused_ = 0;
  bool is3D_ = false;
  bool flattenIn(const Scene& scene, bool threeD);
  TintedImages tinted_;  // keys of Image ops: stable for the flattener's life
  std::vector<std::pair<uint32_t, const Image*>> newImages_;
};

// One scene on its own (no previous frame). Throws CommandStreamError for a malformed scene.
std::vector<ModuleOps> flattenScene(const Scene& scene);

// The draw order: the ids of `modules` by drawRank.
std::vector<uint32_t> drawOrder(const std::vector<ModuleOps>& modules);

}  // namespace deco
