#include "host/handle_picker.h"

#include <cmath>
#include <vector>

#include "core/bezier.h"
#include "core/constants.h"
#include "core/polygon.h"
#include "core/segment.h"
#include "render/display_list.h"
#include "render/path_canvas.h"

namespace deco {

namespace {

// Tests the primitives of pickable runs as every output draws them: flattened by PathCanvas
// into scene coordinates (the view is the identity), Béziers cut to [mint, maxt], arcs as their
// cubics, instances drawn in place.
class Picker : public PathCanvas {
 public:
  Picker(const Scene& scene, Vector2 point, double radius)
      : PathCanvas(scene.instances, Frame::identity(), scene.images.get()), point_(point), radius_(radius) {}
  std::optional<PickedHandle> picked;

  void beginRun(const DisplayEntry& e, const DisplayRun& run) {
    armed_ = run.pickable();
    handle_ = {e.id == kAfterModulesId ? 0 : e.id, run.geometryId};
  }

 protected:
  void emitPath(const Path& path, const Style&, PathKind kind) override {
    if (!armed_) return;
    std::vector<std::vector<Vector2>> rings;  // the path's subpaths as polylines
    Vector2 at{};
    for (const PathSegment& s : path.segments) {
      switch (s.type) {
        case PathSegment::Type::Move: rings.push_back({s.points[0]}); break;
        case PathSegment::Type::Line: rings.back().push_back(s.points[0]); break;
        case PathSegment::Type::Cubic: {
          std::array<Vector2, 4> cubic{at, s.points[0], s.points[1], s.points[2]};
          constexpr int kSegments = 32;  // fine enough to pick by
          for (int i = 1; i <= kSegments; ++i) rings.back().push_back(bezierPoint(cubic, double(i) / kSegments));
          break;
        }
        case PathSegment::Type::Close: break;
      }
      at = rings.back().back();
    }
    bool closed = kind == PathKind::FillStroke;  // a closed shape: its inside counts
    bool near = false;
    for (std::vector<Vector2>& ring : rings) {
      if (closed) ring.push_back(ring.front());  // its outline closes
      near = near || (ring.size() == 1 && (ring[0] - point_).length() <= radius_);
      for (size_t i = 1; !near && i < ring.size(); ++i)
        near = segmentDistanceSquared(point_, ring[i - 1], ring[i]) <= radius_ * radius_;
    }
    hitIf(near || (closed && evenOddInside(point_, rings)));
  }
  void emitLine(Vector2 a, Vector2 b, const Style&) override {
    if (armed_) hitIf(segmentDistanceSquared(point_, a, b) <= radius_ * radius_);
  }
  void emitCircle(Vector2 center, double radius, const Style&) override {
    if (armed_) hitIf((center - point_).length() <= radius + radius_);
  }
  void emitImage(uint32_t, const Image&, const Affine2&, const Style&, const ImageBlending&) override {}

 private:
  void hitIf(bool hit) {
    if (hit) picked = handle_;
  }

  Vector2 point_;
  double radius_;
  bool armed_ = false;
  PickedHandle handle_;
};

}  // namespace

std::optional<PickedHandle> pickHandle(const Scene& scene, Vector2 point, double radius) {
  DisplayList shown(scene);
  if (!shown.hasHandles()) return std::nullopt;
  Picker picker(scene, point, radius);
  shown.draw(picker, {.handles = true}, [&](const DisplayEntry& e, const DisplayRun& run) { picker.beginRun(e, run); });
  return picker.picked;
}

}  // namespace deco
