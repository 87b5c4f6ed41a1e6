// Curve: a cross-section (contour) or profile curve of a generalized cylinder (paper Appendix G):
// lines, cubic Béziers and arcs in the plane z = 0, added one after the other, and their
// tessellation into straight segments of even length.
//
// - addLine(a, b) and addBezier(p0 … p3) are placed as given; addLineTo(b) runs from the end of
//   the curve; addArc(radius, degrees) starts at the end of the curve along its end tangent, with
//   the RenderAPI's Arc convention (core/arc.h: the centre `radius` to the right of the tangent,
//   a positive angle bends to the right); addCircle(radius) is the whole circle about the origin,
//   from (radius, 0) counter-clockwise. An empty curve ends at the origin heading +y. Primitives
//   are joined in order: one that starts away from the previous end is joined to it straight.
// - tessellate(): every primitive gets its own count (setNumSegments(index, n)) or a share of
//   the rest of the curve's total (setNumSegments(total), default kDefaultCurveSegments) in
//   proportion to its length, at least one (none for a primitive of no length); inside a
//   primitive the points are evenly spaced by arc length, so the segments of the curve have the
//   same length wherever the counts allow it and corners between primitives are kept.
// - tessellateEvenly(n): exactly n segments of the same length along the whole curve, the
//   primitives' own counts ignored (a contour re-tessellated to another's count).
// Béziers are measured on 64 chords each; lines and arcs exactly.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/vector.h"

namespace deco {

inline constexpr int kDefaultCurveSegments = 16;

class Curve {
 public:
  void addLine(Vector2 a, Vector2 b);
  void addLineTo(Vector2 b) { addLine(end(), b); }
  void addBezier(Vector2 p0, Vector2 p1, Vector2 p2, Vector2 p3);
  void addArc(double radius, double degrees);
  void addCircle(double radius);
  // Throws std::out_of_range naming the index for a primitive the curve does not have, and
  // std::invalid_argument for a count below 1.
  void setNumSegments(size_t index, int segments);
  // Throws std::invalid_argument for a total below 1.
  void setNumSegments(int total);

  size_t primitiveCount() const { return primitives_.size(); }
  double length() const;
  Vector2 end() const;
  Vector2 endTangent() const;  // unit length

  int segmentCount() const;  // of tessellate()
  // segmentCount() + 1 points (none for an empty curve).
  std::vector<Vector2> tessellate() const;
  // n + 1 points, n ≥ 1 (none for an empty curve).
  std::vector<Vector2> tessellateEvenly(int segments) const;

  // The same primitives with the same counts: the same tessellations.
  bool operator==(const Curve&) const = default;

 private:
  enum class Kind { Line, Bezier, Arc };
  struct Primitive {
    Kind kind;
    std::array<Vector2, 4> points{};  // Line: [0] [1]; Bezier: all; Arc: start [0], tangent [1]
    double radius = 0, degrees = 0;   // Arc
    int segments = 0;                 // 0: a share of the curve's total
    std::vector<double> lengths{};    // cumulative length at u = i / (size - 1)
    double length() const { return lengths.back(); }
    Vector2 at(double u) const;
    Vector2 tangent(double u) const;
    Vector2 atLength(double s) const;  // 0 ≤ s ≤ length()
    bool operator==(const Primitive&) const = default;
  };
  void add(Primitive p);
  std::vector<int> counts() const;

  std::vector<Primitive> primitives_;
  int total_ = kDefaultCurveSegments;
};

}  // namespace deco
