// Fitting cubic Béziers to a polyline within a tolerance: the smoothing of the Stroke
// environment's path (env/stroke_environment.h). The method is Schneider's ("An algorithm for
// automatically fitting digitized curves", Graphics Gems, 1990): chord-length parameters, a
// least-squares cubic with the end tangents fixed, a few Newton steps on the parameters, and a
// split at the worst point (with the tangent there from its two neighbours) while any point is
// further than `tolerance` from the curve.
//
// fitBeziers(points, tolerance) → the cubics, end to end (each starts where the previous one
// ends), tangent-continuous at the joints, from the first point to the last. Consecutive
// repeated points count once. Each point lies within `tolerance` of the curve (at its fitted
// parameter); tolerance 0 makes the curve pass through every point. Throws
// std::invalid_argument when fewer than two distinct points remain, a point is not finite or
// the tolerance is not a finite number ≥ 0.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/vector.h"

namespace deco {

using Cubic2 = std::array<Vector2, 4>;

std::vector<Cubic2> fitBeziers(std::span<const Vector2> points, double tolerance);

}  // namespace deco
