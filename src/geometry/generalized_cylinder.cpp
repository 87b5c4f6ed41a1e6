#include "geometry/generalized_cylinder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/bezier.h"

// The loops along a ring are compiled twice on x86-64, for AVX2 and for the baseline, and the
// loader picks one for the processor (the binary stays portable; no FMA, so the same results).
#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define DECO_RING_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define DECO_RING_LOOP
#endif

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

// A ring of the grid as a structure of arrays, so that the loops along it vectorize: point k at
// index k + 1; index 0 and ring + 1 hold its neighbours around the contour before the first and
// after the last point (the other end of a closed contour, the point itself of an open one).
struct Ring {
  std::vector<double> x, y, z;

  explicit Ring(size_t points) : x(points + 2), y(points + 2), z(points + 2) {}
  Vector3 operator[](size_t i) const { return {x[i], y[i], z[i]}; }
  void set(size_t i, Vector3 p) { x[i] = p.x, y[i] = p.y, z[i] = p.z; }
  void pad(size_t points, bool closed) {
    set(0, (*this)[closed ? points : 1]);
    set(points + 1, (*this)[closed ? 1 : points]);
  }
};

// The two contours point by point, as a structure of arrays.
struct Contours {
  std::vector<double> ax, ay, bx, by;
  Contours(const std::vector<Vector2>& a, const std::vector<Vector2>& b) {
    for (size_t k = 0; k < a.size(); ++k)
      ax.push_back(a[k].x), ay.push_back(a[k].y), bx.push_back(b[k].x), by.push_back(b[k].y);
  }
};

// Points [k0, k1) of a ring, all in one frame at one t: contour point k of the contours
// interpolated at t, scaled by scale[k], into x, y, z [k].
DECO_RING_LOOP void sweepRun(Axis::At frame, const Contours& c, double t, const double* scale, size_t k0, size_t k1,
                             double* __restrict x, double* __restrict y, double* __restrict z) {
  const double *ax = c.ax.data(), *ay = c.ay.data(), *bx = c.bx.data(), *by = c.by.data();
  for (size_t k = k0; k < k1; ++k) {
    Vector2 a{ax[k], ay[k]}, b{bx[k], by[k]};
    Vector2 p = a + (b - a) * t;
    Vector3 q = frame.position + frame.right * (p.x * scale[k]) + frame.up * (p.y * scale[k]);
    x[k] = q.x, y[k] = q.y, z[k] = q.z;
  }
}

// A ring read through plain pointers (what the vectorizer wants).
struct RingView {
  const double *x, *y, *z;
  explicit RingView(const Ring& r) : x(r.x.data()), y(r.y.data()), z(r.z.data()) {}
  Vector3 operator[](size_t i) const { return {x[i], y[i], z[i]}; }
};

