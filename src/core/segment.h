// Points against line segments, for the pickers, the collision shapes and the largest empty
// circle.
// - orientation(a, b, c): twice the signed area of the triangle a b c, (b - a) × (c - a):
//   > 0 when c lies left of the directed line a→b (counter-clockwise with y up), 0 on it.
// - segmentDistanceSquared(p, a, b): the squared distance from p to the closed segment a b
//   (a point when a == b).
#pragma once

#include "core/vector.h"

namespace deco {

inline double orientation(Vector2 a, Vector2 b, Vector2 c) { return (b - a).cross(c - a); }

double segmentDistanceSquared(Vector2 p, Vector2 a, Vector2 b);

}  // namespace deco
