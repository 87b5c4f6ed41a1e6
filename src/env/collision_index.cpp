#include "env/collision_index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace deco {

namespace {

double extent(const Box& b) { return std::max(b.max.x - b.min.x, b.max.y - b.min.y); }

bool contains(const Box& outer, const Box& inner) {
  return outer.min.x <= inner.min.x && outer.min.y <= inner.min.y &&
         inner.max.x <= outer.max.x && inner.max.y <= outer.max.y;
}

// Box::overlaps without its short-circuit: most of the search's candidates fail it, at random,
// and one branch for the four comparisons is mispredicted less often than four.
bool overlapsWithoutBranches(const Box& a, const Box& b) {
  return (a.min.x <= b.max.x) & (b.min.x <= a.max.x) & (a.min.y <= b.max.y) & (b.min.y <= a.max.y);
}

Vector2 firstPoint(const Shape& s) {
  if (auto* seg = std::get_if<Segment>(&s)) return seg->a;
  if (auto* c = std::get_if<Circle>(&s)) return c->center;
  return std::get<Polygon>(s).points[0];
}

// Whether the area of s contains p (segments have none).
bool areaContains(const Shape& s, Vector2 p) {
  if (auto* c = std::get_if<Circle>(&s)) return (p - c->center).lengthSquared() <= c->radius * c->radius;
  if (auto* poly = std::get_if<Polygon>(&s)) return pointInPolygon(p, *poly);
  return false;
}

}  // namespace

double CollisionIndex::epsilon(const Shape& query) const {
  return kRelativeEpsilon * std::max(magnitude_, bounds(query).magnitude());
}

void CollisionIndex::insert(const Shape& shape, uint64_t owner, std::string_view id) {
  validate(shape);
  int idIndex = -1;
  if (!id.empty()) {
    auto it = std::find(ids_.begin(), ids_.end(), id);
    idIndex = static_cast<int>(it - ids_.begin());
    if (it == ids_.end()) ids_.emplace_back(id);
  }
  auto [it, fresh] = owners_.try_emplace(owner, kNone);
  uint32_t previous = it->second;
  it->second = static_cast<uint32_t>(items_.size());
  add(shape, owner, previous, idIndex);
}

void CollisionIndex::add(const Shape& shape, uint64_t owner, uint32_t previousOfOwner, int id) {
  Box box = bounds(shape);
  Item item{box.min, box.max, owner, id, previousOfOwner, kNone, true};
  if (auto* s = std::get_if<Segment>(&shape)) {
    item.a = s->a;
    item.b = s->b;
  } else {
    item.shape = static_cast<uint32_t>(shapes_.size());
    shapes_.push_back(shape);
  }
  magnitude_ = std::max(magnitude_, box.magnitude());
  extentSum_ += extent(box);
  stored_.add(box);
  ++live_;
  bool outside = grid_.empty() || !contains(grid_, box);
  items_.push_back(item);
  if (outside || live_ > 2 * rebuiltAt_)
    rebuild();
  else
    place(static_cast<uint32_t>(items_.size() - 1));
}

void CollisionIndex::kill(Item& item) {
  item.alive = false;
  extentSum_ -= extent(item.box());
  --live_;
  ++dead_;
}

void CollisionIndex::setBoundary(const Polygon& boundary, bool inside) {
  setBoundary(std::vector<Polygon>{boundary}, inside);
}

void CollisionIndex::setBoundary(const std::vector<Polygon>& rings, bool inside) {
  if (rings.empty()) throw std::invalid_argument("a boundary needs at least one ring");
  for (const Polygon& ring : rings) validate(ring);
  for (Item& item : items_)
    if (item.alive && item.id == kBoundaryEntry) kill(item);
  boundary_ = Boundary{rings, inside};
  boundaryEdges_ = 0;
  for (const Polygon& ring : rings) {
    const auto& p = ring.points;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      add(Segment{p[j], p[i]}, 0, kNone, kBoundaryEntry);
    }
    boundaryEdges_ += p.size();
  }
}

