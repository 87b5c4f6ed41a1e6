#include "render/scene3d.h"

#include <cmath>
#include <map>

#include "render/in_place_instances.h"
#include "render/state_tracking_api.h"

namespace deco {
namespace {


void add(Box3& box, Vector3 p, bool& any) {
  if (!any) {
    box = {p, p};
    any = true;
    return;
  }
  box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y), std::min(box.min.z, p.z)};
  box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y), std::max(box.max.z, p.z)};
}

// The RenderAPI that collects a Scene3D from the DisplayList's calls.
class Scene3DCollector final : public StateTrackingAPI {
 public:
  Scene3DCollector(const Scene& scene, Scene3D& out) : instances_(scene.instances), out_(out) {}

  void polygon(std::span<const Vector3> points) override {
    corners_.clear();
    for (Vector3 p : points) {
      Vector3 q = state_.ctm().applyToPoint(p);
      if (!isFinite(q)) return;
      note(q);
      corners_.push_back(q);
    }
    if (corners_.size() < 3) return;
    Vector3 normal = newellNormal(corners_);
    double length = normal.length();
    if (!(length > 0) || !std::isfinite(length)) return;
    normal = normal / length;
    uint32_t materials = materialsOf(state_.style());
    for (size_t i = 1; i + 1 < corners_.size(); ++i)
      out_.triangles.push_back({{corners_[0], corners_[i], corners_[i + 1]}, {normal, normal, normal}, materials});
  }

  void line(Vector3 a, Vector3 b) override {
    Vector3 p = state_.ctm().applyToPoint(a), q = state_.ctm().applyToPoint(b);
    if (!isFinite(p) || !isFinite(q)) return;
    note(p);
    note(q);
    const Style& style = state_.style();
    if (style.stroke.a > 0 && style.lineWidth > 0) out_.segments.push_back({p, q, style.stroke});
  }

  void point(Vector3 p) override { note(state_.ctm().applyToPoint(p)); }
  void circle(Vector3 center, double) override {
    note(state_.ctm().applyToPoint(center));
    notePlane();
  }
  void arc(double, double) override { notePlane(); }
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double, double) override {
    for (Vector3 p : {p0, p1, p2, p3}) note(state_.ctm().applyToPoint(p));
  }

  void drawInstance(const std::string& id) override { instances_.draw(id, state_, *this); }

 private:
  // A point drawn: off the z = 0 plane, the scene is 3D.
  void note(Vector3 p) {
    if (p.z != 0 && std::isfinite(p.z)) out_.is3D = true;
  }
  // The local xy plane, drawn in: tilted or lifted off z = 0, the scene is 3D.
  void notePlane() {
    const Frame& f = state_.ctm();
    if (f.position.z != 0 || f.right.z != 0 || f.heading.z != 0) out_.is3D = true;
  }

  uint32_t materialsOf(const Style& style) {
    FaceMaterials m{kDefaultMaterial, kDefaultMaterial};
    if (style.fill.a > 0) {
      Color c{style.fill.r, style.fill.g, style.fill.b, 1};
      m.front.ambient = m.front.diffuse = c;
      m.back = m.front;
    }
    if (!out_.materials.empty() && out_.materials.back() == m) return static_cast<uint32_t>(out_.materials.size() - 1);
    auto [it, added] = index_.try_emplace(key(m), static_cast<uint32_t>(out_.materials.size()));
    if (added) out_.materials.push_back(m);
    return it->second;
  }
  using Key = std::array<double, 26>;
  static Key key(const FaceMaterials& m) {
    Key k{};
    size_t i = 0;
    for (const Material* face : {&m.front, &m.back}) {
      for (const Color* c : {&face->ambient, &face->diffuse, &face->specular})
        for (double v : {c->r, c->g, c->b, c->a}) k[i++] = v;
      k[i++] = face->shininess;
    }
    return k;
  }

  InPlaceInstances instances_;
  Scene3D& out_;
  std::vector<Vector3> corners_;
  std::map<Key, uint32_t> index_;
};

}  // namespace

std::vector<Light> defaultLights() {
  Light key;
  key.fromEye = true;
  key.position = Vector3{-0.45, 0.6, 1}.normalized();
  key.diffuse = {0.85, 0.85, 0.82, 1};
  key.specular = {0.6, 0.6, 0.6, 1};
  Light fill;
  fill.fromEye = true;
  fill.position = Vector3{0.8, -0.2, 0.5}.normalized();
  fill.diffuse = {0.25, 0.26, 0.3, 1};
  fill.specular = {0, 0, 0, 1};
  return {key, fill};
}

Scene3D collectScene3D(const DisplayList& shown, const DisplayOptions& options) {
  Scene3D out;
  Scene3DCollector collector(shown.scene(), out);
  shown.draw(collector, options);
  const std::optional<SceneBBox>& box = shown.scene().sceneBBox;
  if (box && box->min.z < box->max.z) out.is3D = true;
  bool any = false;
  for (const Triangle3& t : out.triangles)
    for (Vector3 p : t.corners) add(out.bounds, p, any);
  for (const Segment3& s : out.segments) {
    add(out.bounds, s.a, any);
    add(out.bounds, s.b, any);
  }
  if (!any) out.bounds = {{1, 1, 1}, {-1, -1, -1}};  // empty
  out.lights = defaultLights();
  return out;
}

Camera cameraOf(const Scene3D& scene, const Scene& recorded, const OutputOptions& options) {
  const std::optional<SceneBBox>& box = recorded.sceneBBox;
  if (box && box->min.z < box->max.z) return Camera({box->min, box->max}, options.view, options);
  return Camera(scene.bounds, options.view, options, [&scene](const std::function<void(Vector3)>& see) {
    for (const Triangle3& t : scene.triangles)
      for (Vector3 p : t.corners) see(p);
    for (const Segment3& s : scene.segments) {
      see(s.a);
      see(s.b);
    }
  });
}

Vector3 newellNormal(std::span<const Vector3> corners) {
  Vector3 n;
  for (size_t i = 0; i < corners.size(); ++i) {
    Vector3 a = corners[i], b = corners[(i + 1) % corners.size()];
    n = n + Vector3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  return n;
}

}  // namespace deco
