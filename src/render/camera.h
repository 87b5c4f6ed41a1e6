// Camera: how a 3D scene is seen by the shaded PNG (render/gl_target.h) and the projected SVG
// and PDF (render/projected_target.h): a perspective eye on a sphere around the scene's box,
// looking at its centre, with scene y up (paper Appendix B's frames, y up for 3D).
//
// Conventions:
// - ViewAngles: azimuth is degrees about the y axis from +z towards +x, elevation degrees above
//   the xz plane (±90: straight down / up), distance scene units from the box's centre. Azimuth 0,
//   elevation 0 looks along -z with y up and x to the right: the 2D targets' picture, in
//   perspective. The default is kDefaultAzimuth, kDefaultElevation: a three-quarter view from
//   the front right, above.
// - The picture's right is the azimuth's right, (cos az, 0, -sin az), whatever the elevation, so
//   ±90 (where "up" and the line of sight coincide) is no special case: looking straight down,
//   -z is at the top of the picture for azimuth 0.
// - The scene box is the scene's sceneBBox when the scriptal gave it a z range (the six-argument
//   Engine.setSceneBBox with minz < maxz), else the bounds of the geometry (render/scene3d.h:
//   cameraOf); an empty or non-finite box is the unit cube around the origin.
// - Without a distance, the eye is just far enough (kFieldOfView) for the sphere around the box,
//   and the window is what `fit` visits as seen (the points drawn, when the box is their
//   bounds), or without it the box's eight corners: the picture fits the scene, as the 2D view
//   does. With a distance the window is the field of view, kFieldOfView across, so a
//   larger distance shows the scene smaller (a dolly). A distance inside the box puts the eye
//   among the geometry: what is behind the eye or nearer than nearPlane() is clipped away.
// - The window is mapped onto the output by View (render/view.h: the size rules, margin), y up.
// - Throws std::invalid_argument for non-finite angles, an elevation outside [-90, 90], a
//   distance that is not positive and finite.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>

#include "core/vector.h"
#include "render/view.h"

namespace deco {

constexpr double kFieldOfView = 30;  // degrees

struct Box3 {
  Vector3 min, max;
};

// The projection of a point: pixel x, y (top-left origin, as View) and its distance in front of
// the eye along the line of sight (negative: behind it).
struct Projected {
  Vector2 pixel;
  double depth;
};

// Calls its argument with each point to fit into the picture (all inside the box).
using PointVisitor = std::function<void(const std::function<void(Vector3)>&)>;

class Camera {
 public:
  Camera(const Box3& scene, const ViewAngles& angles, const OutputOptions& options, const PointVisitor& fit = {});

  int width() const { return view_.width(); }
  int height() const { return view_.height(); }
  Vector3 eye() const { return eye_; }
  // Unit vectors of the eye's frame in scene coordinates: right, up (both in the picture) and
  // forward (the line of sight).
  Vector3 right() const { return right_; }
  Vector3 up() const { return up_; }
  Vector3 forward() const { return forward_; }
  double nearPlane() const { return near_; }
  double farPlane() const { return far_; }

  Projected project(Vector3 scene) const;
  // The OpenGL clip matrix (column-major) that puts scene points where project() does, with
  // depths nearPlane()..farPlane() onto -1..1.
  std::array<float, 16> clipMatrix() const;

 private:
  View view_{Bounds2{}, OutputOptions{}};
  Vector3 eye_, right_, up_, forward_;
  double near_ = 1, far_ = 2;
};

// "AZIMUTH,ELEVATION[,DISTANCE]" (degrees, degrees, scene units) or "plan" (the 2D picture: z
// projected away). Throws std::invalid_argument naming `option` and the rule.
ViewAngles parseViewAngles(const std::string& text, const std::string& option = "--view");

}  // namespace deco
