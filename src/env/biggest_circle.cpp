#include "env/biggest_circle.h"

#include <algorithm>
#include <boost/polygon/polygon.hpp>
#include <boost/polygon/voronoi.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace deco {
namespace {

__extension__ typedef __int128 Int128;  // exact products of grid coordinates

using IPoint = boost::polygon::point_data<int32_t>;
using ISegment = boost::polygon::segment_data<int32_t>;

struct Grid {
  Vector2 origin;
  double scale = 1;  // integer units per world unit
  IPoint snap(Vector2 p) const {
    return {static_cast<int32_t>(std::lround((p.x - origin.x) * scale)),
            static_cast<int32_t>(std::lround((p.y - origin.y) * scale))};
  }
  Vector2 world(double x, double y) const { return {origin.x + x / scale, origin.y + y / scale}; }
};

bool lessPoint(IPoint a, IPoint b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); }

int64_t orient(IPoint a, IPoint b, IPoint c) {
  return (int64_t(b.x()) - a.x()) * (int64_t(c.y()) - a.y()) - (int64_t(b.y()) - a.y()) * (int64_t(c.x()) - a.x());
}

// p lies on the open segment s (collinear and strictly between its endpoints).
bool inInterior(IPoint p, const ISegment& s) {
  if (p == s.low() || p == s.high() || orient(s.low(), s.high(), p) != 0) return false;
  return std::min(s.low().x(), s.high().x()) <= p.x() && p.x() <= std::max(s.low().x(), s.high().x()) &&
         std::min(s.low().y(), s.high().y()) <= p.y() && p.y() <= std::max(s.low().y(), s.high().y());
}

int sign(int64_t v) { return (v > 0) - (v < 0); }

// The crossing point of two properly crossing segments, rounded to the grid.
IPoint crossing(const ISegment& s, const ISegment& t) {
  int64_t ax = s.low().x(), ay = s.low().y(), dx = int64_t(s.high().x()) - ax, dy = int64_t(s.high().y()) - ay;
  int64_t ex = int64_t(t.high().x()) - t.low().x(), ey = int64_t(t.high().y()) - t.low().y();
  Int128 num = Int128(int64_t(t.low().x()) - ax) * ey - Int128(int64_t(t.low().y()) - ay) * ex;
  Int128 den = Int128(dx) * ey - Int128(dy) * ex;
  if (den < 0) num = -num, den = -den;
  auto roundDiv = [](Int128 n, Int128 d) {  // nearest integer to n / d, d > 0
    Int128 q = n / d, r = n % d;
    if (r < 0) r += d, --q;
    return static_cast<int32_t>(2 * r >= d ? q + 1 : q);
  };
  return {static_cast<int32_t>(ax + roundDiv(Int128(dx) * num, den)),
          static_cast<int32_t>(ay + roundDiv(Int128(dy) * num, den))};
}

struct Sites {
  std::vector<IPoint> points;
  std::vector<ISegment> segments;
};

// Normalises (low < high), turns zero-length segments into points, and drops duplicates and
// points that are segment endpoints.
void canonicalize(Sites& sites) {
  std::vector<ISegment> segments;
  for (ISegment s : sites.segments) {
    if (s.low() == s.high()) {
      sites.points.push_back(s.low());
      continue;
    }
    if (lessPoint(s.high(), s.low())) s = ISegment(s.high(), s.low());
    segments.push_back(s);
  }
  auto segmentLess = [](const ISegment& a, const ISegment& b) {
    return a.low() != b.low() ? lessPoint(a.low(), b.low()) : lessPoint(a.high(), b.high());
  };
  std::sort(segments.begin(), segments.end(), segmentLess);
  segments.erase(std::unique(segments.begin(), segments.end()), segments.end());
  std::vector<IPoint> endpoints;
  for (const ISegment& s : segments) endpoints.push_back(s.low()), endpoints.push_back(s.high());
  std::sort(endpoints.begin(), endpoints.end(), lessPoint);
  std::sort(sites.points.begin(), sites.points.end(), lessPoint);
  sites.points.erase(std::unique(sites.points.begin(), sites.points.end()), sites.points.end());
  std::erase_if(sites.points,
                [&](IPoint p) { return std::binary_search(endpoints.begin(), endpoints.end(), p, lessPoint); });
  sites.segments = std::move(segments);
}

