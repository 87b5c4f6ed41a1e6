// DisplayList: what a recorded frame (a Scene) shows, in the order it is shown, as every output
// reads it — the SVG, PNG, PDF and OBJ exports, the handle picker and the studio's wire encoder
// (studio/scene_flattener.h). It is built from the frame's calls without copying them, and
// cut into entries and runs only when they are needed: when asked for, or when the frame's
// kRenderOrder, kRenderBelow / kRenderAbove or handle flags make drawing it differ from
// replaying it (a frame without them is drawn by one replay, with nothing allocated):
//
// - Entries: the frame cut into the drawing of each module. A BeginModule/EndModule group is
//   one entry (id: its module id; setParameter(kModuleID, n) inside it starts a new entry with
//   id n); the calls outside every group are entries too, with id kTopLevelId before the first
//   group and kAfterModulesId after one (the environments' drawing).
// - Per entry, from its setParameter calls: its kRenderID group (the last one set), and its
//   kRenderOrder placement: kRenderOnBottom, kRenderOnTop, or kRenderBelow / kRenderAbove a
//   group id (core/constants.h says how that id is recorded).
// - Runs: each entry cut where kGeometryID, kDecoHandleFlag or kDecoInactiveHandle change, so
//   that every primitive carries its kGeometryID and handle flags (each entry starts with all
//   three unset, as the handle picker has always read them).
//
// The draw order: the entries of kRenderOnBottom first, then the others, then kRenderOnTop,
// each part in frame order; then each kRenderBelow / kRenderAbove entry, in frame order, moves
// just below the first / just above the last other entry of that kRenderID group (an entry whose
// group does not exist stays where it was). draw() replays the entries in that order; an entry
// drawn after another than the one before it in the frame starts from its own transform and
// style (the transform stack below it is not restored). In frame order draw() replays the frame
// as it is.
//
// 3D (paper Appendices D and G). Meshes, lights and materials are calls like the others, in the
// coordinates local to the transform current at the call, so that instances (a symmetry's
// copies) keep one mesh drawn under several transforms:
// - Op::Mesh (RenderAPI::mesh, render_api.h MeshView): the index of a mesh in the list's mesh
//   table (render/stored_mesh.h: kept once, shared by the frame and the saved calls): positions,
//   normals (unit length in local coordinates) and triangles (three vertex indices each,
//   counter-clockwise seen from the front, the side the normals point to). A target maps
//   positions by the current transform M and normals by M's inverse transpose (renormalized).
//   genCylinder records one Mesh per call: its N triangle strips one after the other, strip j
//   between rings j and j + 1 of the sweep (render/lighting.h and geometry/generalized_cylinder.h).
// - Op::Light (RenderAPI::light): the scene's light `index`; the last one of each index in the
//   frame holds for the whole frame (sceneLights, render/lighting.h). A scene with a light is
//   shaded.
// - Op::Material (RenderAPI::material): style, as Color: it holds for what follows, per face, and
//   is part of the state an entry starts from.
// The 2D targets draw a mesh's triangles as polygons seen from above (PathCanvas::mesh); the OBJ
// target writes them as faces with their normals.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "render/render_state.h"
#include "render/scene.h"

namespace deco {

inline constexpr uint32_t kTopLevelId = 0;
inline constexpr uint32_t kAfterModulesId = 0xffffffffu;

// Handle flags of a run (and, ORed, of an entry).
inline constexpr uint32_t kHandleFlag = 1;          // kDecoHandleFlag
inline constexpr uint32_t kInactiveHandleFlag = 2;  // kDecoInactiveHandle

enum class DrawPlacement { InFrameOrder, OnBottom, OnTop, Below, Above };

// A stretch of an entry's calls, frame.data[begin, end), with the same attributes.
struct DisplayRun {
  size_t begin = 0, end = 0;
  int geometryId = 0;  // kGeometryID, 0 none
  uint32_t flags = 0;  // kHandleFlag | kInactiveHandleFlag
  bool draws = false;  // it holds a primitive or an instance
  bool isHandle() const { return flags != 0; }
  bool pickable() const { return (flags & kHandleFlag) != 0 && (flags & kInactiveHandleFlag) == 0; }
};

struct DisplayEntry {
  uint32_t id = kTopLevelId;
  uint32_t renderId = 0;  // kRenderID, 0 none
  DrawPlacement placement = DrawPlacement::InFrameOrder;
  uint32_t relativeTo = 0;  // the kRenderID group of Below / Above
  uint32_t flags = 0;       // the flags of its runs that draw, ORed
  size_t begin = 0, end = 0;          // frame.data[begin, end)
  size_t firstRun = 0, endRun = 0;    // runs()[firstRun, endRun)
};

struct DisplayOptions {
  bool handles = false;  // draw the runs drawn as handles (kDecoHandleFlag / kDecoInactiveHandle)
};

class DisplayList {
 public:
  // Throws CommandStreamError for a truncated frame. `scene` must outlive the list.
  explicit DisplayList(const Scene& scene);

  const Scene& scene() const { return *scene_; }
  const std::vector<DisplayEntry>& entries() const {  // in frame order
    if (!cut_) cut();
    return entries_;
  }
  const std::vector<DisplayRun>& runs() const {
    if (!cut_) cut();
    return runs_;
  }
  std::span<const DisplayRun> runsOf(const DisplayEntry& e) const {
    return std::span<const DisplayRun>(runs()).subspan(e.firstRun, e.endRun - e.firstRun);
  }
  // Indices into entries(), in draw order.
  const std::vector<size_t>& drawOrder() const {
    if (!cut_) cut();
    return order_;
  }
  bool inFrameOrder() const { return inFrameOrder_; }
  bool hasHandles() const { return hasHandles_; }
  // Whether the frame draws an instance or an image (from the scene's libraries).
  bool drawsFromLibraries() const { return drawsFromLibraries_; }

  // Replays the entries in draw order into `api`, leaving out the primitives and instances of
  // handle runs unless options.handles (their other calls are kept: the transform and style go
  // on as in the frame). `onRun`, if given, is called before each run is replayed. Throws
  // CommandStreamError.
  void draw(RenderAPI& api, const DisplayOptions& options,
            const std::function<void(const DisplayEntry&, const DisplayRun&)>& onRun = {}) const;

 private:
  // Cuts the frame into entries and runs and works out the draw order, inFrameOrder_ and
  // hasHandles_ (which keep their initial values for a frame the constructor did not cut).
  void cut() const;
  void placeRelativeEntries() const;
  const std::vector<RenderState>& startStates() const;

  const Scene* scene_;
  bool hasMaterials_ = false, drawsFromLibraries_ = false;
  // Worked out when first needed:
  mutable bool cut_ = false;
  mutable std::vector<DisplayEntry> entries_;
  mutable std::vector<DisplayRun> runs_;
  mutable std::vector<size_t> order_;
  mutable bool inFrameOrder_ = true, hasHandles_ = false;
  mutable std::vector<RenderState> starts_;  // per entry
};

}  // namespace deco
