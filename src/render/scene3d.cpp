#include "render/scene3d.h"

#include <cmath>
#include <map>
#include <optional>

#include "render/in_place_instances.h"
#include "render/normals.h"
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
  Scene3DCollector(const Scene& scene, Scene3D& out, Scene3DUse use) : instances_(scene.instances), out_(out), use_(use) {}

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
    uint32_t materials = materialsOf();
    for (size_t i = 1; i + 1 < corners_.size(); ++i)
      addTriangle({{corners_[0], corners_[i], corners_[i + 1]}, {normal, normal, normal}, materials});
  }

  void mesh(const MeshView& mesh) override {
    out_.is3D = true;
    const Frame& ctm = state_.ctm();
    Frame inverse = ctm.inverse();
    uint32_t materials = materialsOf();
    for (size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
      Triangle3 triangle{.materials = materials};
      bool finite = true;
      for (size_t c = 0; c < 3; ++c) {
        uint32_t i = mesh.triangles[t + c];
        triangle.corners[c] = ctm.applyToPoint(mesh.positions[i]);
        triangle.normals[c] = transformNormal(inverse, mesh.normals[i]);
        finite = finite && isFinite(triangle.corners[c]) && isFinite(triangle.normals[c]);
      }
      if (finite) addTriangle(triangle);
    }
  }

  void line(Vector3 a, Vector3 b) override {
    Vector3 p = state_.ctm().applyToPoint(a), q = state_.ctm().applyToPoint(b);
    if (!isFinite(p) || !isFinite(q)) return;
    const Style& style = state_.style();
    if (style.stroke.a > 0 && style.lineWidth > 0) out_.segments.push_back({p, q, style.stroke});
  }

  void drawInstance(const std::string& id) override { instances_.draw(id, state_, *this); }

 private:
  void addTriangle(const Triangle3& t) {
    if (use_ == Scene3DUse::Projected) {
      out_.triangles.push_back(t);
      return;
    }
    for (size_t k = 0; k < 3; ++k) {
      Vector3 p = t.corners[k], n = t.normals[k];
      out_.vertices.push_back({{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)},
                               {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)},
                               t.materials});
      out_.corners.push_back(p);
    }
  }
  // A surface's corner: off the z = 0 plane, the scene is 3D.
  void note(Vector3 p) {
    if (p.z != 0 && std::isfinite(p.z)) out_.is3D = true;
  }
  // The current style's materials (render/lighting.h faceMaterial), numbered; the last style's
  // number again while the fill and materials stay the same.
  uint32_t materialsOf() {
    const Style& style = state_.style();
    if (last_ && last_->fill == style.fill && last_->materials == style.materials) return lastMaterials_;
    last_ = style;
    lastMaterials_ = numberedMaterials(style);
    return lastMaterials_;
  }
  uint32_t numberedMaterials(const Style& style) {
    SurfaceMaterials m = surfaceMaterials(style);
    if (!out_.materials.empty() && out_.materials.back() == m) return static_cast<uint32_t>(out_.materials.size() - 1);
    auto [it, added] = index_.try_emplace(key(m), static_cast<uint32_t>(out_.materials.size()));
    if (added) out_.materials.push_back(m);
    return it->second;
  }
  using Key = std::array<double, 34>;
  static Key key(const SurfaceMaterials& m) {
    Key k{};
    size_t i = 0;
    for (const Material* face : {&m.front, &m.back}) {
      for (const Color* c : {&face->ambient, &face->diffuse, &face->specular, &face->emission})
        for (double v : {c->r, c->g, c->b, c->a}) k[i++] = v;
      k[i++] = face->shininess;
    }
    return k;
  }

  InPlaceInstances instances_;
  Scene3D& out_;
  Scene3DUse use_;
  std::vector<Vector3> corners_;
  std::map<Key, uint32_t> index_;
  std::optional<Style> last_;  // the style materialsOf numbered last
  uint32_t lastMaterials_ = 0;
};