// One round of splitting: every segment is cut where another crosses it or ends on it, and
// where a point site lies on it. Returns false when nothing needed cutting.
bool splitRound(Sites& sites) {
  std::vector<ISegment>& segs = sites.segments;
  std::vector<std::vector<IPoint>> cuts(segs.size());
  bool any = false;
  std::vector<size_t> order(segs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  // low() has the smallest x of a canonical segment: sweep over x.
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return segs[a].low().x() < segs[b].low().x(); });
  for (size_t oi = 0; oi < order.size(); ++oi) {
    const ISegment& s = segs[order[oi]];
    int32_t sminy = std::min(s.low().y(), s.high().y()), smaxy = std::max(s.low().y(), s.high().y());
    for (size_t oj = oi + 1; oj < order.size() && segs[order[oj]].low().x() <= s.high().x(); ++oj) {
      const ISegment& t = segs[order[oj]];
      if (std::max(t.low().y(), t.high().y()) < sminy || std::min(t.low().y(), t.high().y()) > smaxy) continue;
      size_t i = order[oi], j = order[oj];
      int o1 = sign(orient(s.low(), s.high(), t.low())), o2 = sign(orient(s.low(), s.high(), t.high()));
      int o3 = sign(orient(t.low(), t.high(), s.low())), o4 = sign(orient(t.low(), t.high(), s.high()));
      if (o1 * o2 < 0 && o3 * o4 < 0) {
        IPoint p = crossing(s, t);
        cuts[i].push_back(p), cuts[j].push_back(p);
        any = true;
        continue;
      }
      for (IPoint p : {t.low(), t.high()})
        if (inInterior(p, s)) cuts[i].push_back(p), any = true;
      for (IPoint p : {s.low(), s.high()})
        if (inInterior(p, t)) cuts[j].push_back(p), any = true;
    }
  }
  std::vector<IPoint> keptPoints;
  for (IPoint p : sites.points) {
    bool onSegment = false;
    for (size_t i = 0; i < segs.size(); ++i)
      if (inInterior(p, segs[i])) cuts[i].push_back(p), onSegment = any = true;
    if (!onSegment) keptPoints.push_back(p);
  }
  if (!any) return false;
  sites.points = std::move(keptPoints);
  std::vector<ISegment> pieces;
  for (size_t i = 0; i < segs.size(); ++i) {
    if (cuts[i].empty()) {
      pieces.push_back(segs[i]);
      continue;
    }
    IPoint a = segs[i].low(), b = segs[i].high();
    int64_t dx = int64_t(b.x()) - a.x(), dy = int64_t(b.y()) - a.y();
    auto along = [&](IPoint p) { return (int64_t(p.x()) - a.x()) * dx + (int64_t(p.y()) - a.y()) * dy; };
    std::vector<IPoint>& c = cuts[i];
    std::sort(c.begin(), c.end(), [&](IPoint p, IPoint q) { return along(p) < along(q); });
    IPoint previous = a;
    for (IPoint p : c) {
      pieces.emplace_back(previous, p);
      previous = p;
    }
    pieces.emplace_back(previous, b);
  }
  sites.segments = std::move(pieces);
  canonicalize(sites);
  return true;
}

double distanceToSite(double x, double y, const boost::polygon::voronoi_cell<double>& cell, const Sites& sites) {
  auto pointDistance = [&](IPoint p) { return std::hypot(x - p.x(), y - p.y()); };
  size_t index = cell.source_index();
  if (cell.contains_point()) {
    if (cell.source_category() == boost::polygon::SOURCE_CATEGORY_SINGLE_POINT) return pointDistance(sites.points[index]);
    const ISegment& s = sites.segments[index - sites.points.size()];
    return pointDistance(cell.source_category() == boost::polygon::SOURCE_CATEGORY_SEGMENT_START_POINT ? s.low()
                                                                                                      : s.high());
  }
  const ISegment& s = sites.segments[index - sites.points.size()];
  Segment d{{double(s.low().x()), double(s.low().y())}, {double(s.high().x()), double(s.high().y())}};
  return std::sqrt(pointSegmentDistanceSquared({x, y}, d));
}

