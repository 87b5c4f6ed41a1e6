#include "render/lighting.h"

#include <algorithm>
#include <cmath>

namespace deco {

std::vector<SceneLight> placeLights(std::span<const Light> lights, const Camera& camera) {
  std::vector<SceneLight> placed;
  for (const Light& l : lights) {
    Vector3 p = l.position;
    if (l.fromEye) {
      Vector3 along = camera.right() * p.x + camera.up() * p.y - camera.forward() * p.z;
      p = l.directional ? along : camera.eye() + along;
    }
    placed.push_back({l.directional, p, l.ambient, l.diffuse, l.specular});
  }
  return placed;
}

Color shade(const Material& m, Vector3 normal, Vector3 point, Vector3 eye, std::span<const SceneLight> lights) {
  double r = kSceneAmbient.r * m.ambient.r, g = kSceneAmbient.g * m.ambient.g, b = kSceneAmbient.b * m.ambient.b;
  Vector3 toEye = (eye - point).normalized();
  for (const SceneLight& l : lights) {
    Vector3 toLight = (l.directional ? l.position : l.position - point).normalized();
    double diffuse = std::max(normal.dot(toLight), 0.0);
    double specular = 0;
    if (diffuse > 0) specular = std::pow(std::max(normal.dot((toLight + toEye).normalized()), 0.0), m.shininess);
    r += l.ambient.r * m.ambient.r + diffuse * l.diffuse.r * m.diffuse.r + specular * l.specular.r * m.specular.r;
    g += l.ambient.g * m.ambient.g + diffuse * l.diffuse.g * m.diffuse.g + specular * l.specular.g * m.specular.g;
    b += l.ambient.b * m.ambient.b + diffuse * l.diffuse.b * m.diffuse.b + specular * l.specular.b * m.specular.b;
  }
  return {std::clamp(r, 0.0, 1.0), std::clamp(g, 0.0, 1.0), std::clamp(b, 0.0, 1.0), 1};
}

}  // namespace deco
