// CollisionIndex: the stored geometry of the Collision environment and the queries against it,
// in 2D world coordinates (shapes and predicates: env/collision_shape.h).
//
// Each stored shape has an owner (a module id; obstacles use any owner no module has, such as
// 0) and an optional string id ("obstacle", "boundary" …). query(shape, ignoreOwner) answers
// whether `shape` intersects a stored shape of another owner or leaves the boundary region;
// query(shape, onlyIds) tests against the stored shapes with one of those ids only (the
// boundary region counts when kBoundaryId is listed).
//
// query(shape, Exclusion) is the general module query: it leaves out up to three owners (the
// querying module, a parent the shape grows from, a stand-in owner), and with joints = true a segment without an id (a module's)
// that meets the query segment only at a joint (segmentsMeetAtJoint) does not collide.
//
// Touching counts as a collision: shapes collide when their distance is at most
// epsilon(query) = kRelativeEpsilon × the scene's magnitude, the largest |coordinate| of
// anything stored since the last clear() or of the query (rounding errors scale with it).
//
// The boundary: setBoundary(polygon, inside = true) confines shapes to the polygon's inside
// (even-odd): a shape within epsilon of its edges or reaching outside collides. With inside =
// false the polygon is a forbidden region instead. Its edges are indexed; the inside/outside
// test of the query's first point scans the ring, O(ring size) per query.
//
// Index: a uniform grid over the stored shapes' bounding box with a cell size equal to the
// mean bounding-box extent of the stored shapes (the typical segment length), capped so the
// grid has at most about 4 cells per shape over the scene. Each stored shape is one item (a
// segment's ends or another shape's box, with the owner and id, so a miss reads nothing
// else); each cell is a linked list of 8-byte nodes naming items, and a shape listed in every
// cell its box overlaps is tested only in the first cell of the query's range that it shares,
// so no per-query scratch state is needed. Shapes covering more than kLargeShapeCells cells
// are kept in a list that every query scans. The grid is rebuilt (and removed shapes
// compacted away) when a shape falls outside it — padding the scene by a quarter of its
// extent on each side, so growth is amortised — when the number of shapes has doubled since
// the last rebuild, or when removed shapes outnumber live ones (and 64). Why a grid and not an
// R-tree: collision scenes are many short segments of similar length, where a grid query reads
// a handful of cells with no tree descent and inserting is a push per cell. bench/collision
// measures it against a plain fixed grid and brute force; on this project's machines memory
// first touched (page faults) costs more than the predicates, hence the small nodes.
//
// Shapes with a non-finite coordinate, a negative radius or no points are rejected with
// std::invalid_argument by insert, query and setBoundary.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "env/collision_shape.h"

namespace deco {

class CollisionIndex {
 public:
  static constexpr double kRelativeEpsilon = 1e-9;
  static constexpr std::string_view kBoundaryId = "boundary";
  static constexpr size_t kLargeShapeCells = 1024;

  struct Exclusion {
    std::array<uint64_t, 3> owners;  // repeat one to leave out fewer
    bool joints = false;
  };

  void insert(const Shape& shape, uint64_t owner, std::string_view id = {});
  bool query(const Shape& shape, uint64_t ignoreOwner) const {
    return query(shape, Exclusion{{ignoreOwner, ignoreOwner, ignoreOwner}});
  }
  bool query(const Shape& shape, const Exclusion& exclusion) const;
  bool query(const Shape& shape, std::span<const std::string> onlyIds) const;
  void removeOwner(uint64_t owner);
  // Removes every stored shape and the boundary.
  void clear();
  // Replaces the boundary region.
  void setBoundary(const Polygon& boundary, bool inside = true);
  // A boundary of several rings (an outline with holes): even-odd over all of them.
  void setBoundary(const std::vector<Polygon>& rings, bool inside = true);

  double epsilon(const Shape& query) const;
  // The number of stored shapes, not counting the boundary.
  size_t size() const { return live_ - boundaryEdges_; }
  // The number of owners with stored shapes, and the number of shapes of one owner.
  size_t ownerCount() const { return owners_.size(); }
  size_t countOf(uint64_t owner) const;
  // Calls f(shape, owner, id) for each stored shape (not the boundary's edges), in insertion
  // order; id is empty for none.
  template <class F>
  void forEach(F&& f) const {
    for (const Item& item : items_)
      if (item.alive && item.id != kBoundaryEntry)
        f(shapeOf(item), item.owner, item.id >= 0 ? std::string_view(ids_[item.id]) : std::string_view());
  }

 private:
  static constexpr int kBoundaryEntry = -2;  // Item::id of the boundary's edges
  static constexpr uint32_t kNone = UINT32_MAX;
  // A stored shape, with what the search needs to reject it without touching more memory: a
  // segment's ends, or the box of another shape (a = min, b = max) and the shape in shapes_.
  struct Item {
    Vector2 a, b;
    uint64_t owner;
    int id;  // index into ids_, -1 for none, kBoundaryEntry for the boundary's edges
    uint32_t previousOfOwner;  // the owner's previous item, kNone for its first
    uint32_t shape;  // index into shapes_, kNone for a segment
    bool alive;
    Box box() const;
  };
  // A cell's items form a linked list through nodes_.
  struct Node {
    uint32_t item, next;
  };
  struct Boundary {
    std::vector<Polygon> rings;
    bool inside;
  };
  struct CellRange {
    int x0, y0, x1, y1;
    size_t count() const { return size_t(x1 - x0 + 1) * size_t(y1 - y0 + 1); }
  };

  Shape shapeOf(const Item& item) const {
    return item.shape == kNone ? Shape(Segment{item.a, item.b}) : shapes_[item.shape];
  }
  void add(const Shape& shape, uint64_t owner, uint32_t previousOfOwner, int id);
  void kill(Item& item);
  void rebuild();
  void place(uint32_t index);
  // Truncation is floor once clamped at 0 (a value in (-1, 0) lands in cell 0 either way).
  int cellX(double x) const {
    double c = (x - grid_.min.x) * inverseCell_;
    return c <= 0 ? 0 : c >= nx_ - 1 ? nx_ - 1 : static_cast<int>(c);
  }
  int cellY(double y) const {
    double c = (y - grid_.min.y) * inverseCell_;
    return c <= 0 ? 0 : c >= ny_ - 1 ? ny_ - 1 : static_cast<int>(c);
  }
  CellRange cellRange(const Box& box) const {
    return {cellX(box.min.x), cellY(box.min.y), cellX(box.max.x), cellY(box.max.y)};
  }
  template <class Match>
  bool search(const Shape& shape, bool joints, Match&& match) const;
  bool outsideBoundary(const Shape& shape) const;

  std::vector<Item> items_;
  std::vector<Shape> shapes_;  // the circles and polygons among the items
  std::unordered_map<uint64_t, uint32_t> owners_;  // owner → its last item
  std::vector<std::string> ids_;
  std::optional<Boundary> boundary_;
  size_t live_ = 0, dead_ = 0, rebuiltAt_ = 0;  // items, the boundary's edges included
  size_t boundaryEdges_ = 0;
  double extentSum_ = 0;  // of the live items' boxes, max(width, height) each
  double magnitude_ = 0;

  Box stored_;  // of the items, the removed ones included until compacted away
  Box grid_;  // empty until the first shape
  double cell_ = 1, inverseCell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> cells_;  // per cell, its first node
  std::vector<Node> nodes_;
  std::vector<uint32_t> large_;
};

}  // namespace deco