// Liang–Barsky: the part of s inside box, if any.
std::optional<Segment> clip(const Segment& s, const Box& box) {
  double t0 = 0, t1 = 1;
  Vector2 d = s.b - s.a;
  auto edge = [&](double p, double q) {  // p t <= q
    if (p == 0) return q >= 0;
    double t = q / p;
    if (p < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    return t0 <= t1;
  };
  if (!edge(-d.x, s.a.x - box.min.x) || !edge(d.x, box.max.x - s.a.x) || !edge(-d.y, s.a.y - box.min.y) ||
      !edge(d.y, box.max.y - s.a.y))
    return std::nullopt;
  return Segment{s.a + d * t0, s.a + d * t1};
}

void requireFinite(Vector2 p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw std::invalid_argument(std::string("largestEmptyCircle: ") + what + " has a non-finite coordinate");
}

// The empty circles at the vertices of the Voronoi diagram of the obstacles and the boundary's
// edges, clipped to `window`, whose own edges are sites too (harmless: they are farther from a
// point of the window than anything beyond them); radii as measured on the grid.
std::vector<EmptyCircle> voronoiCircles(std::span<const Segment> obstacles, const Polygon& boundary, const Box& window) {
  double extent = std::max(window.max.x - window.min.x, window.max.y - window.min.y);
  Grid grid{window.min, kGridUnits / extent};
  Sites sites;
  const auto& ring = boundary.points;
  auto addClipped = [&](const Segment& s) {
    if (auto c = clip(s, window)) sites.segments.emplace_back(grid.snap(c->a), grid.snap(c->b));
  };
  for (size_t i = 0; i < ring.size(); ++i) addClipped({ring[i], ring[(i + 1) % ring.size()]});
  for (const Segment& s : obstacles) addClipped(s);
  Vector2 corners[4] = {window.min, {window.max.x, window.min.y}, window.max, {window.min.x, window.max.y}};
  for (int i = 0; i < 4; ++i) sites.segments.emplace_back(grid.snap(corners[i]), grid.snap(corners[(i + 1) % 4]));
  canonicalize(sites);
  int rounds = 0;
  while (splitRound(sites))
    if (++rounds > kMaxSplitRounds)
      throw std::invalid_argument("largestEmptyCircle: crossing obstacles did not settle after " +
                                  std::to_string(kMaxSplitRounds) + " rounds of splitting");

  boost::polygon::voronoi_diagram<double> diagram;
  boost::polygon::construct_voronoi(sites.points.begin(), sites.points.end(), sites.segments.begin(),
                                    sites.segments.end(), &diagram);
  std::vector<EmptyCircle> circles;
  for (const auto& v : diagram.vertices()) {
    double r = std::numeric_limits<double>::infinity();
    const auto* e = v.incident_edge();
    do {
      r = std::min(r, distanceToSite(v.x(), v.y(), *e->cell(), sites));
      e = e->rot_next();
    } while (e != v.incident_edge());
    if (r > 0) circles.push_back({grid.world(v.x(), v.y()), r / grid.scale});
  }
  return circles;
}

Box segmentBox(const Segment& s) {
  Box b;
  b.add(s.a);
  b.add(s.b);
  return b;
}

}  // namespace

double clearance(Vector2 p, std::span<const Segment> obstacles, const Polygon& boundary) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : obstacles) best = std::min(best, pointSegmentDistanceSquared(p, s));
  const auto& ring = boundary.points;
  for (size_t i = 0; i < ring.size(); ++i)
    best = std::min(best, pointSegmentDistanceSquared(p, {ring[i], ring[(i + 1) % ring.size()]}));
  return std::sqrt(best);
}

