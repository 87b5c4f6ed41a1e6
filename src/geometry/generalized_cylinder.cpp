#include "geometry/generalized_cylinder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/bezier.h"

namespace deco {
namespace {

bool isFinite(const Frame& f) {
  double sum = 0;
  for (Vector3 v : {f.right, f.heading, f.up, f.position}) sum += v.x + v.y + v.z;
  return std::isfinite(sum);
}

Vector3 unitOr(Vector3 v, Vector3 fallback) {
  double l = v.length();
  return l > 0 ? v / l : fallback;
}

Vector3 lerp(Vector3 a, Vector3 b, double t) { return a + (b - a) * t; }
double lerp(double a, double b, double t) { return a + (b - a) * t; }

// The axis and the frames along it.
class Axis {
 public:
  Axis(const Frame& f1, const Frame& f2)
      : bezier_{f1.position, f1.applyToPoint({0, 1, 0}), f2.applyToPoint({0, -1, 0}), f2.position},
        heading1_(unitOr(f1.heading, {0, 1, 0})), heading2_(unitOr(f2.heading, heading1_)),
        up1_(unitOr(f1.up, {0, 0, 1})), up2_(unitOr(f2.up, up1_)),
        right1_(unitOr(f1.right, {1, 0, 0})), right2_(unitOr(f2.right, right1_)),
        size1_{f1.right.length(), f1.up.length()}, size2_{f2.right.length(), f2.up.length()} {
    lengths_.push_back(0);
    Vector3 last = bezier_[0];
    for (int i = 1; i <= kChords; ++i) {
      Vector3 next = bezierPoint(bezier_, static_cast<double>(i) / kChords);
      lengths_.push_back(lengths_.back() + (next - last).length());
      last = next;
    }
  }

  // The Bézier parameter at the normalized length s along the axis (s itself when it has none).
  double parameterAt(double s) const {
    double total = lengths_.back();
    if (!(total > 0) || !std::isfinite(total)) return s;
    double at = std::clamp(s, 0.0, 1.0) * total;
    size_t i = static_cast<size_t>(std::upper_bound(lengths_.begin(), lengths_.end(), at) - lengths_.begin());
    i = std::clamp<size_t>(i, 1, kChords) - 1;
    double span = lengths_[i + 1] - lengths_[i];
    return (static_cast<double>(i) + (span > 0 ? (at - lengths_[i]) / span : 0)) / kChords;
  }

  struct At {
    Vector3 position, right, up;  // right and up scaled by the frame's sizes
  };
  At at(double t) const {
    Vector3 heading = bezierDerivative(bezier_, t);
    double hl = heading.length();
    heading = hl > 1e-12 ? heading / hl : unitOr(lerp(heading1_, heading2_, t), heading1_);
    Vector3 up = lerp(up1_, up2_, t);
    Vector3 right = heading.cross(up);
    double rl = right.length();
    if (rl > 1e-9) {
      right = right / rl;
      up = right.cross(heading);
    } else {  // up along the axis: take the interpolated right instead
      up = unitOr(lerp(right1_, right2_, t).cross(heading), up1_);
      right = heading.cross(up);
    }
    return {bezierPoint(bezier_, t), right * lerp(size1_.x, size2_.x, t), up * lerp(size1_.y, size2_.y, t)};
  }

