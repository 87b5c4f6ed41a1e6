// "Is this transform a similarity": a 2D linear map whose columns x and y (the images of the
// unit axes) are orthogonal and of equal length — rotation and uniform scale, perhaps with a
// reflection — maps circles to circles, so targets and environments keep a circle exact under
// it instead of drawing or flattening an ellipse. The one tolerance: both |x|² - |y|² and x · y
// within kSimilarityTolerance × (|x|² + |y|²), loose enough for frames composed of many
// rotations (whose rounding error grows with each) and tight enough that no visible ellipse
// passes (a relative axis difference of ~1e-9). The zero map is a similarity (of scale 0).
#pragma once

#include <cmath>

#include "core/vector.h"

namespace deco {

inline constexpr double kSimilarityTolerance = 1e-9;

inline bool isSimilarity(Vector2 x, Vector2 y) {
  double xx = x.lengthSquared(), yy = y.lengthSquared(), tolerance = kSimilarityTolerance * (xx + yy);
  return std::abs(xx - yy) <= tolerance && std::abs(x.dot(y)) <= tolerance;
}

}  // namespace deco
