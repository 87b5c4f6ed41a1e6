#include "render/obj_target.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "core/shortest_number.h"
#include "render/display_list.h"
#include "render/in_place_instances.h"
#include "render/normals.h"
#include "render/state_tracking_api.h"

namespace deco {
namespace {

// A point as the bits of its coordinates, -0 counted as 0.
struct PointKey {
  uint64_t bits[3];
  bool operator==(const PointKey&) const = default;
};
struct PointKeyHash {
  size_t operator()(const PointKey& k) const {
    uint64_t h = k.bits[0] * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ k.bits[1]) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 31) ^ k.bits[2]) * 0x94D049BB133111EBull;
    return static_cast<size_t>(h ^ (h >> 32));
  }
};

PointKey keyOf(Vector3 p) {
  PointKey k;
  const double c[3] = {p.x + 0.0, p.y + 0.0, p.z + 0.0};  // -0 + 0 is +0
  for (int i = 0; i < 3; ++i) std::memcpy(&k.bits[i], &c[i], sizeof(double));
  return k;
}

// Numbered points, shared when equal.
class PointTable {
 public:
  uint32_t index(Vector3 p) {
    auto [it, added] = indices_.try_emplace(keyOf(p), static_cast<uint32_t>(points_.size() + 1));
    if (added) points_.push_back(p);
    return it->second;
  }
  const std::vector<Vector3>& points() const { return points_; }

 private:
  std::unordered_map<PointKey, uint32_t, PointKeyHash> indices_;
  std::vector<Vector3> points_;
};

struct Face {
  std::vector<uint32_t> vertices{};
  std::vector<uint32_t> normals{};  // per corner; empty: none
  uint32_t material = 0;          // index into the collector's materials()
};

// The RenderAPI that collects the faces (the rest is ignored): it tracks the transform and draws
// instances in place.
class ObjCollector final : public StateTrackingAPI {
 public:
  ObjCollector(const std::map<std::string, CommandList>& instances, bool normals)
      : instances_(instances), normals_(normals) {}

  void polygon(std::span<const Vector3> points) override {
    Face face{.material = materialIndex()};
    std::vector<Vector3> corners;
    for (Vector3 p : points) {
      Vector3 q = state_.ctm().applyToPoint(p);
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return;
      uint32_t v = vertices_.index(q);
      if (!face.vertices.empty() && face.vertices.back() == v) continue;
      face.vertices.push_back(v);
      corners.push_back(q);
    }
    while (face.vertices.size() > 1 && face.vertices.back() == face.vertices.front()) {
      face.vertices.pop_back();
      corners.pop_back();
    }
    if (face.vertices.size() < 3) return;
    if (normals_) {
      if (std::optional<Vector3> n = polygonNormal(corners)) face.normals.assign(face.vertices.size(), normalTable_.index(*n));
    }
    faces_.push_back(std::move(face));
  }

  void drawInstance(const std::string& id) override { instances_.draw(id, state_, *this); }

  // Each triangle a face with its corners' normals; a triangle with a corner that is not finite,
  // or with two corners merged, is none.
  void mesh(const MeshView& mesh) override {
    const Frame& ctm = state_.ctm();
    Frame inverse = ctm.inverse();
    uint32_t material = materialIndex();
    for (size_t t = 0; t < mesh.triangles.size(); t += 3) {
      Face face{.material = material};
      for (size_t c = 0; c < 3; ++c) {
        uint32_t i = mesh.triangles[t + c];
        Vector3 q = ctm.applyToPoint(mesh.positions[i]);
        Vector3 n = transformNormal(inverse, mesh.normals[i]);
        if (!std::isfinite(q.x + q.y + q.z + n.x + n.y + n.z)) return;
        face.vertices.push_back(vertices_.index(q));
        face.normals.push_back(normalTable_.index(n));
      }
      const auto& v = face.vertices;
      if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
      faces_.push_back(std::move(face));
    }
  }