 private:
  static constexpr int kChords = 64;
  std::array<Vector3, 4> bezier_;
  std::vector<double> lengths_;  // along the axis at t = i / kChords
  Vector3 heading1_, heading2_, up1_, up2_, right1_, right2_;
  Vector2 size1_, size2_;
};

Curve unitCircle() {
  Curve c;
  c.addCircle(1);
  return c;
}

Curve straightProfile() {
  Curve c;
  c.addLine({1, 0}, {1, 1});
  return c;
}

// A profile as the axis parameter and the scale of each ring.
struct ProfileRings {
  std::vector<double> t, scale;
};

ProfileRings ringsOf(const Curve& curve, const std::string& name) {
  if (!(curve.length() > 0)) throw std::invalid_argument(name + " has zero length");
  std::vector<Vector2> points = curve.tessellate();
  double end = points.back().y;
  if (!(end != 0) || !std::isfinite(end))
    throw std::invalid_argument(name + " ends at y = 0: a profile runs from (radius, 0) to (radius, y), y ≠ 0");
  ProfileRings rings;
  for (Vector2 p : points) {
    rings.t.push_back(p.y / end);
    rings.scale.push_back(p.x);
  }
  return rings;
}

// Where contour point k takes its profile values: between profiles lo and hi, weight w of hi.
struct ProfileBlend {
  size_t lo = 0, hi = 0;
  double w = 0;
};

ProfileBlend blendAt(const std::vector<double>& d, double at, bool closed) {
  size_t n = d.size();
  if (n == 1) return {};
  if (at >= d.front() && at <= d.back()) {
    size_t hi = static_cast<size_t>(std::upper_bound(d.begin(), d.end(), at) - d.begin());
    hi = std::min(std::max<size_t>(hi, 1), n - 1);
    double span = d[hi] - d[hi - 1];
    return {hi - 1, hi, span > 0 ? (at - d[hi - 1]) / span : 0};
  }
  if (!closed) return at < d.front() ? ProfileBlend{0, 0, 0} : ProfileBlend{n - 1, n - 1, 0};
  double span = d.front() + 1 - d.back();
  double offset = at > d.back() ? at - d.back() : at + 1 - d.back();
  return {n - 1, 0, span > 0 ? offset / span : 0};
}

const char* pointName(int i) { return i == 1 ? "the first control point" : "the second control point"; }

}  // namespace

TriangleMesh generalizedCylinder(const GenCylPoint& p1, const GenCylPoint& p2) {
  TriangleMesh mesh;
  generalizedCylinder(p1, p2, mesh);
  return mesh;
}

void generalizedCylinder(const GenCylPoint& p1, const GenCylPoint& p2, TriangleMesh& mesh) {
  for (int i : {1, 2})
    if (!isFinite((i == 1 ? p1 : p2).frame))
      throw std::invalid_argument(std::string("the frame of ") + pointName(i) + " is not finite");
  for (int i : {1, 2}) {
    const std::optional<Curve>& contour = (i == 1 ? p1 : p2).contour;
    if (contour && !(contour->length() > 0))
      throw std::invalid_argument(std::string("the contour of ") + pointName(i) + " has zero length");
  }
  const Curve circle = unitCircle();
  const Curve& c1 = p1.contour ? *p1.contour : p2.contour ? *p2.contour : circle;
  const Curve& c2 = p2.contour ? *p2.contour : c1;

  // Contours.
  std::vector<Vector2> a = c1.tessellate();
  int m = static_cast<int>(a.size()) - 1;
  std::vector<Vector2> b = c2.segmentCount() == m ? c2.tessellate() : c2.tessellateEvenly(m);
  auto closes = [](const std::vector<Vector2>& p, double length) {
    return (p.front() - p.back()).length() <= 1e-9 * std::max(1.0, length);
  };
  bool closed = closes(a, c1.length()) && closes(b, c2.length());
  size_t ring = closed ? static_cast<size_t>(m) : static_cast<size_t>(m) + 1;
  std::vector<double> distance(ring, 0.0);  // normalized, along the first contour
  for (size_t k = 1; k < ring; ++k) distance[k] = distance[k - 1] + (a[k] - a[k - 1]).length();
  double contourLength = distance.back() + (closed ? (a[ring] - a[ring - 1]).length() : 0);
  for (double& d : distance) d /= contourLength;

  // Profiles, sorted by distance.
  std::vector<const CylinderProfile*> sorted;
  for (const CylinderProfile& p : p1.profiles) sorted.push_back(&p);
  std::stable_sort(sorted.begin(), sorted.end(), [](auto* x, auto* y) { return x->distance < y->distance; });
  std::vector<ProfileRings> profiles;
  std::vector<double> at;
  const Curve straight = straightProfile();
  if (sorted.empty()) profiles.push_back(ringsOf(straight, "the default profile"));
  for (size_t i = 0; i < sorted.size(); ++i) {
    std::string name = "profile " + std::to_string(&*sorted[i] - p1.profiles.data());
    double d = sorted[i]->distance;
    if (!(d >= 0 && d <= 1)) throw std::invalid_argument(name + ": its distance along the contour must be in [0, 1]");
    profiles.push_back(ringsOf(sorted[i]->curve, name));
    at.push_back(d);
    if (profiles[i].t.size() != profiles[0].t.size())
      throw std::invalid_argument("the profiles have " + std::to_string(profiles[0].t.size() - 1) + " and " +
                                  std::to_string(profiles[i].t.size() - 1) +
                                  " segments: all profiles of a GenCylPoint need the same number (setNumSegments)");
  }
  if (at.empty()) at.push_back(0);
  size_t n = profiles[0].t.size() - 1;
  std::vector<ProfileBlend> blends(ring);
  for (size_t k = 0; k < ring; ++k) blends[k] = blendAt(at, distance[k], closed);

  // The grid of positions.
  mesh.strips = n;
  mesh.stripTriangles = 2 * static_cast<size_t>(m);
  // Written in order (push_back into reserved storage: no zero-fill first).
  mesh.positions.clear();
  mesh.positions.reserve((n + 1) * ring);
  Axis axis(p1.frame, p2.frame);
  for (size_t j = 0; j <= n; ++j) {
    double lastT = std::nan("");
    Axis::At frame{};
    for (size_t k = 0; k < ring; ++k) {
      const ProfileBlend& pb = blends[k];
      double t = lerp(profiles[pb.lo].t[j], profiles[pb.hi].t[j], pb.w);
      double s = lerp(profiles[pb.lo].scale[j], profiles[pb.hi].scale[j], pb.w);
      if (t != lastT) frame = axis.at(axis.parameterAt(t)), lastT = t;
      Vector2 c = a[k] + (b[k] - a[k]) * t;
      mesh.positions.push_back(frame.position + frame.right * (c.x * s) + frame.up * (c.y * s));
    }
  }

  // Normals: central differences, then the collapsed ones from the nearest ring that has one.
  mesh.normals.clear();
  mesh.normals.reserve(mesh.positions.size());
  const std::vector<Vector3>& p = mesh.positions;
  for (size_t j = 0; j <= n; ++j) {
    size_t jp = std::min(j + 1, n), jm = j == 0 ? 0 : j - 1;
    for (size_t k = 0; k < ring; ++k) {
      size_t kp = k + 1 < ring ? k + 1 : closed ? 0 : ring - 1;  // no division per vertex
      size_t km = k > 0 ? k - 1 : closed ? ring - 1 : 0;
      Vector3 along = p[jp * ring + k] - p[jm * ring + k];
      Vector3 around = p[j * ring + kp] - p[j * ring + km];
      Vector3 normal = along.cross(around);
      double l = normal.length();
      mesh.normals.push_back(l > 0 && std::isfinite(l) ? normal / l : Vector3{});
    }
  }
  for (size_t k = 0; k < ring; ++k)
    for (size_t j = 0; j <= n; ++j) {
      Vector3& normal = mesh.normals[j * ring + k];
      if (normal.lengthSquared() > 0) continue;
      for (size_t step = 1; step <= n && normal.lengthSquared() == 0; ++step)
        for (size_t other : {j + step, j - step})  // j - step wraps past 0 to a huge index
          if (other <= n && mesh.normals[other * ring + k].lengthSquared() > 0) {
            normal = mesh.normals[other * ring + k];
            break;
          }
      if (normal.lengthSquared() == 0) normal = unitOr(axis.at(0).right.cross(axis.at(0).up), {0, 0, 1});
    }

  // N strips of 2 M triangles.
  mesh.triangles.resize(n * static_cast<size_t>(m) * 6);
  uint32_t* t = mesh.triangles.data();
  for (size_t j = 0; j < n; ++j)
    for (size_t k = 0; k < static_cast<size_t>(m); ++k, t += 6) {
      auto v0 = static_cast<uint32_t>(j * ring + k), v1 = static_cast<uint32_t>(j * ring + (k + 1 < ring ? k + 1 : 0));
      auto u0 = static_cast<uint32_t>(v0 + ring), u1 = static_cast<uint32_t>(v1 + ring);
      t[0] = v0, t[1] = u0, t[2] = v1, t[3] = v1, t[4] = u0, t[5] = u1;
    }
}

}  // namespace deco
