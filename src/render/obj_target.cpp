#include "render/obj_target.h"

#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "core/shortest_number.h"
#include "render/display_list.h"
#include "render/in_place_instances.h"
#include "render/scene3d.h"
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
  std::vector<uint32_t> vertices;
  uint32_t normal = 0;  // 0: none
};

// The RenderAPI that collects the faces (the rest is ignored): it tracks the transform and draws
// instances in place.
class ObjCollector final : public StateTrackingAPI {
 public:
  ObjCollector(const std::map<std::string, CommandList>& instances, bool normals)
      : instances_(instances), normals_(normals) {}

  void polygon(std::span<const Vector3> points) override {
    Face face;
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
      Vector3 newell = newellNormal(corners);
      double length = newell.length();
      if (length > 0 && std::isfinite(length)) face.normal = normalTable_.index(newell / length);
    }
    faces_.push_back(std::move(face));
  }

  void drawInstance(const std::string& id) override { instances_.draw(id, state_, *this); }

  const PointTable& vertices() const { return vertices_; }
  const PointTable& normals() const { return normalTable_; }
  const std::vector<Face>& faces() const { return faces_; }

 private:
  InPlaceInstances instances_;
  bool normals_;
  PointTable vertices_, normalTable_;
  std::vector<Face> faces_;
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

}  // namespace

std::string renderObj(const Scene& scene, const ObjOptions& options) {
  ObjCollector collector(scene.instances, options.normals);
  DisplayList(scene).draw(collector, {.handles = options.handles});

  std::string out = "# OpenDeco OBJ export: " + std::to_string(collector.vertices().points().size()) +
                    " vertices, " + std::to_string(collector.faces().size()) + " faces\n";
  appendPoints(out, "v", collector.vertices().points());
  appendPoints(out, "vn", collector.normals().points());
  for (const Face& face : collector.faces()) {
    out += 'f';
    for (uint32_t v : face.vertices) {
      out += ' ';
      out += std::to_string(v);
      if (face.normal) {
        out += "//";
        out += std::to_string(face.normal);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace deco
