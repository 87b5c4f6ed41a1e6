#include "core/polygon.h"

#include "core/segment.h"

namespace deco {

bool evenOddInside(Vector2 p, std::span<const Vector2> ring) {
  bool inside = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    Vector2 a = ring[j], b = ring[i];
    if ((a.y > p.y) == (b.y > p.y)) continue;
    double o = orientation(a, b, p);
    if (b.y > a.y ? o > 0 : o < 0) inside = !inside;
  }
  return inside;
}

bool evenOddInside(Vector2 p, std::span<const std::vector<Vector2>> rings) {
  bool inside = false;
  for (const std::vector<Vector2>& ring : rings) inside ^= evenOddInside(p, ring);
  return inside;
}

}  // namespace deco
