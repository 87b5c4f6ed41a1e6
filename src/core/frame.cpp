#include "core/frame.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deco {
namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// Keeps `length` but takes the direction of `v`; a zero `v` gives `fallback`.
Vector3 withLength(Vector3 v, double length, Vector3 fallback) {
  double l = v.length();
  return l > 0 ? v * (length / l) : fallback;
}

}  // namespace

Frame Frame::translation(Vector3 t) {
  Frame f;
  f.position = t;
  return f;
}

Frame Frame::scaling(Vector3 s) {
  Frame f;
  f.right = {s.x, 0, 0};
  f.heading = {0, s.y, 0};
  f.up = {0, 0, s.z};
  return f;
}

Frame Frame::rotation(double degrees, Vector3 axis) {
  Vector3 a = axis.normalized();
  double r = degrees * kRadiansPerDegree, c = std::cos(r), s = std::sin(r), t = 1 - c;
  Frame f;
  // Rodrigues' formula, column by column.
  f.right = {t * a.x * a.x + c, t * a.x * a.y + s * a.z, t * a.x * a.z - s * a.y};
  f.heading = {t * a.x * a.y - s * a.z, t * a.y * a.y + c, t * a.y * a.z + s * a.x};
  f.up = {t * a.x * a.z + s * a.y, t * a.y * a.z - s * a.x, t * a.z * a.z + c};
  return f;
}

Frame Frame::operator*(const Frame& o) const {
  Frame f;
  f.right = applyToVector(o.right);
  f.heading = applyToVector(o.heading);
  f.up = applyToVector(o.up);
  f.position = applyToPoint(o.position);
  return f;
}

Frame Frame::inverse() const {
  double det = determinant();
  if (det == 0 || !std::isfinite(det)) {
    Frame zero;
    zero.right = zero.heading = zero.up = {};
    return zero;
  }
  // Rows of the inverse of [right heading up] are the cross products divided by det.
  Vector3 r0 = heading.cross(up) / det, r1 = up.cross(right) / det, r2 = right.cross(heading) / det;
  Frame f;
  f.right = {r0.x, r1.x, r2.x};
  f.heading = {r0.y, r1.y, r2.y};
  f.up = {r0.z, r1.z, r2.z};
  f.position = -f.applyToVector(position);
  return f;
}

Vector3 Frame::toLocalCoords(Vector3 p) const { return inverse().applyToPoint(p); }

double Frame::planarScale() const { return std::sqrt(std::abs(right.xy().cross(heading.xy()))); }

void Frame::setHeading(Vector3 h) {
  Vector3 s = size();
  Vector3 H = h.normalized();
  if (H.lengthSquared() == 0) return;
  Vector3 R = H.cross(up).normalized();
  if (R.lengthSquared() == 0) R = (right - H * right.dot(H)).normalized();
  Vector3 U = R.cross(H);
  right = R * s.x;
  heading = H * s.y;
  up = U * s.z;
}

void Frame::setUp(Vector3 u) {
  Vector3 s = size();
  Vector3 U = u.normalized();
  if (U.lengthSquared() == 0) return;
  Vector3 R = heading.cross(U).normalized();
  if (R.lengthSquared() == 0) R = (right - U * right.dot(U)).normalized();
  Vector3 H = U.cross(R);
  right = R * s.x;
  heading = H * s.y;
  up = U * s.z;
}

void Frame::setRight(Vector3 r) {
  Vector3 s = size();
  Vector3 R = r.normalized();
  if (R.lengthSquared() == 0) return;
  Vector3 H = up.cross(R).normalized();
  if (H.lengthSquared() == 0) H = (heading - R * heading.dot(R)).normalized();
  Vector3 U = R.cross(H);
  right = R * s.x;
  heading = H * s.y;
  up = U * s.z;
}

void Frame::setSize(Vector3 s) {
  right = withLength(right, s.x, {s.x, 0, 0});
  heading = withLength(heading, s.y, {0, s.y, 0});
  up = withLength(up, s.z, {0, 0, s.z});
}

void Frame::rotateDeg(double degrees, Vector3 point, Vector3 axis) {
  *this = translation(point) * turn(degrees, axis) * translation(-point) * *this;
}

void Frame::rotateTowards(Vector3 point, double maxDegrees) {
  Vector3 d = point - position;
  double limit = std::abs(maxDegrees);
  // Rotates in parent coordinates about the frame's own position, so the heading turns by
  // exactly this angle whatever the frame's sizes or handedness.
  Vector3 p = position;
  if (heading.z == 0 && d.z == 0) {
    // In the plane (the paper's case): a signed angle about the parent's z axis.
    Vector2 h = heading.xy(), d2 = d.xy();
    if (h.lengthSquared() == 0 || d2.lengthSquared() == 0) return;
    double angle = std::atan2(h.cross(d2), h.dot(d2)) / kRadiansPerDegree;
    *this = rotation(std::clamp(angle, -limit, limit), {0, 0, 1}) * *this;
  } else {
    if (heading.lengthSquared() == 0 || d.lengthSquared() == 0) return;
    Vector3 axis = heading.cross(d);
    double angle = std::atan2(axis.length(), heading.dot(d)) / kRadiansPerDegree;  // 0 … 180
    if (axis.lengthSquared() == 0) {
      if (angle == 0) return;  // already heading there
      // Straight behind: turn about the frame's up axis (to its left), or its right axis when
      // up is degenerate.
      axis = heading.cross(up).lengthSquared() > 0 ? up : right;
    }
    *this = rotation(std::min(angle, limit), axis) * *this;
  }
  position = p;
}

void Frame::addToHeading(Vector2 v) {
  Vector3 h{heading.x + v.x, heading.y + v.y, heading.z};
  if (h.lengthSquared() == 0) return;
  double hl = heading.length(), rl = right.length();
  heading = withLength(h, hl, heading);
  right = withLength(heading.cross(up), rl, right);
}

}  // namespace deco
