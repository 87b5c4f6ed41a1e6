#include "core/segment.h"

#include <algorithm>

namespace deco {

double segmentDistanceSquared(Vector2 p, Vector2 a, Vector2 b) {
  Vector2 d = b - a;
  double len2 = d.lengthSquared();
  double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + d * t)).lengthSquared();
}

}  // namespace deco
