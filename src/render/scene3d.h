// Scene3D: what a Scene shows in 3D, as the shaded PNG (render/gl_target.h) and the projected
// SVG and PDF (render/projected_target.h) draw it: triangles with normals and front and back
// materials, line segments, the lights, and the box the camera (render/camera.h) fits.
//
// Which scenes are 3D: a scene is drawn in 3D when it has a surface off the z = 0 plane (a
// polygon with a corner at z ≠ 0 in scene coordinates: current transform × point), or any mesh
// (RenderAPI::mesh), or when the scriptal gave Engine.setSceneBBox a z range (six arguments,
// minz < maxz). Lines, circles and the other outlines do not make a scene 3D by themselves (a 2D
// drawing may lift a line off the plane; its z is projected away): a scene of lines only is drawn
// in 3D when its setSceneBBox has a z range. Every other scene is 2D and goes to the 2D targets
// as before.
// What a 3D scene draws (from the DisplayList, in its order, handles only with `handles`;
// instances in place, render/in_place_instances.h):
// - each polygon as a fan of triangles from its first corner (right for convex polygons), with
//   the polygon's normal (Newell's method, right hand on the winding: the front face is the one
//   whose corners turn counter-clockwise as seen) at every corner; each mesh (RenderAPI::mesh)
//   as its triangles with their normals under the transform. Their materials are the style's
//   (setMaterial), else the fill colour when it has one (drawn opaque), else OpenGL's default
//   grey (render/lighting.h faceMaterial). A polygon or triangle with a corner that is not finite,
//   or a polygon with no area, is left out. A mesh makes the scene 3D.
// - each line as a segment in its stroke colour (unlit), when the stroke is visible.
// - Circles, points, arcs, Béziers and images are 2D drawing: they are not part of a 3D view.
// - Lights: the scene's (setLight); when it sets none, the default lights of render/shading.h
//   (a key light above left of the eye and a weaker fill light from the right, moving with it).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/huge_pages.h"
#include "core/vector.h"
#include "render/camera.h"
#include "render/display_list.h"
#include "render/lighting.h"
#include "render/render_api.h"

namespace deco {

// The materials of a triangle's two sides (render/lighting.h faceMaterial: the style's own, or
// the fill colour's fallback).
struct SurfaceMaterials {
  Material front, back;
  bool operator==(const SurfaceMaterials&) const = default;
};

// The materials the surfaces drawn in `style` get.
SurfaceMaterials surfaceMaterials(const Style& style);

struct Triangle3 {
  std::array<Vector3, 3> corners, normals;
  uint32_t materials = 0;  // index into Scene3D::materials
};

// A triangle's corner as the shaded PNG draws it: OpenGL's vertex attributes (render/gl_target.h).
struct ShadedVertex {
  float position[3], normal[3];
  uint32_t material;  // index into Scene3D::materials
};

// The arrays a big scene fills, in huge pages (core/huge_pages.h).
template <class T>
using SceneArray = std::vector<T, HugePageAllocator<T>>;

// What a Scene3D's surfaces are collected for: the projected SVG and PDF, whose digits are the
// doubles of Triangle3, or the shaded PNG, which draws floats: its triangles go straight into
// the vertices OpenGL reads (three a triangle), with their corners in doubles for the camera's
// fit (cameraOf), and no Triangle3.
enum class Scene3DUse { Projected, Shaded };

struct Segment3 {
  Vector3 a, b;
  Color color;
};

struct Scene3D {
  bool is3D = false;
  SceneArray<Triangle3> triangles;   // Scene3DUse::Projected
  SceneArray<ShadedVertex> vertices;  // Scene3DUse::Shaded: three a triangle
  SceneArray<Vector3> corners;        // Scene3DUse::Shaded: the vertices' positions as collected
  std::vector<Segment3> segments;
  std::vector<SurfaceMaterials> materials;
  std::vector<SceneLight> lights;  // the scene's (render/lighting.h sceneLights); empty: none set
  Box3 bounds{};              // of what it draws; see cameraOf

  size_t triangleCount() const { return triangles.size() + vertices.size() / 3; }
};

// The cheap check made before collectScene3D, one scan of the recorded numbers without drawing:
// false when `scene` is certainly 2D — no mesh, no setSceneBBox z range, and every polygon corner
// and every transform (multMatrix's right, heading and position; translate) in the plane z = 0, in
// the frame and in every instance definition, so that no polygon can leave it; true when it may be
// 3D (collectScene3D decides) or the scene is malformed (collectScene3D reports it).
bool mayBe3D(const Scene& scene);

// Throws CommandStreamError for a malformed scene.
Scene3D collectScene3D(const DisplayList& shown, const DisplayOptions& options, Scene3DUse use = Scene3DUse::Projected);

// The camera of `scene` (render/camera.h) with options.view: about the scene's sceneBBox, fitting
// its corners, when it has a z range; else about the drawn geometry's bounds, fitting every corner
// drawn (a flat sceneBBox frames 2D pictures and does not count in 3D).
Camera cameraOf(const Scene3D& scene, const Scene& recorded, const OutputOptions& options);

}  // namespace deco
