// GeometryOutline: a Geometry's primitives flattened into world-coordinate polylines and rings,
// the form in which environments (Collision's obstacles and boundary) and the Geometry's own
// measures (length, point and normal along it, bounding box) use it.
//
// Input is a stream of RenderAPI calls in the CommandList encoding (render/command_list.h) —
// what the scriptal's Geometry object records (src/script/js/geometry.js) and what
// Geometry.load produces (env/geometry_file.h). On the JS side `__decoGeometryCalls(geometry,
// "Method.name")` gives them as a Float64Array (a TypeError naming the method for anything
// that is not a Geometry): an environment binding that is handed a Geometry (Collision's
// addObstacle(geometry), a boundary) passes that array to its native, which reads it as a
// span of doubles (geometryCallsArgument, script/geometry_natives.h) and calls outlineOf; the
// Geometry's own measures go through `__native.geometryOutline(calls[, tolerance])`.
//
// Conventions:
// - Each primitive is one piece, in call order, under the transform in force (pushMatrix,
//   multMatrix, translate, popMatrix as the RenderAPI defines them), mapped by `toWorld`, and
//   projected to xy. Line, Bézier, Arc and Point are Open pieces (a point is a polyline of one
//   point); Polygon and Circle are Closed rings (the last point is not repeated). Curves are
//   flattened with env/flatten.h within `tolerance` world units; a circle becomes a ring whose
//   vertices lie on it (counter-clockwise in its local frame, starting at local angle 0), and
//   also keeps its exact centre and radius when the transform is a similarity.
// - A piece carries the kGeometryID set (setParameter) before it, 0 if none: the rings of one
//   SVG element share an id, so that a consumer can treat them as one even-odd region (a
//   letter with a hole).
// - Colour, line width and other parameters do not change the outline; each piece carries the
//   style (render/render_state.h) in force when it was drawn. Instance calls are not
//   expected in a Geometry; the calls between beginInstance and endInstance are outlined like
//   any others, and drawInstance outlines nothing.
// Throws CommandStreamError for a malformed stream and std::invalid_argument for a
// non-finite coordinate or a tolerance that is not > 0.
#pragma once

#include <span>
#include <vector>

#include "core/frame.h"
#include "core/vector.h"
#include "render/command_list.h"
#include "render/render_state.h"

namespace deco {

struct OutlinePiece {
  enum class Kind { Open, Closed };
  Kind kind = Kind::Open;
  std::vector<Vector2> points;
  int geometryId = 0;
  Style style;
  // A circle under a similarity transform: its exact centre and radius (world units).
  bool isCircle = false;
  Vector2 center;
  double radius = 0;
};

std::vector<OutlinePiece> outlineOf(std::span<const double> calls, double tolerance,
                                    const Frame& toWorld = Frame::identity());

// The tolerance outlineOf is given for measuring: 1e-7 of the geometry's extent (its coarse
// outline's larger side), so lengths are right to about 1e-7 relative; 1e-9 for a geometry
// of no extent.
double measuringTolerance(std::span<const double> calls);

}  // namespace deco
