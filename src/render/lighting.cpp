#include "render/lighting.h"

#include <cmath>

#include "render/display_list.h"
#include "render/state_tracking_api.h"

namespace deco {

void FaceMaterials::set(MaterialFace face, const std::optional<Material>& m) {
  if (face != MaterialFace::Back) front = m;
  if (face != MaterialFace::Front) back = m;
}

Material faceMaterial(const FaceMaterials& materials, MaterialFace face, Color fill) {
  const std::optional<Material>& own = face == MaterialFace::Back ? materials.back : materials.front;
  if (own) return *own;
  Material m;
  if (fill.a > 0) {
    m.ambient = m.diffuse = fill;
    m.specular = {0, 0, 0, 1};
  }
  return m;
}

std::optional<SceneLight> placeLight(const Light& light, const Frame& ctm) {
  Vector3 local{light.position.x, light.position.y, light.position.z};
  if (!light.directional()) {
    Vector3 p = ctm.applyToPoint(local / light.position.w);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return std::nullopt;
    return SceneLight{light, p};
  }
  Vector3 d = ctm.applyToVector(local);
  double length = d.length();
  if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
  return SceneLight{light, d / length};
}

namespace {

class LightCollector final : public StateTrackingAPI {
 public:
  void light(int index, const Light& light) override {
    if (index >= 0 && index < kMaxLights) lights[static_cast<size_t>(index)] = placeLight(light, state_.ctm());
  }
  SceneLights lights;
};

}  // namespace

SceneLights sceneLights(const Scene& scene) {
  LightCollector collector;
  DisplayList(scene).draw(collector, {.handles = true});
  return collector.lights;
}

}  // namespace deco
