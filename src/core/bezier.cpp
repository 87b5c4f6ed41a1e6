#include "core/bezier.h"

#include <algorithm>
#include <cmath>

namespace deco {

BezierBox bezierBounds(const std::array<Vector2, 4>& p) {
  BezierBox box{p[0], p[0]};
  auto add = [&](Vector2 q) {
    box.min = {std::min(box.min.x, q.x), std::min(box.min.y, q.y)};
    box.max = {std::max(box.max.x, q.x), std::max(box.max.y, q.y)};
  };
  add(p[3]);
  // A coordinate has its extrema at the roots of the derivative a t² + b t + c, solved in the
  // cancellation-free form.
  for (double Vector2::*axis : {&Vector2::x, &Vector2::y}) {
    double p0 = p[0].*axis, p1 = p[1].*axis, p2 = p[2].*axis, p3 = p[3].*axis;
    double a = -p0 + 3 * p1 - 3 * p2 + p3, b = 2 * (p0 - 2 * p1 + p2), c = p1 - p0;
    auto addAt = [&](double t) {
      if (t > 0 && t < 1) add(bezierPoint(p, t));
    };
    if (a == 0) {
      if (b != 0) addAt(-c / b);
      continue;
    }
    double discriminant = b * b - 4 * a * c;
    if (discriminant < 0) continue;
    double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    addAt(q / a);
    if (q != 0) addAt(c / q);
  }
  return box;
}

}  // namespace deco
