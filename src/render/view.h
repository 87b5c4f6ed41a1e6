// View: how a Scene's window (scene units) maps onto an output image (pixels), shared by the
// SVG, PNG and PDF targets.
//
// Conventions:
// - Output pixels have their origin at the top-left corner, x to the right and y down (as SVG
//   and Cairo do); the image is width × height pixels (PDF: points).
// - The window is OutputOptions::window when the host gives one (deco run --window), else the
//   scene's sceneBBox if the scriptal set one (and it is finite), else the
//   bounds of what the DisplayList draws (bounds.h; handles only with `handles`). Only x and y count; z is projected away. A window of
//   zero width and height (or none at all: an empty scene) becomes the unit box centred on its
//   point (the origin for an empty scene); a window of zero width or zero height becomes a
//   square.
// - The window is scaled uniformly (aspect ratio kept) to the largest size that fits inside the
//   image less `margin` pixels on every side, and centred there.
// - yUp (the default, as in the paper's listings, e.g. setSceneBBox(-5, 5, 0, 10) for a tree
//   growing upwards): scene y points up the image. yUp = false: scene y points down the image,
//   as in Flash stage and Photoshop document coordinates. x always points right.
// - Sizes: width and height 0 take the longer side as 800 pixels; one of them 0 is derived
//   from the other so that the drawing area has the window's aspect ratio (rounded, never
//   leaving it empty). No side may exceed kMaxOutputSide (the raster targets have a smaller limit).
#pragma once

#include <optional>

#include "core/frame.h"
#include "render/bounds.h"
#include "render/display_list.h"
#include "render/render_api.h"
#include "render/scene.h"

namespace deco {

// The camera of a 3D scene (render/camera.h says what the angles mean); plan: draw it as a 2D
// scene is drawn, z projected away.
constexpr double kDefaultAzimuth = 35, kDefaultElevation = 30;
struct ViewAngles {
  double azimuth = kDefaultAzimuth, elevation = kDefaultElevation;  // degrees
  std::optional<double> distance{};  // scene units from the scene box's centre; none: fitted
  bool plan = false;
};

struct OutputOptions {
  int width = 0, height = 0;               // pixels; 0 = derived, see above
  double margin = 0;                       // pixels on each side
  std::optional<Color> background{};       // none = transparent
  bool yUp = true;                         // scene y points up (false: down)
  bool handles = false;                    // draw handles (render/display_list.h) too
  ViewAngles view{};                       // a 3D scene's camera (render/scene3d.h says which are 3D)
  std::optional<Bounds2> window{};         // the part of a 2D scene to draw; none: as the scene says
};

constexpr int kMaxOutputSide = 1'000'000;

class View {
 public:
  // Throws std::invalid_argument for a negative size or margin, a margin that leaves no
  // drawing area, a side over kMaxOutputSide, or a background component outside [0, 1].
  View(Bounds2 window, const OutputOptions& options);
  // The view of `scene` as described above.
  static View fit(const DisplayList& shown, const OutputOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  double scale() const { return scale_; }  // output pixels per scene unit
  // Scene coordinates → output pixels (x and y of the result; z is ignored).
  const Frame& toOutput() const { return toOutput_; }
  Vector2 toPixel(Vector3 scene) const { return toOutput_.applyToPoint(scene).xy(); }

 private:
  int width_ = 0, height_ = 0;
  double scale_ = 1;
  Frame toOutput_;
};

}  // namespace deco
