// Lights and materials (paper Appendix D: setLight, setMaterial), as OpenGL's fixed-function
// pipeline has them. "By default, the rendering is not shaded …; you can switch to shaded mode by
// setting a light": a scene with a light is shaded, one without is drawn in its stroke and fill
// colours. Both arrive as RenderAPI calls (RenderAPI::light, RenderAPI::material) and are
// recorded in the CommandList (Op::Light, Op::Material):
//
// - A Light is the scene's, not a primitive's: the last light call of each index in a frame holds
//   for the whole frame, whatever the draw order (sceneLights gathers them), and its position or
//   direction is taken under the transform current at the call. Indices run 0 … kMaxLights - 1.
//   Lights set inside an instance definition are not seen.
// - A Material is style, like the fill colour: it holds for the meshes (and polygons) drawn after
//   it, per face (front: the side the normals point to, back: the other), and is part of the
//   RenderState that a display-list entry starts from. A face with no material set takes
//   faceMaterial's fallback: the fill colour when it is visible, else OpenGL's default grey.
#pragma once

#include <array>
#include <optional>

#include "core/frame.h"
#include "core/vector.h"
#include "render/color.h"

namespace deco {

struct Scene;

inline constexpr int kMaxLights = 8;  // OpenGL's GL_MAX_LIGHTS

struct Light {
  // OpenGL's GL_POSITION: w = 0 a directional light shining from direction (x, y, z) towards the
  // origin (the sun); w = 1 a point light at (x, y, z).
  Vector4 position{0, 0, 1, 0};
  Color ambient{0, 0, 0, 1}, diffuse{1, 1, 1, 1}, specular{1, 1, 1, 1};  // alpha unused
  Vector3 attenuation{1, 0, 0};  // constant, linear, quadratic: point lights fade by 1 / (c + l d + q d²)
  bool directional() const { return position.w == 0; }
  bool operator==(const Light&) const = default;
};

// OpenGL's defaults (glMaterial).
struct Material {
  Color ambient{0.2, 0.2, 0.2, 1}, diffuse{0.8, 0.8, 0.8, 1}, specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
  double shininess = 0;  // the specular exponent, 0 … 128
  bool operator==(const Material&) const = default;
};

// The operand of setMaterial (also k::Front, k::Back, k::FrontAndBack in JS).
enum class MaterialFace : int { Front = 0, Back = 1, FrontAndBack = 2 };

// The materials a style holds (none until setMaterial).
struct FaceMaterials {
  std::optional<Material> front, back;
  void set(MaterialFace face, const std::optional<Material>& m);
  bool operator==(const FaceMaterials&) const = default;
};

// The material a face is drawn with: its own, or the fallback made of `fill` (ambient and diffuse
// the fill colour, no specular) when the fill is visible, else Material{}.
Material faceMaterial(const FaceMaterials& materials, MaterialFace face, Color fill);

// A light as a target draws it: its position (w = 1) or the direction it shines from (w = 0, unit
// length) in scene coordinates.
struct SceneLight {
  Light light;
  Vector3 where;
};
using SceneLights = std::array<std::optional<SceneLight>, kMaxLights>;

// The light's position or direction under `ctm`; a direction that maps to zero or is not finite
// gives nullopt.
std::optional<SceneLight> placeLight(const Light& light, const Frame& ctm);

// The lights of `scene`'s frame as above (display-list order, handles included). Throws
// CommandStreamError for a malformed scene.
SceneLights sceneLights(const Scene& scene);

}  // namespace deco
