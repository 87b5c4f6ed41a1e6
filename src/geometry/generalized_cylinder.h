// Generalized cylinders (paper Appendix G, RenderAPI.genCylinder): the sweep of a contour along
// the axis between two control points (GenCylPoint), tessellated into triangle strips.
//
// - The axis is the cubic Bézier from P1's origin through P1's (0, 1, 0) and P2's (0, -1, 0) to
//   P2's origin (each in its frame). At axis parameter t the frame is interpolated: heading the
//   Bézier's tangent, up P1's and P2's unit up vectors interpolated (then made orthogonal), right
//   = heading × up, and the sizes of right and up interpolated; a contour point (x, y) lies at
//   position + x · right + y · up, so a contour is seen as drawn when looking along the axis.
// - Contours: P1's (or P2's when P1 has none; a circle of radius 1 when neither has one) at t = 0
//   and P2's (or P1's) at t = 1, interpolated point by point. P1's contour is tessellated with its
//   own counts (Curve::tessellate) into M segments; P2's too, and when that does not give M it is
//   re-tessellated evenly into M (Curve::tessellateEvenly). A contour whose first and last points
//   coincide is closed: its M points wrap around, so the sweep has no seam.
// - Profiles: P1's profiles (a profile runs from (start radius, 0) to (end radius, y); with none,
//   the straight profile from (1, 0) to (1, 1) with the default segment count) are tessellated
//   with their own counts, which must all be the same, N. Point j of a profile gives ring j's
//   place along the axis, the fraction y_j / y_N of the axis' length (the profile stretched to
//   fit it; measured on 64 chords), and the contour's scale there (its x); the contours are
//   interpolated by the same fraction. With several
//   profiles, each at a normalized distance along the contour (0 its start, 1 its end), the
//   values at a contour point are interpolated between the profiles around its distance (around
//   the seam too for a closed contour; beyond the first or last one, theirs).
// - The mesh: (N + 1) rings of M (closed) or M + 1 (open) vertices, ring j's vertex k at index
//   j × ring + k; N triangle strips, strip j from ring j to ring j + 1, two triangles per contour
//   segment, counter-clockwise seen from the side the normals point to; N × M × 2 triangles.
//   Normals: the unit cross product of the sweep's derivatives along the axis and along the
//   contour (central differences on the grid), outwards for a counter-clockwise contour; where
//   the surface collapses (a zero radius), the normal of the nearest ring that has one.
// Errors (std::invalid_argument, naming the control point or profile and the rule): a frame that
// is not finite, a contour or profile of zero length, profiles with different segment counts, a
// profile that ends at y = 0, a distance outside [0, 1] or not finite.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/frame.h"
#include "core/triangle_mesh.h"
#include "geometry/curve.h"

namespace deco {

struct CylinderProfile {
  Curve curve;
  double distance = 0;  // normalized distance along the contour
};

struct GenCylPoint {
  Frame frame;
  std::optional<Curve> contour;
  std::vector<CylinderProfile> profiles;
};

// The generalized cylinder from p1 to p2. Throws std::invalid_argument as above.
TriangleMesh generalizedCylinder(const GenCylPoint& p1, const GenCylPoint& p2);
// The same into `mesh` (its strips: N, stripTriangles: 2 M), reusing its storage (a caller that
// makes many allocates once).
void generalizedCylinder(const GenCylPoint& p1, const GenCylPoint& p2, TriangleMesh& mesh);

}  // namespace deco
