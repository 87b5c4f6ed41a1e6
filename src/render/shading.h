// Shading: OpenGL's fixed-function lighting equation (Blinn-Phong, as glLight and glMaterial
// define it; render/lighting.h holds the lights and materials), shared by the projected SVG and
// PDF (render/projected_target.h, once per triangle) and the shaded PNG (render/gl_target.cpp's
// fragment shader is its twin, per pixel):
//
//   colour = emission + kSceneAmbient × ambient
//          + Σ lights: attenuation × (light.ambient × ambient + max(N·L, 0) light.diffuse × diffuse
//                      + (N·L > 0 ? max(N·H, 0)^shininess : 0) light.specular × specular)
//
// clamped to [0, 1]; N is the unit normal on the side seen (the back face's normal is the
// front's reversed), L the unit vector towards the light, H the unit half-way vector between L
// and the direction to the eye; a point light's attenuation is 1 / (c + l d + q d²) at distance
// d, a directional light's 1.
//
// A scene that sets no light is lit by kDefaultLights, placed relative to the eye so that they
// move with the camera: a key light above left of it and a weaker fill light from the right.
#pragma once

#include <span>
#include <vector>

#include "render/camera.h"
#include "render/scene3d.h"

namespace deco {

// The equation above as GLSL ES 3: the uniforms of the lights (lightCount, then per light
// lightPosition — w = 0: the unit direction towards a directional light —, lightAmbient,
// lightDiffuse, lightSpecular, lightAttenuation; kMaxLights of each) and sceneAmbient, and
// vec3 lit(point, unit normal on the side seen, unit vector towards the eye, ambient, diffuse,
// specular, emission, shininess). The shaded PNG's fragment shader (render/gl_target.cpp) and the
// studio's 3D view (apps/studio/web/lighting-glsl.js, generated from it) both call it.
// A shader that knows its lights when it is compiled may #define, before this text, LIGHT_COUNT
// (their number, a constant) and LIGHT_IS_POINT(i) (a constant expression: whether light i is a
// point light); else they are the uniforms' lightCount and lightPosition[i].w != 0. The equation
// is the same; with constants the compiler unrolls the loop and drops the untaken branches
// (llvmpipe runs a loop bounded by a uniform several times slower).
extern const char* const kLightingGlsl;

// The ambient light of the whole scene (OpenGL's light model ambient).
inline constexpr Color kSceneAmbient{0.2, 0.2, 0.2, 1};

// The lights `scene` is seen in through `camera`: its own, or the default lights placed at the eye.
std::vector<SceneLight> lightsSeen(const Scene3D& scene, const Camera& camera);

// The colour (opaque) of a point with unit normal `normal` on the side seen from `eye`.
Color shade(const Material& material, Vector3 normal, Vector3 point, Vector3 eye, std::span<const SceneLight> lights);

}  // namespace deco
