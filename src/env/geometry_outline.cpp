#include "env/geometry_outline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/constants.h"
#include "core/similarity.h"
#include "env/flatten.h"
#include "render/state_tracking_api.h"

namespace deco {

namespace {

// A RenderAPI that turns each primitive into an OutlinePiece (instances are ignored).
class Outliner : public StateTrackingAPI {
 public:
  Outliner(std::vector<OutlinePiece>& out, double tolerance, const Frame& toWorld)
      : out_(out), tolerance_(tolerance), toWorld_(toWorld) {}

  void line(Vector3 a, Vector3 b) override { open({world(a), world(b)}); }
  void point(Vector3 p) override { open({world(p)}); }
  void arc(double radius, double degrees) override { open(flattenArc(radius, degrees, tolerance_, ctm())); }
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) override {
    open(flattenBezier(p0, p1, p2, p3, mint, maxt, tolerance_, ctm()));
  }
  void polygon(std::span<const Vector3> points) override {
    if (points.empty()) return;
    OutlinePiece piece = make(OutlinePiece::Kind::Closed);
    for (Vector3 p : points) piece.points.push_back(world(p));
    out_.push_back(std::move(piece));
  }
  void circle(Vector3 center, double radius) override {
    double r = std::abs(radius);
    if (!std::isfinite(r + center.x + center.y + center.z))
      throw std::invalid_argument("geometry outline: a circle is not finite");
    if (r == 0) return;  // draws nothing, as on every target
    // Arc(r, -360) from local angle 0, counter-clockwise: the arc's start (its origin) is put at
    // center + (r, 0) by turning its frame half a turn about the centre.
    Frame m = ctm() * Frame::translation(center) * Frame::rotation(180, {0, 0, 1}) * Frame::translation({-r, 0, 0});
    OutlinePiece piece = make(OutlinePiece::Kind::Closed);
    piece.points = flattenArc(r, -360, tolerance_, m);
    piece.points.pop_back();  // the end repeats the start
    Frame w = ctm();
    if (isSimilarity(w.right.xy(), w.heading.xy())) {
      piece.isCircle = true;
      piece.center = w.applyToPoint(center).xy();
      piece.radius = r * w.right.xy().length();
    }
    out_.push_back(std::move(piece));
  }

  void setParameter(int key, double value) override {
    if (key == k::GeometryID) geometryId_ = static_cast<int>(value);
  }

 private:
  Frame ctm() const { return toWorld_ * state_.ctm(); }
  Vector2 world(Vector3 p) const {
    Vector2 w = ctm().applyToPoint(p).xy();
    if (!std::isfinite(w.x) || !std::isfinite(w.y)) throw std::invalid_argument("geometry outline: a point is not finite");
    return w;
  }
  OutlinePiece make(OutlinePiece::Kind kind) const {
    OutlinePiece piece;
    piece.kind = kind;
    piece.geometryId = geometryId_;
    piece.style = state_.style();
    return piece;
  }
  void open(std::vector<Vector2> points) {
    OutlinePiece piece = make(OutlinePiece::Kind::Open);
    piece.points = std::move(points);
    out_.push_back(std::move(piece));
  }

  std::vector<OutlinePiece>& out_;
  double tolerance_;
  Frame toWorld_;
  int geometryId_ = 0;
};

}  // namespace

std::vector<OutlinePiece> outlineOf(std::span<const double> calls, double tolerance, const Frame& toWorld) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw std::invalid_argument("geometry outline: the tolerance must be finite and > 0");
  std::vector<OutlinePiece> out;
  Outliner outliner(out, tolerance, toWorld);
  replay(calls, {}, outliner);
  return out;
}

double measuringTolerance(std::span<const double> calls) {
  // Flattened as coarsely as flatten.h allows (a chord per Bézier, quarter turns of arcs),
  // which is enough to know the extent.
  Vector2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  for (const auto& piece : outlineOf(calls, 1e300))
    for (Vector2 p : piece.points) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
  double extent = lo.x <= hi.x ? std::max(hi.x - lo.x, hi.y - lo.y) : 0;
  return extent > 0 ? 1e-7 * extent : 1e-9;
}

}  // namespace deco
