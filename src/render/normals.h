// The normal of a polygon (Newell's method), shared by the OBJ and glTF targets and the 3D views; a mesh normal
// under a transform is render_api.h's transformNormal.
#pragma once

#include <cmath>
#include <optional>
#include <span>

#include "core/vector.h"

namespace deco {

// Newell's normal of the polygon through `corners`, not normalised: twice its area long, right
// hand on the winding (the 3D views test which side of a face the eye sees with it).
inline Vector3 newellNormal(std::span<const Vector3> corners) {
  Vector3 newell;
  for (size_t i = 0; i < corners.size(); ++i) {
    Vector3 a = corners[i], b = corners[(i + 1) % corners.size()];
    newell = newell + Vector3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  return newell;
}

// The unit normal of the polygon through `corners` by Newell's method (right hand on the
// winding); nullopt when it has no area (or a corner is not finite).
inline std::optional<Vector3> polygonNormal(std::span<const Vector3> corners) {
  Vector3 newell = newellNormal(corners);
  double length = newell.length();
  if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
  return newell / length;
}

}  // namespace deco
