// Flattening of curves into polylines for the collision environment: the caller turns each
// pair of consecutive points into a Segment. Both functions take the primitive in local
// coordinates and the local-to-world frame, and return world-coordinate (xy) points whose
// polyline stays within `tolerance` world units of the curve (for the arc under a non-uniform
// frame, conservatively so: the local tolerance is divided by the Frobenius norm of the frame's
// xy block, which bounds its stretch). At most kMaxFlattenSegments segments are produced; a
// curve needing more is approximated more coarsely.
// Conventions follow the RenderAPI (paper Appendix D; see render/path_canvas.h):
// - flattenBezier: the part [mint, maxt] (each clamped to [0, 1]) of the cubic p0 p1 p2 p3;
//   mint > maxt runs backwards.
// - flattenArc(radius, degrees): starts at the origin heading +y with centre (radius, 0), the
//   origin turned by -angle about the centre, so a positive angle (and radius) bends towards
//   +x; radius × angle < 0 leaves along -y. Sweeps beyond ±360° are clamped to ±360°.
// Non-finite input or a tolerance that is not > 0 throws std::invalid_argument.
#pragma once

#include <vector>

#include "core/frame.h"
#include "core/vector.h"

namespace deco {

inline constexpr int kMaxFlattenSegments = 10000;

std::vector<Vector2> flattenBezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint,
                                   double maxt, double tolerance,
                                   const Frame& toWorld = Frame::identity());

std::vector<Vector2> flattenArc(double radius, double degrees, double tolerance,
                                const Frame& toWorld = Frame::identity());

}  // namespace deco
