// Collision shapes and the predicates between them, in 2D world coordinates.
//
// Shapes: a Segment (a zero-length one is a point), a Circle (a filled disc of radius ≥ 0) and
// a Polygon (a filled region bounded by the closed ring of its points, with even-odd filling,
// so a self-intersecting ring has holes where it winds an even number of times).
//
// intersects(a, b, eps) answers whether the distance between the two closed point sets is at
// most eps: touching counts as intersecting, and eps ≥ 0 widens "touching" to cover rounding.
// Segment–segment is decided first by orientation tests (a proper crossing, or an endpoint
// whose orientation is exactly zero lying within the other segment's box: T-junctions, shared
// endpoints, collinear overlaps), then by the four endpoint–segment distances against eps.
// The orientation signs are computed in doubles; they can only be wrong when a point lies
// within rounding distance of the other segment's line, and near the segment that distance is
// far below any eps the CollisionIndex uses, so the answer is consistent with the distance
// definition. With eps = 0 the answers are exact for inputs whose orientations round exactly
// (axis-aligned and small-integer coordinates).
#pragma once

#include <variant>
#include <vector>

#include "core/polygon.h"
#include "core/segment.h"
#include "core/vector.h"

namespace deco {

struct Segment {
  Vector2 a, b;
};

struct Circle {
  Vector2 center;
  double radius = 0;
};

struct Polygon {
  std::vector<Vector2> points;  // the ring, closed implicitly (last point joins the first)
};

using Shape = std::variant<Segment, Circle, Polygon>;

// An axis-aligned box; an empty box has min > max.
struct Box {
  Vector2 min{1, 1}, max{-1, -1};

  bool empty() const { return min.x > max.x; }
  void add(Vector2 p);
  void add(const Box& b);
  Box expanded(double d) const { return {{min.x - d, min.y - d}, {max.x + d, max.y + d}}; }
  bool overlaps(const Box& b) const {
    return min.x <= b.max.x && b.min.x <= max.x && min.y <= b.max.y && b.min.y <= max.y;
  }
  // max(|x|, |y|) over the box: the magnitude that rounding errors scale with.
  double magnitude() const;
};

Box bounds(const Shape& s);

// Throws std::invalid_argument unless every coordinate is finite, a circle's radius is ≥ 0 and
// a polygon has at least one point.
void validate(const Shape& s);

// The geometry kernel (core/segment.h, core/polygon.h) on collision shapes.
inline double pointSegmentDistanceSquared(Vector2 p, const Segment& s) { return segmentDistanceSquared(p, s.a, s.b); }
// Even-odd rule; a point on the ring may answer either way (callers test the edges too).
inline bool pointInPolygon(Vector2 p, const Polygon& poly) { return evenOddInside(p, poly.points); }

bool segmentsIntersect(const Segment& s, const Segment& t, double eps);
// Whether two segments touch only at a joint: an endpoint of each within eps of the other's,
// with each one's far endpoint farther than eps from the other segment (two straight segments
// from a common point meet again only when one contains the other, so this is exact). A tree's
// branches meet their parent and siblings so; a crossing or a T-junction is no joint.
bool segmentsMeetAtJoint(const Segment& s, const Segment& t, double eps);
bool segmentIntersectsCircle(const Segment& s, const Circle& c, double eps);
bool circlesIntersect(const Circle& c, const Circle& d, double eps);
bool segmentIntersectsPolygon(const Segment& s, const Polygon& poly, double eps);
bool circleIntersectsPolygon(const Circle& c, const Polygon& poly, double eps);
bool polygonsIntersect(const Polygon& p, const Polygon& q, double eps);

bool intersects(const Shape& a, const Shape& b, double eps);

}  // namespace deco
