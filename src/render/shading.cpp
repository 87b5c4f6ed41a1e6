#include "render/shading.h"

#include <algorithm>
#include <cmath>

namespace deco {
namespace {

// A directional light from `towards` in the eye's frame (x right, y up, z towards the viewer).
SceneLight eyeLight(const Camera& camera, Vector3 towards, Color diffuse, Color specular) {
  SceneLight l;
  l.light.diffuse = diffuse;
  l.light.specular = specular;
  l.where = (camera.right() * towards.x + camera.up() * towards.y - camera.forward() * towards.z).normalized();
  l.light.position = {l.where.x, l.where.y, l.where.z, 0};
  return l;
}

}  // namespace

const char* const kLightingGlsl = R"(uniform int lightCount;
uniform vec4 lightPosition[8];
#ifndef LIGHT_COUNT
#define LIGHT_COUNT lightCount
#define LIGHT_IS_POINT(i) (lightPosition[i].w != 0.0)
#endif
uniform vec3 lightAmbient[8], lightDiffuse[8], lightSpecular[8], lightAttenuation[8];
uniform vec3 sceneAmbient;
vec3 lit(vec3 p, vec3 n, vec3 toEye, vec3 ambient, vec3 diffuse, vec3 specular, vec3 emission, float shininess) {
  vec3 c = emission + sceneAmbient * ambient;
  for (int i = 0; i < LIGHT_COUNT; ++i) {
    vec3 toLight = lightPosition[i].xyz;
    float attenuation = 1.0;
    if (LIGHT_IS_POINT(i)) {
      float distance = length(toLight - p);
      toLight = normalize(toLight - p);
      vec3 a = lightAttenuation[i];
      float denominator = a.x + a.y * distance + a.z * distance * distance;
      if (denominator > 0.0) attenuation = 1.0 / denominator;
    }
    float d = max(dot(n, toLight), 0.0);
    float s = d > 0.0 ? pow(max(dot(n, normalize(toLight + toEye)), 0.0), shininess) : 0.0;
    c += attenuation * (lightAmbient[i] * ambient + d * lightDiffuse[i] * diffuse + s * lightSpecular[i] * specular);
  }
  return clamp(c, 0.0, 1.0);
}
)";
static_assert(kMaxLights == 8, "kLightingGlsl declares 8 lights");

std::vector<SceneLight> lightsSeen(const Scene3D& scene, const Camera& camera) {
  if (!scene.lights.empty()) return scene.lights;
  return {eyeLight(camera, {-0.45, 0.6, 1}, {0.85, 0.85, 0.82, 1}, {0.6, 0.6, 0.6, 1}),
          eyeLight(camera, {0.8, -0.2, 0.5}, {0.25, 0.26, 0.3, 1}, {0, 0, 0, 1})};
}

Color shade(const Material& m, Vector3 normal, Vector3 point, Vector3 eye, std::span<const SceneLight> lights) {
  double c[3] = {m.emission.r + kSceneAmbient.r * m.ambient.r, m.emission.g + kSceneAmbient.g * m.ambient.g,
                 m.emission.b + kSceneAmbient.b * m.ambient.b};
  Vector3 toEye = (eye - point).normalized();
  for (const SceneLight& sl : lights) {
    const Light& l = sl.light;
    Vector3 toLight = l.directional() ? sl.where : (sl.where - point).normalized();
    double attenuation = 1;
    if (!l.directional()) {
      double d = (sl.where - point).length();
      double denominator = l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d;
      attenuation = denominator > 0 ? 1 / denominator : 1;
    }
    double diffuse = std::max(normal.dot(toLight), 0.0);
    double specular = 0;
    if (diffuse > 0) specular = std::pow(std::max(normal.dot((toLight + toEye).normalized()), 0.0), m.shininess);
    const Color* lc[3] = {&l.ambient, &l.diffuse, &l.specular};
    const Color* mc[3] = {&m.ambient, &m.diffuse, &m.specular};
    auto channel = [](const Color& col, int k) { return k == 0 ? col.r : k == 1 ? col.g : col.b; };
    for (int k = 0; k < 3; ++k)
      c[k] += attenuation * (channel(*lc[0], k) * channel(*mc[0], k) + diffuse * channel(*lc[1], k) * channel(*mc[1], k) +
                             specular * channel(*lc[2], k) * channel(*mc[2], k));
  }
  return {std::clamp(c[0], 0.0, 1.0), std::clamp(c[1], 0.0, 1.0), std::clamp(c[2], 0.0, 1.0), 1};
}

}  // namespace deco
