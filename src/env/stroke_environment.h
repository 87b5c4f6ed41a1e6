// StrokeEnvironment: the built-in "Stroke" environment (docs/scriptal-api.md "Stroke"): stroke
// art along a path, as an art brush draws it. Methods of EnvironmentStroke (errors name the
// method):
// - setPath(points | geometry[, tolerance]): the path, an array of Vector2/Vector3 (z is
//   ignored: the path lies in the xy plane) or a Geometry (its outline's points, piece after
//   piece), smoothed into cubic Béziers that pass within `tolerance` scene units of every point
//   (env/bezier_fit.h; default 0: through every point).
// - setArt(geometry): the art. Its bounding box (of its outline) is the unit it is bent in: the
//   box's left edge goes to the path's start and its right edge to the path's end — art x is
//   mapped linearly onto the arc length — and the box's middle line goes onto the path, art y
//   along the path's normal (the tangent turned 90° counter-clockwise: left of the direction
//   of travel with y up), the box's height scaled to the width there. Art drawn in the unit box
//   x ∈ [0, 1], y ∈ [-1/2, 1/2] is therefore bent as it is: x the fraction of the length, y the
//   fraction of the width.
// - setWidth(profile | width): the width along the path, the art's full height there in scene
//   units: an array of vectors (x, y) with x the fraction of the path's length in [0, 1]
//   (non-decreasing) and y the width (≥ 0), linear in between and constant before the first
//   and after the last; or one number, a constant width. Without it (or with []) the width is
//   constant and keeps the art's proportions: art height × path length / art length.
// - render(api): draws the bent art into `api` (RenderAPI, or any object with its methods)
//   through the api's Polygon, Line, Point, Color and lineWidth, in the api's current
//   transform. Lines and curves of the art are flattened and cut finely enough to follow the
//   path; closed shapes (polygons, circles) become polygons, open ones lines. The art's own
//   colours and line widths are kept (an art that sets none draws in the api's, as
//   Geometry.render does).
// - query() → {length, segments}: the smoothed path's length and its cubics, each an array of
//   four Vector2.
#pragma once

#include <optional>
#include <vector>

#include "deco/environment.h"
#include "env/bezier_fit.h"
#include "env/geometry_outline.h"

namespace deco {

class StrokeEnvironment : public Environment {
 public:
  // The art's flattening, relative to its larger side.
  static constexpr double kArtTolerance = 1e-3;
  // Cuts per unit of art x and per cubic of the path, so that bent straight lines follow it.
  static constexpr int kCutsPerCubic = 48;

  StrokeEnvironment(std::string objectName, EnvironmentHost& host);

  Args query(const Args& input) override;

  void setPath(const Args& args);
  void setArt(const Args& args);
  void setWidth(const Args& args);
  void render(const Args& args);

  const std::vector<Cubic2>& path() const { return path_; }
  double length() const { return table_.empty() ? 0 : table_.back().s; }
  // The point at arc length s (clamped to the path) and the unit normal there.
  std::pair<Vector2, Vector2> along(double s) const;
  // The width at fraction f of the length.
  double width(double f) const;
  // The bent art: the art's pieces mapped onto the path (scene coordinates, styles kept).
  // Throws EnvironmentError naming `method` when the path or the art is missing.
  std::vector<OutlinePiece> bentArt(const char* method = "render") const;

 private:
  struct Sample {
    double s;      // arc length from the path's start
    size_t cubic;  // which cubic, at parameter t
    double t;
  };
  Vector2 bend(Vector2 artPoint) const;

  std::vector<Cubic2> path_;
  std::vector<Sample> table_;
  std::vector<OutlinePiece> art_;
  Vector2 artMin_, artMax_;
  std::vector<Vector2> profile_;  // (fraction, width); empty: the art's proportions
};

}  // namespace deco
