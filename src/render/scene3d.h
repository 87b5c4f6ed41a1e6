// Scene3D: what a Scene shows in 3D, as the shaded PNG (render/gl_target.h) and the projected
// SVG and PDF (render/projected_target.h) draw it: triangles with normals and front and back
// materials, line segments, the lights, and the box the camera (render/camera.h) fits.
//
// Which scenes are 3D: a scene is drawn in 3D when any primitive it shows has a corner off the
// z = 0 plane in scene coordinates (current transform × point; a circle or arc whose plane is
// not z = 0), or the scriptal gave Engine.setSceneBBox a z range (six arguments, minz < maxz).
// Every other scene is 2D and goes to the 2D targets as before.
//
// What a 3D scene draws (from the DisplayList, in its order, handles only with `handles`;
// instances in place, render/in_place_instances.h):
// - each polygon as a fan of triangles from its first corner (right for convex polygons), with
//   the polygon's normal (Newell's method, right hand on the winding: the front face is the one
//   whose corners turn counter-clockwise as seen) at every corner; its materials are the fill
//   colour as ambient and diffuse colour when it has one (alpha above 0; drawn opaque), else
//   kDefaultMaterial, on both faces. A polygon with a corner that is not finite, or with no area,
//   is left out.
// - each line as a segment in its stroke colour (unlit), when the stroke is visible.
// - Circles, points, arcs, Béziers and images are 2D drawing: they are not part of a 3D view.
// - Lights: kDefaultLights (a key light above left of the eye and a weaker fill light from the
//   right, both moving with the eye) when the scene sets none.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vector.h"
#include "render/camera.h"
#include "render/display_list.h"
#include "render/render_api.h"

namespace deco {

// OpenGL's material (glMaterial): colours times the lights' colours, Blinn-Phong highlights.
struct Material {
  Color ambient{0.8, 0.8, 0.8, 1}, diffuse{0.8, 0.8, 0.8, 1}, specular{0, 0, 0, 1};
  double shininess = 0;  // 0..128
  bool operator==(const Material&) const = default;
};

struct FaceMaterials {
  Material front, back;
  bool operator==(const FaceMaterials&) const = default;
};

inline constexpr Material kDefaultMaterial{{0.75, 0.75, 0.75, 1}, {0.75, 0.75, 0.75, 1}, {0.25, 0.25, 0.25, 1}, 24};

// OpenGL's light (glLight): directional (position is the direction towards the light) or a
// point light; with `fromEye` the position is in the eye's frame (x right, y up, z towards the
// viewer), so the light moves with the camera (a head light).
struct Light {
  bool directional = true;
  Vector3 position{0, 0, 1};
  Color ambient{0, 0, 0, 1}, diffuse{1, 1, 1, 1}, specular{1, 1, 1, 1};
  bool fromEye = false;
};

// The ambient light of the whole scene (OpenGL's light model ambient).
inline constexpr Color kSceneAmbient{0.2, 0.2, 0.2, 1};

std::vector<Light> defaultLights();

struct Triangle3 {
  std::array<Vector3, 3> corners, normals;
  uint32_t materials = 0;  // index into Scene3D::materials
};

struct Segment3 {
  Vector3 a, b;
  Color color;
};

struct Scene3D {
  bool is3D = false;
  std::vector<Triangle3> triangles;
  std::vector<Segment3> segments;
  std::vector<FaceMaterials> materials;
  std::vector<Light> lights;  // never empty: defaultLights() when the scene sets none
  Box3 bounds{};              // of what it draws; see cameraOf
};

// Throws CommandStreamError for a malformed scene.
Scene3D collectScene3D(const DisplayList& shown, const DisplayOptions& options);

// The camera of `scene` (render/camera.h) with options.view: about the scene's sceneBBox, fitting
// its corners, when it has a z range; else about the drawn geometry's bounds, fitting every corner
// drawn (a flat sceneBBox frames 2D pictures and does not count in 3D).
Camera cameraOf(const Scene3D& scene, const Scene& recorded, const OutputOptions& options);

// Newell's normal of a polygon, not normalised (twice its area long; right hand on the winding).
Vector3 newellNormal(std::span<const Vector3> corners);

}  // namespace deco
