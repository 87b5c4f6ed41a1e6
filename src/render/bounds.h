// Bounds: the axis-aligned box around a Scene's geometry in scene coordinates (x and y, the
// plane every 2D target projects onto), used to fit the view when the scriptal set no
// sceneBBox. Every primitive is measured under its current transform, instances by replaying
// their definitions in place. Lines, points, polygons and Béziers are exact (a Bézier's box
// comes from the roots of its derivative, not its control hull); circles are exact under a
// similarity and arcs nearly so (their cubic approximation strays by under 0.03 % of the
// radius). Line widths are output pixels and so are not included: leave a margin for them. An
// image counts as its transformed rectangle (from the scene's ImageLibrary, or the one given
// with recorded calls; without one an image throws std::out_of_range).
#pragma once

#include <algorithm>
#include <limits>

#include "core/vector.h"
#include "render/display_list.h"
#include "render/scene.h"

namespace deco {

struct Bounds2 {
  Vector2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vector2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  bool empty() const { return !(min.x <= max.x && min.y <= max.y); }
  void add(Vector2 p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y)};
  }
};

// Empty when the scene draws nothing. Throws CommandStreamError for a malformed scene.
Bounds2 geometryBounds(const Scene& scene);
// Of what `shown` draws with `options` (render/display_list.h).
Bounds2 geometryBounds(const DisplayList& shown, const DisplayOptions& options);
// The same for recorded calls on their own: instances they define are measured in place, ones
// they only draw (defined elsewhere) are not; images are measured from `images`.
Bounds2 geometryBounds(const CommandList& calls, const ImageLibrary* images = nullptr);
Bounds2 geometryBounds(std::span<const double> calls, std::span<const std::string> strings,
                       std::span<const MeshRef> meshes, const ImageLibrary* images = nullptr);

}  // namespace deco
