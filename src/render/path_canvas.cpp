#include "render/path_canvas.h"

#include <algorithm>
#include <cmath>

#include "core/arc.h"
#include "core/bezier.h"
#include "core/similarity.h"

namespace deco {

bool Path::isFinite() const {
  // x - x is 0 for a finite x and NaN for an infinite or NaN one, and NaN survives the sum:
  // branch-free, as paths are almost always finite.
  double sum = 0;
  for (const PathSegment& s : segments)
    for (Vector2 p : s.points) sum += (p.x - p.x) + (p.y - p.y);
  return sum == 0;
}

PathCanvas::Projection PathCanvas::projection() const {
  const Frame& t = toOutput_;
  const Frame& c = state_.ctm();
  auto vector = [&](Vector3 v) {
    return t.right.xy() * v.x + t.heading.xy() * v.y + t.up.xy() * v.z;
  };
  return {vector(c.right), vector(c.heading), vector(c.up),
          t.right.xy() * c.position.x + t.heading.xy() * c.position.y +
              t.up.xy() * c.position.z + t.position.xy()};
}

void PathCanvas::emitIfFinite(const Path& path, PathKind kind) {
  if (path.isFinite()) emitPath(path, state_.style(), kind);
}

void PathCanvas::emitLine(Vector2 a, Vector2 b, const Style& style) {
  Path& path = newPath();
  path.moveTo(a);
  path.lineTo(b);
  emitPath(path, style, PathKind::Stroke);
}

namespace {

// x - x is 0 for a finite x and NaN for an infinite or NaN one.
bool bothFinite(Vector2 a, Vector2 b) {
  return (a.x - a.x) + (a.y - a.y) + (b.x - b.x) + (b.y - b.y) == 0;
}

}  // namespace

void PathCanvas::image(uint32_t id) {
  static const ImageLibrary none;
  const Image& picture = (images_ ? *images_ : none).get(id);
  Projection m = projection();
  Affine2 map{m.right.x, m.right.y, m.heading.x, m.heading.y, m.position.x, m.position.y};
  if (bothFinite(m.right, m.heading) && bothFinite(m.position, m.position))
    emitImage(id, picture, map, state_.style(), blending_);
}

void PathCanvas::line(Vector3 a, Vector3 b) {
  Projection m = projection();
  Vector2 p = m(a), q = m(b);
  if (bothFinite(p, q)) emitLine(p, q, state_.style());
}

void PathCanvas::point(Vector3 p) {
  Vector2 q = projection()(p);
  if (bothFinite(q, q)) emitLine(q, q, state_.style());
}

void PathCanvas::polygon(std::span<const Vector3> points) {
  if (points.empty()) return;
  Projection m = projection();
  Path& path = newPath();
  path.moveTo(m(points[0]));
  for (Vector3 p : points.subspan(1)) path.lineTo(m(p));
  path.close();
  emitIfFinite(path, PathKind::FillStroke);
}

void PathCanvas::mesh(const MeshView& mesh) {
  Projection m = projection();
  for (size_t t = 0; t < mesh.triangles.size(); t += 3) {
    Path& path = newPath();
    path.moveTo(m(mesh.positions[mesh.triangles[t]]));
    path.lineTo(m(mesh.positions[mesh.triangles[t + 1]]));
    path.lineTo(m(mesh.positions[mesh.triangles[t + 2]]));
    path.close();
    emitIfFinite(path, PathKind::FillStroke);
  }
}

void PathCanvas::circle(Vector3 center, double radius) {
  radius = std::abs(radius);
  if (!(radius > 0) || !std::isfinite(radius)) return;
  Projection m = projection();
  // The circle's image is a circle when the local x and y axes map to orthogonal output vectors
  // of equal length.
  if (isSimilarity(m.right, m.heading)) {
    Vector2 c = m(center);
    double r = radius * std::sqrt(m.right.lengthSquared());
    if (r > 0 && std::isfinite(r) && std::isfinite(c.x) && std::isfinite(c.y))
      emitCircle(c, r, state_.style());
    return;
  }
  auto at = [&](double u, double v) { return m(center + Vector3{u, v, 0} * radius); };
  constexpr double k = kCircleKappa;
  Path& path = newPath();
  path.moveTo(at(1, 0));
  path.cubicTo(at(1, k), at(k, 1), at(0, 1));
  path.cubicTo(at(-k, 1), at(-1, k), at(-1, 0));
  path.cubicTo(at(-1, -k), at(-k, -1), at(0, -1));
  path.cubicTo(at(k, -1), at(1, -k), at(1, 0));
  path.close();
  emitIfFinite(path, PathKind::FillStroke);
}

void PathCanvas::arc(double radius, double degrees) {
  if (!std::isfinite(radius) || !std::isfinite(degrees)) return;
  Projection m = projection();
  auto local = [&](Vector2 p) { return m(Vector3{p.x, p.y, 0}); };
  Path& path = newPath();
  path.moveTo(m({}));
  for (const ArcCubic& c : arcCubics(radius, degrees))
    path.cubicTo(local(c.control1), local(c.control2), local(c.end));
  emitIfFinite(path, PathKind::Stroke);
}

void PathCanvas::bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) {
  if (!std::isfinite(mint) || !std::isfinite(maxt)) return;
  double s = std::clamp(mint, 0.0, 1.0), t = std::clamp(maxt, 0.0, 1.0);
  std::array<Vector3, 4> part = bezierPart<Vector3>({p0, p1, p2, p3}, s, t);
  Projection m = projection();
  Path& path = newPath();
  path.moveTo(m(part[0]));
  path.cubicTo(m(part[1]), m(part[2]), m(part[3]));
  emitIfFinite(path, PathKind::Stroke);
}

void PathCanvas::drawInstanceInPlace(const std::string& id) {
  auto definition = instances_->find(id);
  if (definition == instances_->end() || drawing_.count(id)) return;
  // Restores the caller's transform and style however the replay ends.
  struct Restore {
    PathCanvas& canvas;
    Frame toOutput;
    RenderState state;
    const std::string& id;
    ~Restore() {
      canvas.toOutput_ = toOutput;
      canvas.state_ = state;
      ++canvas.styleVersion_;
      canvas.drawing_.erase(id);
    }
  } restore{*this, toOutput_, state_, id};
  toOutput_ = localToOutput();
  state_.reset();
  ++styleVersion_;
  drawing_.insert(id);
  replay(definition->second, *this);
}

}  // namespace deco