  void material(MaterialFace face, const std::optional<Material>& m) override {
    StateTrackingAPI::material(face, m);
    materialsSet_ = materialsSet_ || m.has_value();
  }

  const PointTable& vertices() const { return vertices_; }
  const PointTable& normals() const { return normalTable_; }
  const std::vector<Face>& faces() const { return faces_; }
  const std::vector<Material>& materials() const { return materials_; }
  bool materialsSet() const { return materialsSet_; }

 private:
  // The front material of the current style (render/lighting.h faceMaterial), numbered.
  uint32_t materialIndex() {
    Material m = faceMaterial(state_.style().materials, MaterialFace::Front, state_.style().fill);
    auto found = std::find(materials_.begin(), materials_.end(), m);
    if (found != materials_.end()) return static_cast<uint32_t>(found - materials_.begin());
    materials_.push_back(m);
    return static_cast<uint32_t>(materials_.size() - 1);
  }

  InPlaceInstances instances_;
  bool normals_;
  PointTable vertices_, normalTable_;
  std::vector<Face> faces_;
  std::vector<Material> materials_;
  bool materialsSet_ = false;
};

void appendPoints(std::string& out, const char* tag, const std::vector<Vector3>& points) {
  for (const Vector3& p : points) {
    out += tag;
    for (double c : {p.x, p.y, p.z}) {
      out += ' ';
      appendShortest(out, c);
    }
    out += '\n';
  }
}

void appendColor(std::string& out, const char* tag, const Color& c) {
  out += tag;
  for (double v : {c.r, c.g, c.b}) {
    out += ' ';
    appendShortest(out, v);
  }
  out += '\n';
}

std::string materialName(uint32_t i) { return "material" + std::to_string(i); }

std::string mtlText(const std::vector<Material>& materials) {
  std::string out = "# OpenDeco MTL export: " + std::to_string(materials.size()) + " materials\n";
  for (uint32_t i = 0; i < materials.size(); ++i) {
    const Material& m = materials[i];
    out += "newmtl " + materialName(i) + "\n";
    appendColor(out, "Ka", m.ambient);
    appendColor(out, "Kd", m.diffuse);
    appendColor(out, "Ks", m.specular);
    appendColor(out, "Ke", m.emission);
    out += "Ns ";
    appendShortest(out, m.shininess);
    out += "\nd ";
    appendShortest(out, m.diffuse.a);
    out += "\nillum 2\n";
  }
  return out;
}

}  // namespace

ObjFiles renderObjFiles(const Scene& scene, const ObjOptions& options) {
  ObjCollector collector(scene.instances, options.normals);
  DisplayList(scene).draw(collector, {.handles = options.handles});
  bool materials = collector.materialsSet() && !options.materialLibrary.empty();

  std::string out = "# OpenDeco OBJ export: " + std::to_string(collector.vertices().points().size()) +
                    " vertices, " + std::to_string(collector.faces().size()) + " faces\n";
  if (materials) out += "mtllib " + options.materialLibrary + "\n";
  appendPoints(out, "v", collector.vertices().points());
  appendPoints(out, "vn", collector.normals().points());
  uint32_t current = UINT32_MAX;
  for (const Face& face : collector.faces()) {
    if (materials && face.material != current) {
      current = face.material;
      out += "usemtl " + materialName(current) + "\n";
    }
    out += 'f';
    for (const uint32_t& v : face.vertices) {
      out += ' ';
      out += std::to_string(v);
        if (!face.normals.empty()) {
        out += "//";
        out += std::to_string(face.normals[&v - face.vertices.data()]);
      }
    }
    out += '\n';
  }
  return {std::move(out), materials ? mtlText(collector.materials()) : std::string()};
}

std::string renderObj(const Scene& scene, const ObjOptions& options) { return renderObjFiles(scene, options).obj; }

}  // namespace deco