// The normals of a ring's points from the rings before and after it along the axis and its
// neighbours around the contour: the cross product of the central differences divided by its
// length, and the length (zero, infinite or NaN where the surface collapses: the normal is not
// one there). No branch, so that the loop vectorizes.
DECO_RING_LOOP void ringNormals(RingView before, RingView at, RingView after, size_t points, double* __restrict x,
                                double* __restrict y, double* __restrict z, double* __restrict length) {
  for (size_t k = 1; k <= points; ++k) {
    Vector3 along = after[k] - before[k];
    Vector3 around = at[k + 1] - at[k - 1];
    Vector3 normal = along.cross(around);
    double l = normal.length();
    Vector3 unit = normal / l;
    x[k] = unit.x, y[k] = unit.y, z[k] = unit.z, length[k] = l;
  }
}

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
  const Curve circle = p1.contour || p2.contour ? Curve() : unitCircle();
  const Curve& c1 = p1.contour ? *p1.contour : p2.contour ? *p2.contour : circle;
  const Curve& c2 = p2.contour ? *p2.contour : c1;

  // Contours: the second tessellated only when it differs from the first.
  std::vector<Vector2> a = c1.tessellate();
  int m = static_cast<int>(a.size()) - 1;
  std::vector<Vector2> b = c2 == c1 ? a : c2.segmentCount() == m ? c2.tessellate() : c2.tessellateEvenly(m);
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
  if (sorted.empty()) profiles.push_back(ringsOf(straightProfile(), "the default profile"));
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
  // One profile (or all points between the same two at the same weight): one t and scale a ring.
  bool uniform = std::all_of(blends.begin(), blends.end(), [&](const ProfileBlend& pb) {
    return pb.lo == blends[0].lo && pb.hi == blends[0].hi && pb.w == blends[0].w;
  });

  mesh.strips = n;
  mesh.stripTriangles = 2 * static_cast<size_t>(m);
  // Ring by ring: the positions of ring j + 1, then the normals of ring j, then ring j appended
  // (into reserved storage: no zero-fill first).
  mesh.positions.clear(), mesh.normals.clear();
  mesh.positions.reserve((n + 1) * ring), mesh.normals.reserve((n + 1) * ring);
  Axis axis(p1.frame, p2.frame);
  Contours contours(a, b);
  std::vector<double> t(ring), scale(ring);
  auto sweepRing = [&](size_t j, Ring& out) {
    size_t points = uniform ? 1 : ring;
    for (size_t k = 0; k < points; ++k) {
      const ProfileBlend& pb = blends[k];
      t[k] = lerp(profiles[pb.lo].t[j], profiles[pb.hi].t[j], pb.w);
      scale[k] = lerp(profiles[pb.lo].scale[j], profiles[pb.hi].scale[j], pb.w);
    }
    if (uniform) std::fill(t.begin(), t.end(), t[0]), std::fill(scale.begin(), scale.end(), scale[0]);
    for (size_t k0 = 0, k1; k0 < ring; k0 = k1) {  // runs of one t share the frame
      for (k1 = k0 + 1; k1 < ring && t[k1] == t[k0]; ++k1) {
      }
      sweepRun(axis.at(axis.parameterAt(t[k0])), contours, t[k0], scale.data(), k0, k1, out.x.data() + 1,
               out.y.data() + 1, out.z.data() + 1);
    }
    out.pad(ring, closed);
  };
  std::array<Ring, 3> rings{Ring(ring), Ring(ring), Ring(ring)};  // ring j - 1, j, j + 1
  Ring normals(ring);
  std::vector<double> lengths(ring + 1);
  std::vector<Vector3> positionsOut(ring), normalsOut(ring);  // ring j as the mesh keeps it
  Ring *before = &rings[0], *current = &rings[1], *after = &rings[2];
  sweepRing(0, *current);
  bool everyNormal = true;
  for (size_t j = 0; j <= n; ++j) {
    if (j < n) sweepRing(j + 1, *after);
    ringNormals(RingView(j > 0 ? *before : *current), RingView(*current), RingView(j < n ? *after : *current), ring,
                normals.x.data(), normals.y.data(), normals.z.data(), lengths.data());
    for (size_t k = 0; k < ring; ++k) {
      positionsOut[k] = (*current)[k + 1];
      bool has = lengths[k + 1] > 0 && std::isfinite(lengths[k + 1]);
      normalsOut[k] = has ? normals[k + 1] : Vector3{};
      everyNormal &= has;
    }
    mesh.positions.insert(mesh.positions.end(), positionsOut.begin(), positionsOut.end());
    mesh.normals.insert(mesh.normals.end(), normalsOut.begin(), normalsOut.end());
    std::swap(before, current), std::swap(current, after);  // ring j + 1 is the current one now
  }

  // The collapsed normals from the nearest ring that has one.
  if (!everyNormal)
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

  // N strips of 2 M triangles: strip j is strip 0 with j rings added to its indices.
  std::vector<uint32_t> strip0(static_cast<size_t>(m) * 6);
  for (size_t k = 0; k < static_cast<size_t>(m); ++k) {
    auto v0 = static_cast<uint32_t>(k), v1 = static_cast<uint32_t>(k + 1 < ring ? k + 1 : 0);
    auto u0 = static_cast<uint32_t>(v0 + ring), u1 = static_cast<uint32_t>(v1 + ring);
    uint32_t* tri = &strip0[k * 6];
    tri[0] = v0, tri[1] = u0, tri[2] = v1, tri[3] = v1, tri[4] = u0, tri[5] = u1;
  }
  mesh.triangles.clear();
  mesh.triangles.reserve(n * strip0.size());
  for (size_t j = 0; j < n; ++j) {
    size_t at = mesh.triangles.size();
    mesh.triangles.insert(mesh.triangles.end(), strip0.begin(), strip0.end());
    auto offset = static_cast<uint32_t>(j * ring);
    for (uint32_t* tri = mesh.triangles.data() + at; tri != mesh.triangles.data() + mesh.triangles.size(); ++tri)
      *tri += offset;
  }
}

}  // namespace deco
