#include "render/view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace deco {
namespace {

constexpr double kDefaultLongerSide = 800;

bool isFinite(Vector2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// `window` with the degenerate cases of the header comment replaced.
Bounds2 usableWindow(const Bounds2& window) {
  Vector2 size = window.max - window.min;
  if (window.empty() || !isFinite(window.min) || !isFinite(window.max) || !isFinite(size))
    return {{-0.5, -0.5}, {0.5, 0.5}};
  if (size.x == 0 && size.y == 0) size = {1, 1};
  else if (size.x == 0) size.x = size.y;
  else if (size.y == 0) size.y = size.x;
  Vector2 center = (window.min + window.max) / 2;
  return {center - size / 2, center + size / 2};
}

// The side of `length` pixels of drawing area plus both margins, rounded, leaving at least
// part of a pixel to draw in.
double sideFor(double length, double margins) {
  return std::max(std::round(length + margins), std::floor(margins) + 1);
}

}  // namespace

View::View(Bounds2 window, const OutputOptions& options) {
  if (options.width < 0 || options.height < 0)
    throw std::invalid_argument("output width and height must not be negative");
  if (!(options.margin >= 0) || !std::isfinite(options.margin))
    throw std::invalid_argument("output margin must be a finite number of pixels, at least 0");
  if (const std::optional<Color>& b = options.background) {
    for (double v : {b->r, b->g, b->b, b->a})
      if (!(v >= 0 && v <= 1))
        throw std::invalid_argument("background colour components must be in [0, 1]");
  }
  Bounds2 w = usableWindow(window);
  Vector2 size = w.max - w.min, center = (w.min + w.max) / 2;
  double margins = 2 * options.margin;
  double width = options.width, height = options.height;
  if (width == 0 && height == 0) (size.x >= size.y ? width : height) = kDefaultLongerSide;
  if ((width > 0 && width <= margins) || (height > 0 && height <= margins))
    throw std::invalid_argument("an output margin of " + std::to_string(options.margin) +
                                " px leaves no drawing area");
  if (height == 0) height = sideFor((width - margins) * size.y / size.x, margins);
  if (width == 0) width = sideFor((height - margins) * size.x / size.y, margins);
  if (width > kMaxOutputSide || height > kMaxOutputSide)
    throw std::invalid_argument("output size is limited to " + std::to_string(kMaxOutputSide) +
                                " px per side");
  width_ = static_cast<int>(width);
  height_ = static_cast<int>(height);
  scale_ = std::min((width - margins) / size.x, (height - margins) / size.y);
  double flip = options.yUp ? -1 : 1;
  toOutput_.right = {scale_, 0, 0};
  toOutput_.heading = {0, flip * scale_, 0};
  toOutput_.position = {width / 2 - scale_ * center.x, height / 2 - flip * scale_ * center.y, 0};
}

View View::fit(const DisplayList& shown, const OutputOptions& options) {
  if (options.window) return View(*options.window, options);
  const std::optional<SceneBBox>& box = shown.scene().sceneBBox;
  if (box && isFinite(box->min) && isFinite(box->max)) {
    Bounds2 window;
    window.add(box->min.xy());
    window.add(box->max.xy());
    return View(window, options);
  }
  return View(geometryBounds(shown, {.handles = options.handles}), options);
}

}  // namespace deco
