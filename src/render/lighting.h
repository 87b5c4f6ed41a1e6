// Lighting: OpenGL's fixed-function lighting equation (Blinn-Phong, as glLight and glMaterial
// define it), shared by the projected SVG and PDF (render/projected_target.h, once per triangle)
// and the shaded PNG (render/gl_target.cpp's fragment shader is its twin, per pixel):
//
//   colour = kSceneAmbient × ambient
//          + Σ lights: light.ambient × ambient + max(N·L, 0) light.diffuse × diffuse
//                      + (N·L > 0 ? max(N·H, 0)^shininess : 0) light.specular × specular
//
// clamped to [0, 1]; N is the unit normal on the side seen (the back face's normal is the
// front's reversed), L the unit vector towards the light (a directional light's position is
// that direction), H the unit half-way vector between L and the direction to the eye.
#pragma once

#include <span>
#include <vector>

#include "render/camera.h"
#include "render/scene3d.h"

namespace deco {

// A light in scene coordinates (Light::fromEye resolved against a camera).
struct SceneLight {
  bool directional = true;
  Vector3 position;
  Color ambient, diffuse, specular;
};

std::vector<SceneLight> placeLights(std::span<const Light> lights, const Camera& camera);

// The colour (opaque) of a point with unit normal `normal` on the side seen from `eye`.
Color shade(const Material& material, Vector3 normal, Vector3 point, Vector3 eye, std::span<const SceneLight> lights);

}  // namespace deco
