// The cubic Bézier kernel: every piece of code that evaluates, cuts or bounds a cubic uses these.
// A cubic is its four control points p[0..3] (Vector2 or Vector3), parameter t in [0, 1].
// - bezierBlossom(p, u, v, w): the polar form — de Casteljau's algorithm with the parameters
//   u, v, w at its three levels. It is symmetric in u, v, w and bezierBlossom(p, t, t, t) is the
//   point at t.
// - bezierPoint(p, t): the point at t (de Casteljau, so the end points are exact).
// - bezierDerivative(p, t), bezierSecondDerivative(p, t): B'(t) = 3 (f(t,t,1) - f(t,t,0)) and
//   B''(t) = 6 (f(t,1,1) - 2 f(t,0,1) + f(t,0,0)), from the blossom.
// - bezierPart(p, s, t): the control points of the part [s, t] (s > t runs backwards):
//   f(s,s,s), f(s,s,t), f(s,t,t), f(t,t,t); the part traces exactly the points of the whole.
// - bezierBounds(p): the tight axis-aligned box of the 2D curve: the end points and the points
//   where a coordinate has an extremum inside (0, 1).
#pragma once

#include <array>

#include "core/vector.h"

namespace deco {

template <class P>
P bezierBlossom(const std::array<P, 4>& p, double u, double v, double w) {
  auto lerp = [](P a, P b, double t) { return a + (b - a) * t; };
  P a = lerp(p[0], p[1], u), b = lerp(p[1], p[2], u), c = lerp(p[2], p[3], u);
  return lerp(lerp(a, b, v), lerp(b, c, v), w);
}

template <class P>
P bezierPoint(const std::array<P, 4>& p, double t) {
  return bezierBlossom(p, t, t, t);
}

template <class P>
P bezierDerivative(const std::array<P, 4>& p, double t) {
  return (bezierBlossom(p, t, t, 1.0) - bezierBlossom(p, t, t, 0.0)) * 3.0;
}

template <class P>
P bezierSecondDerivative(const std::array<P, 4>& p, double t) {
  return (bezierBlossom(p, t, 1.0, 1.0) - bezierBlossom(p, t, 0.0, 1.0) * 2.0 + bezierBlossom(p, t, 0.0, 0.0)) * 6.0;
}

template <class P>
std::array<P, 4> bezierPart(const std::array<P, 4>& p, double s, double t) {
  return {bezierBlossom(p, s, s, s), bezierBlossom(p, s, s, t), bezierBlossom(p, s, t, t),
          bezierBlossom(p, t, t, t)};
}

struct BezierBox {
  Vector2 min, max;
};

BezierBox bezierBounds(const std::array<Vector2, 4>& p);

}  // namespace deco
