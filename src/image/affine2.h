// Affine2: a 2D affine map, x' = xx x + xy y + x0, y' = yx x + yy y + y0 (cairo_matrix_t's
// layout): how a placed image's pixel space maps to its target's pixel space.
#pragma once

#include <optional>

namespace deco {

struct Affine2 {
  double xx = 1, yx = 0, xy = 0, yy = 1, x0 = 0, y0 = 0;

  // Nullopt when singular or not finite.
  std::optional<Affine2> inverse() const;
  bool operator==(const Affine2&) const = default;
};

}  // namespace deco
