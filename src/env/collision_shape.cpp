#include "env/collision_shape.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace deco {

void Box::add(Vector2 p) {
  if (empty()) {
    min = max = p;
    return;
  }
  min = {std::min(min.x, p.x), std::min(min.y, p.y)};
  max = {std::max(max.x, p.x), std::max(max.y, p.y)};
}

void Box::add(const Box& b) {
  if (b.empty()) return;
  add(b.min);
  add(b.max);
}

double Box::magnitude() const {
  if (empty()) return 0;
  return std::max({std::abs(min.x), std::abs(min.y), std::abs(max.x), std::abs(max.y)});
}

Box bounds(const Shape& s) {
  Box box;
  if (auto* seg = std::get_if<Segment>(&s)) {
    box.add(seg->a);
    box.add(seg->b);
  } else if (auto* c = std::get_if<Circle>(&s)) {
    box = {{c->center.x - c->radius, c->center.y - c->radius},
           {c->center.x + c->radius, c->center.y + c->radius}};
  } else {
    for (Vector2 p : std::get<Polygon>(s).points) box.add(p);
  }
  return box;
}

namespace {

bool finite(Vector2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Within the closed box spanned by s: for a point known to be on s's line, on the segment.
bool inSegmentBox(Vector2 p, const Segment& s) {
  return std::min(s.a.x, s.b.x) <= p.x && p.x <= std::max(s.a.x, s.b.x) &&
         std::min(s.a.y, s.b.y) <= p.y && p.y <= std::max(s.a.y, s.b.y);
}

template <class F>
bool anyEdge(const Polygon& poly, F&& f) {
  const auto& p = poly.points;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if (f(Segment{p[j], p[i]})) return true;
  return false;
}

}  // namespace

void validate(const Shape& s) {
  bool ok = true;
  if (auto* seg = std::get_if<Segment>(&s)) {
    ok = finite(seg->a) && finite(seg->b);
  } else if (auto* c = std::get_if<Circle>(&s)) {
    ok = finite(c->center) && std::isfinite(c->radius) && c->radius >= 0;
    if (!ok) throw std::invalid_argument("collision circle: non-finite centre or bad radius");
  } else {
    const auto& points = std::get<Polygon>(s).points;
    if (points.empty()) throw std::invalid_argument("collision polygon: no points");
    ok = std::all_of(points.begin(), points.end(), finite);
  }
  if (!ok) throw std::invalid_argument("collision shape: non-finite coordinate");
}

bool segmentsIntersect(const Segment& s, const Segment& t, double eps) {
  double d1 = orientation(s.a, s.b, t.a), d2 = orientation(s.a, s.b, t.b);
  double d3 = orientation(t.a, t.b, s.a), d4 = orientation(t.a, t.b, s.b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if ((d1 == 0 && inSegmentBox(t.a, s)) || (d2 == 0 && inSegmentBox(t.b, s)) ||
      (d3 == 0 && inSegmentBox(s.a, t)) || (d4 == 0 && inSegmentBox(s.b, t)))
    return true;
  // Not crossing: the closest pair of points includes an endpoint.
  double e2 = eps * eps;
  return pointSegmentDistanceSquared(t.a, s) <= e2 || pointSegmentDistanceSquared(t.b, s) <= e2 ||
         pointSegmentDistanceSquared(s.a, t) <= e2 || pointSegmentDistanceSquared(s.b, t) <= e2;
}

bool segmentsMeetAtJoint(const Segment& s, const Segment& t, double eps) {
  double e2 = eps * eps;
  auto near = [&](Vector2 p, Vector2 q) { return (p - q).lengthSquared() <= e2; };
  Vector2 sFar, tFar;
  if (near(s.a, t.a)) sFar = s.b, tFar = t.b;
  else if (near(s.a, t.b)) sFar = s.b, tFar = t.a;
  else if (near(s.b, t.a)) sFar = s.a, tFar = t.b;
  else if (near(s.b, t.b)) sFar = s.a, tFar = t.a;
  else return false;
  return pointSegmentDistanceSquared(sFar, t) > e2 && pointSegmentDistanceSquared(tFar, s) > e2;
}

bool segmentIntersectsCircle(const Segment& s, const Circle& c, double eps) {
  double r = c.radius + eps;
  return pointSegmentDistanceSquared(c.center, s) <= r * r;
}

bool circlesIntersect(const Circle& c, const Circle& d, double eps) {
  double r = c.radius + d.radius + eps;
  return (c.center - d.center).lengthSquared() <= r * r;
}

bool segmentIntersectsPolygon(const Segment& s, const Polygon& poly, double eps) {
  return pointInPolygon(s.a, poly) ||
         anyEdge(poly, [&](const Segment& e) { return segmentsIntersect(s, e, eps); });
}

bool circleIntersectsPolygon(const Circle& c, const Polygon& poly, double eps) {
  return pointInPolygon(c.center, poly) ||
         anyEdge(poly, [&](const Segment& e) { return segmentIntersectsCircle(e, c, eps); });
}

bool polygonsIntersect(const Polygon& p, const Polygon& q, double eps) {
  if (pointInPolygon(p.points[0], q) || pointInPolygon(q.points[0], p)) return true;
  return anyEdge(p, [&](const Segment& e) {
    return anyEdge(q, [&](const Segment& f) { return segmentsIntersect(e, f, eps); });
  });
}

bool intersects(const Shape& a, const Shape& b, double eps) {
  struct Visitor {
    double eps;
    bool operator()(const Segment& s, const Segment& t) const { return segmentsIntersect(s, t, eps); }
    bool operator()(const Segment& s, const Circle& c) const {
      return segmentIntersectsCircle(s, c, eps);
    }
    bool operator()(const Segment& s, const Polygon& p) const {
      return segmentIntersectsPolygon(s, p, eps);
    }
    bool operator()(const Circle& c, const Circle& d) const { return circlesIntersect(c, d, eps); }
    bool operator()(const Circle& c, const Polygon& p) const {
      return circleIntersectsPolygon(c, p, eps);
    }
    bool operator()(const Polygon& p, const Polygon& q) const {
      return polygonsIntersect(p, q, eps);
    }
    // The remaining pairs are the ones above, swapped.
    bool operator()(const Circle& c, const Segment& s) const { return (*this)(s, c); }
    bool operator()(const Polygon& p, const Segment& s) const { return (*this)(s, p); }
    bool operator()(const Polygon& p, const Circle& c) const { return (*this)(c, p); }
  };
  return std::visit(Visitor{eps}, a, b);
}

}  // namespace deco