void CollisionIndex::removeOwner(uint64_t owner) {
  auto it = owners_.find(owner);
  if (it == owners_.end()) return;
  for (uint32_t i = it->second; i != kNone; i = items_[i].previousOfOwner) kill(items_[i]);
  owners_.erase(it);
  if (dead_ > std::max<size_t>(live_, 64)) rebuild();
}

size_t CollisionIndex::countOf(uint64_t owner) const {
  auto it = owners_.find(owner);
  size_t n = 0;
  if (it != owners_.end())
    for (uint32_t i = it->second; i != kNone; i = items_[i].previousOfOwner) n += items_[i].alive;
  return n;
}

void CollisionIndex::clear() { *this = CollisionIndex(); }

void CollisionIndex::rebuild() {
  // Compacting away removed items renumbers them (and the shapes they keep), so the owner
  // chains are rebuilt then.
  if (dead_ > 0) {
    std::vector<Shape> shapes;
    std::erase_if(items_, [](const Item& item) { return !item.alive; });
    for (Item& item : items_)
      if (item.shape != kNone) {
        shapes.push_back(std::move(shapes_[item.shape]));
        item.shape = static_cast<uint32_t>(shapes.size() - 1);
      }
    shapes_ = std::move(shapes);
    dead_ = 0;
    stored_ = {};
    for (const Item& item : items_) stored_.add(item.box());
    owners_.clear();
    for (uint32_t i = 0; i < items_.size(); ++i) {
      Item& item = items_[i];
      if (item.id == kBoundaryEntry) continue;
      auto [it, fresh] = owners_.try_emplace(item.owner, kNone);
      item.previousOfOwner = it->second;
      it->second = i;
    }
  }
  const Box& scene = stored_;
  cells_.clear();
  nodes_.clear();
  large_.clear();
  rebuiltAt_ = live_;
  if (scene.empty()) {
    grid_ = {};
    nx_ = ny_ = 0;
    return;
  }
  // Grow by a quarter of the extent on each side so that a growing scene rebuilds O(log) times
  // (half of it made the cells, most of them empty, the largest array of the index).
  double size = extent(scene);
  double pad = size > 0 ? size / 4 : std::max(1.0, scene.magnitude());
  grid_ = scene.expanded(pad);
  // At most about 4 cells per shape over the scene (9 over the padded grid).
  double maxCells = 4.0 * static_cast<double>(items_.size()) + 64;
  double typical = extentSum_ / static_cast<double>(std::max<size_t>(live_, 1));
  cell_ = std::max(typical, (size > 0 ? size : extent(grid_)) / std::sqrt(maxCells));
  inverseCell_ = 1 / cell_;
  nx_ = std::max(1, static_cast<int>(std::ceil((grid_.max.x - grid_.min.x) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((grid_.max.y - grid_.min.y) / cell_)));
  cells_.assign(size_t(nx_) * size_t(ny_), kNone);
  nodes_.reserve(2 * items_.size());
  for (uint32_t i = 0; i < items_.size(); ++i) place(i);
}

Box CollisionIndex::Item::box() const {
  // For a shape other than a segment, a ≤ b already: no branch.
  return {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
}

void CollisionIndex::place(uint32_t index) {
  CellRange r = cellRange(items_[index].box());
  if (r.count() > kLargeShapeCells) {
    large_.push_back(index);
    return;
  }
  for (int y = r.y0; y <= r.y1; ++y)
    for (int x = r.x0; x <= r.x1; ++x) {
      uint32_t& head = cells_[size_t(y) * nx_ + x];
      nodes_.push_back({index, head});
      head = static_cast<uint32_t>(nodes_.size() - 1);
    }
}

template <class Match>
bool CollisionIndex::search(const Shape& shape, bool joints, Match&& match) const {
  double eps = epsilon(shape);
  const Segment* querySegment = joints ? std::get_if<Segment>(&shape) : nullptr;
  auto atJoint = [&](const Segment& s, int id) {
    return querySegment && id == -1 && segmentsMeetAtJoint(*querySegment, s, eps);
  };
  // The box filter is widened beyond eps so that it never rejects what the predicate accepts.
  Box box = bounds(shape).expanded(2 * eps);
  for (uint32_t i : large_) {
    const Item& item = items_[i];
    if (item.alive && match(item.owner, item.id) && item.box().overlaps(box) &&
        intersects(shape, shapeOf(item), eps) &&
        (item.shape != kNone || !atJoint({item.a, item.b}, item.id)))
      return true;
  }
  if (grid_.empty() || !grid_.overlaps(box)) return false;
  auto hitsSegment = [&](const Segment& s) {
    if (auto* q = std::get_if<Segment>(&shape)) return segmentsIntersect(*q, s, eps);
    if (auto* c = std::get_if<Circle>(&shape)) return segmentIntersectsCircle(s, *c, eps);
    return segmentIntersectsPolygon(s, std::get<Polygon>(shape), eps);
  };
  CellRange r = cellRange(box);
  for (int y = r.y0; y <= r.y1; ++y)
    for (int x = r.x0; x <= r.x1; ++x)
      for (uint32_t n = cells_[size_t(y) * nx_ + x]; n != kNone; n = nodes_[n].next) {
        const Item& item = items_[nodes_[n].item];
        Box itemBox = item.box();
        if (!overlapsWithoutBranches(itemBox, box) || !item.alive || !match(item.owner, item.id)) continue;
        // A shape listed in several cells of the range is tested in the first one only.
        if (x != std::max(cellX(itemBox.min.x), r.x0) || y != std::max(cellY(itemBox.min.y), r.y0))
          continue;
        bool hit = item.shape == kNone
                       ? hitsSegment({item.a, item.b}) && !atJoint({item.a, item.b}, item.id)
                       : intersects(shape, shapes_[item.shape], eps);
        if (hit) return true;
      }
  return false;
}

bool CollisionIndex::outsideBoundary(const Shape& shape) const {
  // The edges were tested through the grid; here the shape is clear of them, so it lies in one
  // face of the ring (its first point tells which) unless it encloses the whole ring.
  // With several rings, even-odd over all of them.
  bool firstInside = false, enclosesRing = false;
  for (const Polygon& ring : boundary_->rings) {
    firstInside ^= pointInPolygon(firstPoint(shape), ring);
    enclosesRing = enclosesRing || areaContains(shape, ring.points[0]);
  }
  return boundary_->inside ? !firstInside || enclosesRing : firstInside || enclosesRing;
}

bool CollisionIndex::query(const Shape& shape, const Exclusion& x) const {
  validate(shape);
  auto match = [&](uint64_t owner, int id) {
    return id == kBoundaryEntry || (owner != x.owners[0] && owner != x.owners[1] && owner != x.owners[2]);
  };
  if (search(shape, x.joints, match)) return true;
  return boundary_ && outsideBoundary(shape);
}

bool CollisionIndex::query(const Shape& shape, std::span<const std::string> onlyIds) const {
  validate(shape);
  std::vector<int> wanted;
  bool boundary = false;
  for (const std::string& id : onlyIds) {
    if (id == kBoundaryId) {
      boundary = true;
      wanted.push_back(kBoundaryEntry);
    }
    auto it = std::find(ids_.begin(), ids_.end(), id);
    if (it != ids_.end()) wanted.push_back(static_cast<int>(it - ids_.begin()));
  }
  if (wanted.empty()) return false;
  auto match = [&](uint64_t, int id) {
    return std::find(wanted.begin(), wanted.end(), id) != wanted.end();
  };
  if (search(shape, false, match)) return true;
  return boundary && boundary_ && outsideBoundary(shape);
}

}  // namespace deco
