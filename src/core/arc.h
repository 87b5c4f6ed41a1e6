// The arc kernel: the RenderAPI's Arc(radius, degrees) (render/render_api.h, paper Appendix D)
// as cubics and as polylines, for every target and environment that draws or flattens arcs.
// Convention: the arc starts at the origin heading +y with its centre at (radius, 0); the point
// at angle a is the origin turned by -a about the centre, (radius (1 - cos a), radius sin a), so
// a positive angle (and radius) bends towards +x, and radius × angle < 0 leaves along -y.
// Sweeps beyond ±360° are clamped to ±360° (arcSweep). Angles other than `degrees` are radians.
// - arcCubics: the arc as cubics of at most 90° each (control offset 4/3 tan(θ/4) along the
//   tangents); it strays from the circle by under 0.03 % of the radius.
// - arcChordAngle: the largest angle (at most 90°) whose chord strays from a circle of the given
//   radius by at most `tolerance` (the sagitta r (1 - cos(θ/2))).
// - arcPolyline: segments + 1 points on the circle, evenly spaced in angle from 0 to the sweep.
#pragma once

#include <vector>

#include "core/vector.h"

namespace deco {

// Control-point offset of a cubic approximating a quarter of the unit circle.
inline constexpr double kCircleKappa = 0.5522847498307936;

double arcSweep(double degrees);
Vector2 arcPoint(double radius, double angle);

struct ArcCubic {
  Vector2 control1, control2, end;  // the start is the previous piece's end (the first: origin)
};
std::vector<ArcCubic> arcCubics(double radius, double degrees);

double arcChordAngle(double radius, double tolerance);
std::vector<Vector2> arcPolyline(double radius, double degrees, int segments);

}  // namespace deco
