#include "env/flatten.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/arc.h"
#include "core/bezier.h"

namespace deco {

namespace {

void requireFinite(std::initializer_list<double> values, const char* what) {
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + ": non-finite input");
}

void requireTolerance(double tolerance, const char* what) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw std::invalid_argument(std::string(what) + ": tolerance must be finite and > 0");
}

int segmentCount(double exact) {
  if (!(exact < kMaxFlattenSegments)) return kMaxFlattenSegments;
  return std::max(1, static_cast<int>(std::ceil(exact)));
}

}  // namespace

std::vector<Vector2> flattenBezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint,
                                   double maxt, double tolerance, const Frame& toWorld) {
  requireFinite({p0.x, p0.y, p0.z, p1.x, p1.y, p1.z, p2.x, p2.y, p2.z, p3.x, p3.y, p3.z, mint,
                 maxt},
                "flattenBezier");
  requireTolerance(tolerance, "flattenBezier");
  // Béziers are affine invariant: flatten the world-space control polygon.
  std::array<Vector2, 4> p{toWorld.applyToPoint(p0).xy(), toWorld.applyToPoint(p1).xy(),
                           toWorld.applyToPoint(p2).xy(), toWorld.applyToPoint(p3).xy()};
  double s = std::clamp(mint, 0.0, 1.0), t = std::clamp(maxt, 0.0, 1.0);
  // The chord of a parameter step h strays by at most h² max|B''| / 8, and over [s, t] the
  // second derivative is bounded by 6 max(|p0 - 2p1 + p2|, |p1 - 2p2 + p3|) (t - s)².
  double d = std::max((p[0] - p[1] * 2 + p[2]).length(), (p[1] - p[2] * 2 + p[3]).length());
  int n = segmentCount(std::abs(t - s) * std::sqrt(0.75 * d / tolerance));
  std::vector<Vector2> out;
  out.reserve(n + 1);
  for (int i = 0; i <= n; ++i) out.push_back(bezierPoint(p, s + (t - s) * i / n));
  return out;
}

std::vector<Vector2> flattenArc(double radius, double degrees, double tolerance,
                                const Frame& toWorld) {
  requireFinite({radius, degrees}, "flattenArc");
  requireTolerance(tolerance, "flattenArc");
  double stretch = std::sqrt(toWorld.right.x * toWorld.right.x + toWorld.right.y * toWorld.right.y +
                             toWorld.heading.x * toWorld.heading.x +
                             toWorld.heading.y * toWorld.heading.y);
  double local = stretch > 0 ? tolerance / stretch : tolerance;
  int n = segmentCount(std::abs(arcSweep(degrees)) / arcChordAngle(radius, local));
  std::vector<Vector2> out = arcPolyline(radius, degrees, n);
  for (Vector2& p : out) p = toWorld.applyToPoint({p.x, p.y, 0}).xy();
  return out;
}

}  // namespace deco