EmptyCircleSearch::EmptyCircleSearch(Polygon boundary) : boundary_(std::move(boundary)) {
  const auto& ring = boundary_.points;
  if (ring.size() < 3) throw std::invalid_argument("largestEmptyCircle: the boundary needs at least 3 points");
  double area = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    requireFinite(ring[i], "the boundary");
    box_.add(ring[i]);
    area += ring[i].cross(ring[(i + 1) % ring.size()]);
  }
  double extent = std::max(box_.max.x - box_.min.x, box_.max.y - box_.min.y);
  if (area == 0 || !(extent > 0)) throw std::invalid_argument("largestEmptyCircle: the boundary encloses no area");
  epsilon_ = kRelativeEpsilon * extent;
}

void EmptyCircleSearch::add(const Segment& s) {
  requireFinite(s.a, "an obstacle");
  requireFinite(s.b, "an obstacle");
  obstacles_.push_back(s);
}

void EmptyCircleSearch::update() {
  if (!started_) {
    for (const EmptyCircle& c : voronoiCircles(obstacles_, boundary_, box_))
      if (pointInPolygon(c.center, boundary_)) candidates_.push_back(c);
    started_ = true;
    solved_ = obstacles_.size();
    return;
  }
  if (solved_ == obstacles_.size()) return;
  std::span<const Segment> added(obstacles_.begin() + solved_, obstacles_.end());
  solved_ = obstacles_.size();
  if (!bound_) return;  // no centre had room before; none has now
  Box addedBox;
  for (const Segment& s : added) addedBox.add(segmentBox(s));
  auto distanceToAdded = [&](Vector2 p) {
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : added) best = std::min(best, pointSegmentDistanceSquared(p, s));
    return std::sqrt(best);
  };
  // Circles the new obstacles cut are no longer empty.
  std::erase_if(candidates_, [&](const EmptyCircle& c) {
    return addedBox.overlaps(Box{c.center, c.center}.expanded(c.radius)) && distanceToAdded(c.center) < c.radius - epsilon_;
  });
  // Every new vertex touches a new obstacle, and its radius is at most the last answer's (the
  // bound), so it lies within `bound` of them: solve the window around them, wide enough that
  // whatever lies beyond it is farther than `bound` from any such vertex.
  double bound = *bound_;
  Box window = addedBox.expanded(2 * bound);
  window.min.x = std::max(window.min.x, box_.min.x), window.min.y = std::max(window.min.y, box_.min.y);
  window.max.x = std::min(window.max.x, box_.max.x), window.max.y = std::min(window.max.y, box_.max.y);
  if (window.empty() || window.max.x == window.min.x || window.max.y == window.min.y) return;
  std::vector<Segment> local;
  for (const Segment& s : obstacles_)
    if (segmentBox(s).overlaps(window)) local.push_back(s);
  for (const EmptyCircle& c : voronoiCircles(local, boundary_, window))
    if (c.radius <= bound + epsilon_ && std::abs(distanceToAdded(c.center) - c.radius) <= 1e3 * epsilon_ &&
        pointInPolygon(c.center, boundary_))
      candidates_.push_back(c);
}

std::optional<EmptyCircle> EmptyCircleSearch::find(const std::function<bool(Vector2)>& excluded) {
  update();
  // Largest first; ties by position, so the answer does not depend on the diagrams' order.
  auto better = [](const EmptyCircle& a, const EmptyCircle& b) {
    if (a.radius != b.radius) return a.radius > b.radius;
    return a.center.x != b.center.x ? a.center.x < b.center.x : a.center.y < b.center.y;
  };
  while (!candidates_.empty()) {
    auto best = std::min_element(candidates_.begin(), candidates_.end(), better);
    if (excluded && excluded(best->center)) {  // filled regions only grow: drop it for good
      candidates_.erase(best);
      continue;
    }
    double radius = clearance(best->center, obstacles_, boundary_);
    if (!(radius > 0)) {
      candidates_.erase(best);
      continue;
    }
    bound_ = best->radius;
    return EmptyCircle{best->center, radius};
  }
  bound_.reset();
  return std::nullopt;
}

std::optional<EmptyCircle> largestEmptyCircle(std::span<const Segment> obstacles, const Polygon& boundary,
                                              const std::function<bool(Vector2)>& excluded) {
  EmptyCircleSearch search(boundary);
  for (const Segment& s : obstacles) search.add(s);
  return search.find(excluded);
}

}  // namespace deco
