#include "host/handle_picker.h"

#include <algorithm>
#include <cmath>

#include "core/bezier.h"
#include "core/constants.h"
#include "core/polygon.h"
#include "core/segment.h"
#include "render/state_tracking_api.h"

namespace deco {

namespace {

double segmentDistance(Vector2 p, Vector2 a, Vector2 b) { return std::sqrt(segmentDistanceSquared(p, a, b)); }

class Picker : public StateTrackingAPI {
 public:
  Picker(Vector2 point, double radius) : point_(point), radius_(radius) {}
  std::optional<PickedHandle> picked;

  void beginModule(ModuleId id) override {
    module_ = id;
    active_ = inactive_ = false;
    geometryId_ = 0;
    state_.reset();
  }
  void endModule() override { beginModule(0); }
  void setParameter(int key, double value) override {
    if (key == k::DecoHandleFlag) active_ = value != 0;
    if (key == k::DecoInactiveHandle) inactive_ = value != 0;
    if (key == k::GeometryID) geometryId_ = static_cast<int>(value);
  }
  void circle(Vector3 center, double radius) override {
    if (!armed()) return;
    Frame f = currentFrame();
    Vector3 c = f.applyToPoint(center);
    double r = radius * f.planarScale();
    hitIf((to2(c) - point_).length() <= r + radius_);
  }
  void point(Vector3 p) override {
    if (armed()) hitIf((to2(currentFrame().applyToPoint(p)) - point_).length() <= radius_);
  }
  void line(Vector3 a, Vector3 b) override {
    if (!armed()) return;
    Frame f = currentFrame();
    hitIf(segmentDistance(point_, to2(f.applyToPoint(a)), to2(f.applyToPoint(b))) <= radius_);
  }
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double, double) override {
    if (!armed()) return;
    Frame f = currentFrame();
    std::array<Vector3, 4> p{p0, p1, p2, p3};
    Vector2 previous = to2(f.applyToPoint(p0));
    constexpr int kSegments = 32;  // fine enough to pick by
    for (int i = 1; i <= kSegments; ++i) {
      Vector2 next = to2(f.applyToPoint(bezierPoint(p, double(i) / kSegments)));
      if (segmentDistance(point_, previous, next) <= radius_) return hitIf(true);
      previous = next;
    }
  }
  void polygon(std::span<const Vector3> points) override {
    if (!armed() || points.empty()) return;
    Frame f = currentFrame();
    std::vector<Vector2> ring;
    for (Vector3 p : points) ring.push_back(to2(f.applyToPoint(p)));
    bool hit = evenOddInside(point_, ring);
    for (size_t i = 0; !hit && i < ring.size(); ++i) hit = segmentDistance(point_, ring[i], ring[(i + 1) % ring.size()]) <= radius_;
    hitIf(hit);
  }

 private:
  static Vector2 to2(Vector3 v) { return {v.x, v.y}; }
  bool armed() const { return active_ && !inactive_; }
  void hitIf(bool hit) {
    if (hit) picked = PickedHandle{module_, geometryId_};
  }

  Vector2 point_;
  double radius_;
  ModuleId module_ = 0;
  bool active_ = false, inactive_ = false;
  int geometryId_ = 0;
};

}  // namespace

std::optional<PickedHandle> pickHandle(const Scene& scene, Vector2 point, double radius) {
  Picker picker(point, radius);
  replay(scene.frame, picker);
  return picker.picked;
}

}  // namespace deco