// Whether `calls` hold a mesh or a polygon corner, transform or translation off z = 0 (or are cut
// short). A transform whose right, heading and position lie in the plane keeps the plane z = 0 in
// itself, and so does their product: every corner drawn there has z = 0 exactly (or NaN).
bool leavesThePlane(std::span<const double> calls) {
  for (size_t at = 0; at < calls.size();) {
    const double* c = &calls[at];
    if (!(c[0] >= 1 && c[0] <= kLastOp)) return true;
    auto op = static_cast<Op>(static_cast<int>(c[0]));
    if (op == Op::Mesh) return true;
    size_t length = boundedCommandLength(calls, at);
    bool whole = op == Op::Polygon ? length >= 2 && static_cast<double>(length) == 2 + 3 * c[1]
                                   : length == commandLength(calls, at);
    if (!whole) return true;
    switch (op) {
      case Op::Polygon:
        for (size_t z = 4; z < length; z += 3)
          if (c[z] != 0) return true;
        break;
      case Op::MultMatrix:
        if (c[3] != 0 || c[6] != 0 || c[12] != 0) return true;  // right.z, heading.z, position.z
        break;
      case Op::Translate:
        if (c[3] != 0) return true;
        break;
      default: break;
    }
    at += length;
  }
  return false;
}

// The triangles of the polygons and meshes in `list` (instances drawn from it not counted).
size_t triangleCount(const CommandList& list) {
  std::span<const double> calls = list.data;
  size_t count = 0;
  for (size_t at = 0; at < calls.size(); at += boundedCommandLength(calls, at)) {
    auto op = static_cast<Op>(static_cast<int>(calls[at]));
    if (at + 1 >= calls.size()) break;
    double n = calls[at + 1];
    if (op == Op::Polygon && n > 2 && n < static_cast<double>(calls.size())) count += static_cast<size_t>(n - 2);
    if (op == Op::Mesh && n >= 0 && n < static_cast<double>(list.meshes.size()))
      count += list.meshes[static_cast<size_t>(n)]->triangles.size() / 3;
  }
  return count;
}

// Calls `see` with each corner of the triangles and each end of the segments, in their order.
template <class See>
void forEachPoint(const Scene3D& scene, const See& see) {
  for (const Triangle3& t : scene.triangles)
    for (Vector3 p : t.corners) see(p);
  for (Vector3 p : scene.corners) see(p);
  for (const Segment3& s : scene.segments) {
    see(s.a);
    see(s.b);
  }
}

}  // namespace

SurfaceMaterials surfaceMaterials(const Style& style) {
  Color fill{style.fill.r, style.fill.g, style.fill.b, style.fill.a > 0 ? 1.0 : 0.0};  // drawn opaque
  return {faceMaterial(style.materials, MaterialFace::Front, fill), faceMaterial(style.materials, MaterialFace::Back, fill)};
}

bool mayBe3D(const Scene& scene) {
  const std::optional<SceneBBox>& box = scene.sceneBBox;
  if (box && box->min.z < box->max.z) return true;
  if (leavesThePlane(scene.frame.data)) return true;
  for (const auto& [id, definition] : scene.instances)
    if (leavesThePlane(definition.data)) return true;
  return false;
}

Scene3D collectScene3D(const DisplayList& shown, const DisplayOptions& options, Scene3DUse use) {
  Scene3D out;
  size_t triangles = triangleCount(shown.scene().frame);
  if (use == Scene3DUse::Projected) {
    out.triangles.reserve(triangles);
  } else {
    out.vertices.reserve(3 * triangles);
    out.corners.reserve(3 * triangles);
  }
  Scene3DCollector collector(shown.scene(), out, use);
  shown.draw(collector, options);
  const std::optional<SceneBBox>& box = shown.scene().sceneBBox;
  if (box && box->min.z < box->max.z) out.is3D = true;
  bool any = false;
  forEachPoint(out, [&](Vector3 p) { add(out.bounds, p, any); });
  if (!any) out.bounds = {{1, 1, 1}, {-1, -1, -1}};  // empty
  for (const std::optional<SceneLight>& light : sceneLights(shown.scene()))
    if (light) out.lights.push_back(*light);
  return out;
}

Camera cameraOf(const Scene3D& scene, const Scene& recorded, const OutputOptions& options) {
  const std::optional<SceneBBox>& box = recorded.sceneBBox;
  if (box && box->min.z < box->max.z) return Camera({box->min, box->max}, options.view, options);
  return Camera(scene.bounds, options.view, options,
                [&scene](const std::function<void(Vector3)>& see) { forEachPoint(scene, see); });
}

}  // namespace deco
