#include "core/arc.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deco {

namespace {
constexpr double kQuarter = std::numbers::pi / 2;
}

double arcSweep(double degrees) { return std::clamp(degrees, -360.0, 360.0) * std::numbers::pi / 180; }

Vector2 arcPoint(double radius, double angle) {
  return {radius * (1 - std::cos(angle)), radius * std::sin(angle)};
}

std::vector<ArcCubic> arcCubics(double radius, double degrees) {
  double sweep = arcSweep(degrees);
  int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / kQuarter - 1e-9)));
  double step = sweep / pieces, k = 4.0 / 3.0 * std::tan(step / 4);
  // The derivative of arcPoint with respect to the angle.
  auto tangent = [&](double t) { return Vector2{radius * std::sin(t), radius * std::cos(t)}; };
  std::vector<ArcCubic> out;
  out.reserve(pieces);
  for (int i = 0; i < pieces; ++i) {
    double t0 = i * step, t1 = (i + 1) * step;
    out.push_back({arcPoint(radius, t0) + tangent(t0) * k, arcPoint(radius, t1) - tangent(t1) * k,
                   arcPoint(radius, t1)});
  }
  return out;
}

double arcChordAngle(double radius, double tolerance) {
  double r = std::abs(radius);
  double step = tolerance >= r ? kQuarter : 2 * std::acos(1 - tolerance / r);
  return std::min(step, kQuarter);
}

std::vector<Vector2> arcPolyline(double radius, double degrees, int segments) {
  double sweep = arcSweep(degrees);
  std::vector<Vector2> out;
  out.reserve(segments + 1);
  for (int i = 0; i <= segments; ++i) out.push_back(arcPoint(radius, sweep * i / segments));
  return out;
}

}  // namespace deco
