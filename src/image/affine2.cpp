#include "image/affine2.h"

#include <cmath>

namespace deco {

std::optional<Affine2> Affine2::inverse() const {
  double det = xx * yy - xy * yx;
  if (!(std::isfinite(det) && det != 0 && std::isfinite(x0) && std::isfinite(y0))) return std::nullopt;
  double id = 1 / det;
  Affine2 r{yy * id, -yx * id, -xy * id, xx * id, 0, 0};
  r.x0 = -(r.xx * x0 + r.xy * y0);
  r.y0 = -(r.yx * x0 + r.yy * y0);
  if (!(std::isfinite(r.xx) && std::isfinite(r.xy) && std::isfinite(r.yx) && std::isfinite(r.yy) &&
        std::isfinite(r.x0) && std::isfinite(r.y0)))
    return std::nullopt;
  return r;
}

}  // namespace deco
