#include "geometry/curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/arc.h"
#include "core/bezier.h"

namespace deco {
namespace {

constexpr int kBezierChords = 64;

Vector2 unit(Vector2 v, Vector2 fallback) {
  double l = v.length();
  return l > 0 && std::isfinite(l) ? v / l : fallback;
}

}  // namespace

Vector2 Curve::Primitive::at(double u) const {
  switch (kind) {
    case Kind::Line: return points[0] + (points[1] - points[0]) * u;
    case Kind::Bezier: return bezierPoint(points, u);
    case Kind::Arc: {
      Vector2 local = arcPoint(radius, arcSweep(degrees) * u);
      Vector2 heading = points[1], right{heading.y, -heading.x};
      return points[0] + right * local.x + heading * local.y;
    }
  }
  return {};
}

Vector2 Curve::Primitive::tangent(double u) const {
  switch (kind) {
    case Kind::Line: return unit(points[1] - points[0], {0, 1});
    case Kind::Bezier: {
      Vector2 d = bezierDerivative(points, u);
      if (!(d.length() > 0)) d = points[3] - points[0];
      return unit(d, {0, 1});
    }
    case Kind::Arc: {
      double a = arcSweep(degrees) * u;
      double sign = (degrees < 0) != (radius < 0) ? -1 : 1;  // radius × angle < 0 leaves along -y
      Vector2 local{std::sin(a) * sign, std::cos(a) * sign};
      if (radius * degrees == 0) local = {0, 1};
      Vector2 heading = points[1], right{heading.y, -heading.x};
      return unit(right * local.x + heading * local.y, heading);
    }
  }
  return {0, 1};
}

Vector2 Curve::Primitive::atLength(double s) const {
  size_t n = lengths.size() - 1;
  auto upper = std::upper_bound(lengths.begin(), lengths.end(), s);
  size_t i = upper == lengths.begin() ? 0 : std::min(static_cast<size_t>(upper - lengths.begin()) - 1, n - 1);
  double span = lengths[i + 1] - lengths[i];
  double f = span > 0 ? std::clamp((s - lengths[i]) / span, 0.0, 1.0) : 0;
  return at((static_cast<double>(i) + f) / static_cast<double>(n));
}

void Curve::add(Primitive p) {
  int chords = p.kind == Kind::Bezier ? kBezierChords : 1;
  p.lengths.assign(1, 0.0);
  if (p.kind == Kind::Arc) {
    p.lengths.push_back(std::abs(p.radius * arcSweep(p.degrees)));
  } else {
    Vector2 last = p.at(0);
    for (int i = 1; i <= chords; ++i) {
      Vector2 next = p.at(static_cast<double>(i) / chords);
      p.lengths.push_back(p.lengths.back() + (next - last).length());
      last = next;
    }
  }
  primitives_.push_back(std::move(p));
}

void Curve::addLine(Vector2 a, Vector2 b) { add({.kind = Kind::Line, .points = {a, b}}); }

void Curve::addBezier(Vector2 p0, Vector2 p1, Vector2 p2, Vector2 p3) {
  add({.kind = Kind::Bezier, .points = {p0, p1, p2, p3}});
}

void Curve::addArc(double radius, double degrees) {
  add({.kind = Kind::Arc, .points = {end(), endTangent()}, .radius = radius, .degrees = degrees});
}

void Curve::addCircle(double radius) {
  // From (radius, 0) heading +y, the centre on its left: Arc's centre is on the right, so the
  // radius is negative and so is the angle.
  add({.kind = Kind::Arc, .points = {Vector2{radius, 0}, Vector2{0, 1}}, .radius = -radius, .degrees = -360});
}

void Curve::setNumSegments(size_t index, int segments) {
  if (index >= primitives_.size())
    throw std::out_of_range("setNumSegments: the curve has no primitive " + std::to_string(index) + " (it has " +
                            std::to_string(primitives_.size()) + ")");
  if (segments < 1) throw std::invalid_argument("setNumSegments: a primitive needs at least 1 segment");
  primitives_[index].segments = segments;
}

void Curve::setNumSegments(int total) {
  if (total < 1) throw std::invalid_argument("setNumSegments: a curve needs at least 1 segment");
  total_ = total;
}

double Curve::length() const {
  double sum = 0;
  for (const Primitive& p : primitives_) sum += p.length();
  return sum;
}

Vector2 Curve::end() const { return primitives_.empty() ? Vector2{} : primitives_.back().at(1); }

Vector2 Curve::endTangent() const { return primitives_.empty() ? Vector2{0, 1} : primitives_.back().tangent(1); }

std::vector<int> Curve::counts() const {
  std::vector<int> counts(primitives_.size(), 0);
  int fixed = 0, free = 0;
  double freeLength = 0;
  for (size_t i = 0; i < primitives_.size(); ++i) {
    const Primitive& p = primitives_[i];
    if (p.segments > 0) {
      counts[i] = p.segments, fixed += p.segments;
    } else if (p.length() > 0) {
      ++free, freeLength += p.length();
    }
  }
  if (free == 0) return counts;
  int share = std::max(total_ - fixed, free);
  // Largest remainders, at least one each.
  std::vector<std::pair<double, size_t>> remainders;
  int given = 0;
  for (size_t i = 0; i < primitives_.size(); ++i) {
    const Primitive& p = primitives_[i];
    if (p.segments > 0 || !(p.length() > 0)) continue;
    double exact = share * p.length() / freeLength;
    counts[i] = std::max(1, static_cast<int>(exact));
    given += counts[i];
    remainders.push_back({exact - counts[i], i});
  }
  std::stable_sort(remainders.begin(), remainders.end(), [](auto& a, auto& b) { return a.first > b.first; });
  for (size_t r = 0; given < share && r < remainders.size(); ++r, ++given) ++counts[remainders[r].second];
  return counts;
}

int Curve::segmentCount() const {
  int sum = 0;
  for (int c : counts()) sum += c;
  return sum;
}

std::vector<Vector2> Curve::tessellate() const {
  std::vector<Vector2> points;
  if (primitives_.empty()) return points;
  std::vector<int> n = counts();
  points.push_back(primitives_.front().at(0));
  for (size_t i = 0; i < primitives_.size(); ++i) {
    const Primitive& p = primitives_[i];
    for (int k = 1; k <= n[i]; ++k)
      points.push_back(k == n[i] ? p.at(1) : p.atLength(p.length() * k / n[i]));
  }
  return points;
}

std::vector<Vector2> Curve::tessellateEvenly(int segments) const {
  std::vector<Vector2> points;
  if (primitives_.empty()) return points;
  segments = std::max(segments, 1);
  double total = length();
  size_t i = 0;
  double before = 0;  // the length of primitives_[0, i)
  points.push_back(primitives_.front().at(0));
  for (int k = 1; k < segments; ++k) {
    double s = total * k / segments;
    while (i + 1 < primitives_.size() && before + primitives_[i].length() < s) before += primitives_[i++].length();
    points.push_back(primitives_[i].atLength(std::min(s - before, primitives_[i].length())));
  }
  points.push_back(primitives_.back().at(1));
  return points;
}

}  // namespace deco
