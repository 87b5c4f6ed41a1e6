// The largest empty circle (Wong et al. 1998; paper Section 9.1.3), in 2D world coordinates:
// the biggest circle whose centre lies inside a boundary polygon and which crosses none of the
// obstacle segments and none of the boundary's edges. The BiggestCircle environment
// (env/biggest_circle_environment.h) keeps the obstacles; this file is the pure geometry.
//
// Method: the Voronoi diagram of the obstacle segments and the boundary edges (Boost.Polygon's
// voronoi, which takes integer coordinates and segments that meet only at their endpoints). The
// empty circle of locally largest radius is centred at a Voronoi vertex (the boundary edges are
// sites, so even a circle touching only the boundary is), so the answer is the vertex inside the
// boundary, not `excluded`, farthest from its sites.
// - Coordinates are scaled so that the boundary's bounding box spans kGridUnits integer units
//   and rounded (each point moves at most 0.71 units, ≈ 2.6e-9 of the box); obstacles are first
//   clipped to that box (no circle inside the boundary reaches beyond it).
// - Segments that cross or touch other than at shared endpoints are split at the crossing,
//   rounded to the grid, and the check is repeated on the pieces (rounding can create a new
//   crossing) up to kMaxSplitRounds times; duplicates are dropped, zero-length segments become
//   point sites.
// - The returned centre is the chosen vertex mapped back; the returned radius is its exact
//   distance (in doubles) to the nearest original obstacle segment or boundary edge, so the
//   circle is empty by construction and its radius is within about 1e-8 of the box's size of
//   the true optimum.
// Incremental use (EmptyCircleSearch): obstacles are added between searches, as an ornament
// grows. Adding obstacles only shrinks empty circles, so the search keeps the empty circles of
// the diagram's vertices, drops those the new obstacles cut, and solves the Voronoi diagram only
// in a window around the new obstacles: every new vertex touches one of them, with a radius at
// most the last answer's R, so the window is their bounding box grown by 2R (beyond it,
// everything is farther than R from such a vertex). The first search solves the whole boundary.
// Deterministic: same input, same answer. Non-finite coordinates, a boundary with fewer than 3
// points or no area, and splitting that does not settle throw std::invalid_argument.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "env/collision_shape.h"

namespace deco {

struct EmptyCircle {
  Vector2 center;
  double radius = 0;
};

inline constexpr int kGridUnits = 1 << 28;
inline constexpr int kMaxSplitRounds = 16;
// Touching, relative to the boundary's size: a circle an obstacle comes within this of is cut.
inline constexpr double kRelativeEpsilon = 1e-9;

// The search over one boundary, with obstacles added over time. `excluded(p)`, when given,
// rejects candidate centres (inside a filled obstacle, say); it may only grow between searches
// (a rejected centre is dropped for good). No answer when no vertex inside the boundary and not
// excluded has a radius above zero.
class EmptyCircleSearch {
 public:
  explicit EmptyCircleSearch(Polygon boundary);
  void add(const Segment& obstacle);
  std::optional<EmptyCircle> find(const std::function<bool(Vector2)>& excluded = {});
  const Polygon& boundary() const { return boundary_; }

 private:
  void update();

  Polygon boundary_;
  Box box_;
  double epsilon_ = 0;
  std::vector<Segment> obstacles_;
  size_t solved_ = 0;  // obstacles_[0, solved_) are reflected in candidates_
  bool started_ = false;
  std::vector<EmptyCircle> candidates_;  // the empty circles at the diagram's vertices
  std::optional<double> bound_;          // the last answer's radius: no circle is larger now
};

// One search from scratch.
std::optional<EmptyCircle> largestEmptyCircle(std::span<const Segment> obstacles, const Polygon& boundary,
                                              const std::function<bool(Vector2)>& excluded = {});

// The distance from p to the nearest of the segments and boundary edges (infinity if none).
double clearance(Vector2 p, std::span<const Segment> obstacles, const Polygon& boundary);

}  // namespace deco
