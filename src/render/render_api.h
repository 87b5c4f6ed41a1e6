// RenderAPI: the interface through which modules stream geometry to a target (paper Section 7,
// Appendix D). Coordinates are local to the current transform; every implementation (recorder,
// SVG/Cairo targets, environments) receives the same calls. The scriptal-facing forms
// (Line(frame), Circle(point, r), Bezier(frame1, frame2) …) are normalised to these in the JS
// prelude, so targets see one form per primitive.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "core/frame.h"
#include "core/module_id.h"
#include "core/vector.h"
#include "render/color.h"
#include "render/lighting.h"
#include "render/stored_mesh.h"

namespace deco {

// A triangle mesh (RenderAPI::mesh) in local coordinates: per vertex a position and a unit
// normal; `triangles` indexes the vertices three at a time, counter-clockwise seen from the
// front (the side the normals point to). Every index is below positions.size(), and normals has
// as many entries as positions. `stored`, if set, is the mesh of the mesh store these spans show
// (render/stored_mesh.h): a target that keeps calls keeps a reference to it instead of a copy.
struct MeshView {
  std::span<const Vector3> positions, normals;
  std::span<const uint32_t> triangles;
  MeshRef stored = nullptr;
  size_t triangleCount() const { return triangles.size() / 3; }
};

// The view of a stored mesh.
inline MeshView viewOf(const MeshRef& mesh) { return {mesh->positions, mesh->normals, mesh->triangles, mesh}; }

// A mesh normal `n` drawn under a transform whose inverse is `inverse`: n by the inverse
// transpose of the transform's linear part, unit length (zero when that has no length).
inline Vector3 transformNormal(const Frame& inverse, Vector3 n) {
  Vector3 m{inverse.right.dot(n), inverse.heading.dot(n), inverse.up.dot(n)};
  double length = m.length();
  return length > 0 ? m / length : Vector3{};
}

class RenderAPI {
 public:
  virtual ~RenderAPI() = default;

  // Primitives (local coordinates).
  virtual void line(Vector3 a, Vector3 b) = 0;
  virtual void circle(Vector3 center, double radius) = 0;
  virtual void point(Vector3 p) = 0;
  virtual void polygon(std::span<const Vector3> points) = 0;
  // Starts at the origin heading along +y, centre at (radius, 0) (paper Appendix D), so a
  // positive angle bends towards +x: clockwise about the centre when y points up.
  virtual void arc(double radius, double degrees) = 0;
  // The part [mint, maxt] of the cubic Bézier p0 p1 p2 p3.
  virtual void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) = 0;

  // Draws image `id` of the run's ImageLibrary (render/image_library.h) with its top-left pixel
  // corner at the local origin, one pixel per local unit, pixel columns along local +x and rows
  // along local +y (upright in a y-down scene). The fill colour tints it and it composites onto
  // what is below as render/image_blending.h says (kpsColorBlendMode, kpsPatternBlendMode).
  // A target that cannot draw images draws nothing.
  virtual void image(uint32_t id) { (void)id; }
  // A triangle mesh (generalized cylinders: RenderAPI.genCylinder, paper Appendix G). A target
  // that cannot draw meshes draws nothing.
  virtual void mesh(const MeshView& mesh) { (void)mesh; }

  // Transform state. setFrame in the paper multiplies, so it is multMatrix here.
  virtual void multMatrix(const Frame& f) = 0;
  // Moves the origin by `v` along the axes of the current frame's parent (unrotated,
  // unscaled); the default expresses that as a local translation.
  virtual void translate(Vector3 v) {
    multMatrix(Frame::translation(currentFrame().inverse().applyToVector(v)));
  }
  virtual void loadIdentity() = 0;
  virtual void pushMatrix() = 0;
  virtual void popMatrix() = 0;
  virtual Frame currentFrame() const = 0;

  // Style.
  virtual void color(ColorKind kind, Color c) = 0;
  virtual void lineWidth(double width) = 0;
  virtual void setParameter(int key, double value) { (void)key, (void)value; }
  // Light `index` (0 … kMaxLights - 1) and the material of the faces drawn from now on
  // (render/lighting.h says how each holds).
  virtual void light(int index, const Light& light) { (void)index, (void)light; }
  // nullopt: no material (faceMaterial's fallback) from now on.
  virtual void material(MaterialFace face, const std::optional<Material>& material) { (void)face, (void)material; }

  // Instances (paper Section 7.2): the calls between beginInstance and endInstance define the
  // instance and also draw it once; drawInstance draws a defined one at the current transform.
  virtual void beginInstance(const std::string& id) = 0;
  virtual void endInstance() = 0;
  virtual void drawInstance(const std::string& id) = 0;

  // A target that stores calls may take recorded ones (CommandList encoding; string operands
  // index `table`, mesh operands `meshes`) as they are; false means it did not, and the caller
  // replays them instead.
  virtual bool appendCalls(std::span<const double> calls, std::span<const std::string> table,
                           std::span<const MeshRef> meshes) {
    (void)calls, (void)table, (void)meshes;
    return false;
  }

  // Grouping by module, sent by the engine around each module's render (paper Section 7.3).
  virtual void beginModule(ModuleId id) { (void)id; }
  virtual void endModule() {}
};

}  // namespace deco
