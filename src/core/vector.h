// Vector2, Vector3, Vector4: the value types of the scriptal API (paper Appendix C).
// Plain aggregates of doubles with the arithmetic the scriptal operators map to; the JS prelude
// (src/script/js/vector.js) defines twins with identical semantics.
#pragma once

#include <cmath>

namespace deco {

struct Vector2 {
  double x = 0, y = 0;

  constexpr Vector2 operator+(Vector2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vector2 operator-(Vector2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vector2 operator-() const { return {-x, -y}; }
  constexpr Vector2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vector2 operator/(double s) const { return {x / s, y / s}; }
  constexpr bool operator==(const Vector2&) const = default;
  constexpr double dot(Vector2 o) const { return x * o.x + y * o.y; }
  // The z component of the 3D cross product of (x, y, 0) and (o.x, o.y, 0).
  constexpr double cross(Vector2 o) const { return x * o.y - y * o.x; }
  constexpr double lengthSquared() const { return dot(*this); }
  double length() const { return std::sqrt(lengthSquared()); }
  Vector2 normalized() const {
    double l = length();
    return l > 0 ? *this / l : *this;
  }
};

struct Vector3 {
  double x = 0, y = 0, z = 0;

  constexpr Vector3 operator+(Vector3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vector3 operator-(Vector3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vector3 operator-() const { return {-x, -y, -z}; }
  constexpr Vector3 operator*(double s) const { return {x * s, y * s, z * s}; }
  constexpr Vector3 operator/(double s) const { return {x / s, y / s, z / s}; }
  constexpr bool operator==(const Vector3&) const = default;
  constexpr double dot(Vector3 o) const { return x * o.x + y * o.y + z * o.z; }
  constexpr Vector3 cross(Vector3 o) const {
    return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x};
  }
  constexpr double lengthSquared() const { return dot(*this); }
  double length() const { return std::sqrt(lengthSquared()); }
  Vector3 normalized() const {
    double l = length();
    return l > 0 ? *this / l : *this;
  }
  constexpr Vector2 xy() const { return {x, y}; }
};

struct Vector4 {
  double x = 0, y = 0, z = 0, w = 0;

  constexpr Vector4 operator+(Vector4 o) const { return {x + o.x, y + o.y, z + o.z, w + o.w}; }
  constexpr Vector4 operator-(Vector4 o) const { return {x - o.x, y - o.y, z - o.z, w - o.w}; }
  constexpr Vector4 operator-() const { return {-x, -y, -z, -w}; }
  constexpr Vector4 operator*(double s) const { return {x * s, y * s, z * s, w * s}; }
  constexpr Vector4 operator/(double s) const { return {x / s, y / s, z / s, w / s}; }
  constexpr bool operator==(const Vector4&) const = default;
  constexpr double dot(Vector4 o) const { return x * o.x + y * o.y + z * o.z + w * o.w; }
  // The cross product of the xyz parts, w = 0 (a direction).
  constexpr Vector4 cross(Vector4 o) const {
    return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x, 0};
  }
  constexpr double lengthSquared() const { return dot(*this); }
  double length() const { return std::sqrt(lengthSquared()); }
  Vector4 normalized() const {
    double l = length();
    return l > 0 ? *this / l : *this;
  }
};

constexpr Vector2 operator*(double s, Vector2 v) { return v * s; }
constexpr Vector3 operator*(double s, Vector3 v) { return v * s; }
constexpr Vector4 operator*(double s, Vector4 v) { return v * s; }

inline bool isFinite(Vector3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace deco
