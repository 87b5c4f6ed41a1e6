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
  it->second = static_cast<uint32_t>(entries_.size());
  add({shape, bounds(shape), owner, previous, idIndex, true});
}

void CollisionIndex::add(Entry entry) {
  magnitude_ = std::max(magnitude_, entry.box.magnitude());
  extentSum_ += extent(entry.box);
  ++live_;
  bool outside = grid_.empty() || !contains(grid_, entry.box);
  entries_.push_back(std::move(entry));
  if (outside || live_ > 2 * rebuiltAt_)
    rebuild();
  else
    place(static_cast<uint32_t>(entries_.size() - 1));
}

void CollisionIndex::setBoundary(const Polygon& boundary, bool inside) {
  setBoundary(std::vector<Polygon>{boundary}, inside);
}

void CollisionIndex::setBoundary(const std::vector<Polygon>& rings, bool inside) {
  if (rings.empty()) throw std::invalid_argument("a boundary needs at least one ring");
  for (const Polygon& ring : rings) validate(ring);
  for (Entry& e : entries_) {
    if (e.alive && e.id == kBoundaryEntry) {
      e.alive = false;
      extentSum_ -= extent(e.box);
      --live_;
      ++dead_;
    }
  }
  boundary_ = Boundary{rings, inside};
  boundaryEdges_ = 0;
  for (const Polygon& ring : rings) {
    const auto& p = ring.points;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      Shape edge = Segment{p[j], p[i]};
      add({edge, bounds(edge), 0, kNone, kBoundaryEntry, true});
    }
    boundaryEdges_ += p.size();
  }
}

void CollisionIndex::removeOwner(uint64_t owner) {
  auto it = owners_.find(owner);
  if (it == owners_.end()) return;
  for (uint32_t i = it->second; i != kNone; i = entries_[i].previousOfOwner) {
    Entry& e = entries_[i];
    e.alive = false;
    extentSum_ -= extent(e.box);
    --live_;
    ++dead_;
  }
  owners_.erase(it);
  if (dead_ > std::max<size_t>(live_, 64)) rebuild();
}

size_t CollisionIndex::countOf(uint64_t owner) const {
  auto it = owners_.find(owner);
  size_t n = 0;
  if (it != owners_.end())
    for (uint32_t i = it->second; i != kNone; i = entries_[i].previousOfOwner) n += entries_[i].alive;
  return n;
}

void CollisionIndex::clear() { *this = CollisionIndex(); }

void CollisionIndex::rebuild() {
  // Compacting away removed entries renumbers them, so the owner chains are rebuilt then.
  if (dead_ > 0) {
    std::erase_if(entries_, [](const Entry& e) { return !e.alive; });
    dead_ = 0;
    owners_.clear();
    for (uint32_t i = 0; i < entries_.size(); ++i) {
      Entry& e = entries_[i];
      if (e.id == kBoundaryEntry) continue;
      auto [it, fresh] = owners_.try_emplace(e.owner, kNone);
      e.previousOfOwner = it->second;
      it->second = i;
    }
  }
  Box scene;
  for (const Entry& e : entries_) scene.add(e.box);
  cells_.clear();
  nodes_.clear();
  large_.clear();
  rebuiltAt_ = live_;
  if (scene.empty()) {
    grid_ = {};
    nx_ = ny_ = 0;
    return;
  }
  // Grow by half the extent on each side so that a growing scene rebuilds O(log) times.
  double size = extent(scene);
  double pad = size > 0 ? size / 2 : std::max(1.0, scene.magnitude());
  grid_ = scene.expanded(pad);
  // At most about 4 cells per shape over the scene (16 over the padded grid).
  double maxCells = 4.0 * static_cast<double>(entries_.size()) + 64;
  double typical = extentSum_ / static_cast<double>(std::max<size_t>(live_, 1));
  cell_ = std::max(typical, (size > 0 ? size : extent(grid_)) / std::sqrt(maxCells));
  inverseCell_ = 1 / cell_;
  nx_ = std::max(1, static_cast<int>(std::ceil((grid_.max.x - grid_.min.x) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((grid_.max.y - grid_.min.y) / cell_)));
  cells_.assign(size_t(nx_) * size_t(ny_), kNone);
  nodes_.reserve(2 * entries_.size());
  for (uint32_t i = 0; i < entries_.size(); ++i) place(i);
}

Box CollisionIndex::Node::box() const {
  if (!segment) return {a, b};
  return {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
}

void CollisionIndex::place(uint32_t index) {
  const Entry& e = entries_[index];
  CellRange r = cellRange(e.box);
  if (r.count() > kLargeShapeCells) {
    large_.push_back(index);
    return;
  }
  Node node{e.box.min, e.box.max, e.owner, e.id, index, kNone, r.x0, r.y0, false};
  if (auto* s = std::get_if<Segment>(&e.shape)) {
    node.a = s->a;
    node.b = s->b;
    node.segment = true;
  }
  for (int y = r.y0; y <= r.y1; ++y)
    for (int x = r.x0; x <= r.x1; ++x) {
      uint32_t& head = cells_[size_t(y) * nx_ + x];
      node.next = head;
      head = static_cast<uint32_t>(nodes_.size());
      nodes_.push_back(node);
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
    const Entry& e = entries_[i];
    if (e.alive && match(e.owner, e.id) && e.box.overlaps(box) && intersects(shape, e.shape, eps)) {
      const Segment* s = std::get_if<Segment>(&e.shape);
      if (!s || !atJoint(*s, e.id)) return true;
    }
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
        const Node& node = nodes_[n];
        Box nodeBox = node.box();
        if (!nodeBox.overlaps(box) || !match(node.owner, node.id)) continue;
        // A shape listed in several cells of the range is tested in the first one only.
        if (x != std::max(cellX(nodeBox.min.x), r.x0) || y != std::max(cellY(nodeBox.min.y), r.y0))
          continue;
        const Entry& e = entries_[node.entry];
        bool hit = node.segment ? hitsSegment({node.a, node.b}) && !atJoint({node.a, node.b}, node.id)
                                : intersects(shape, e.shape, eps);
        if (hit && e.alive) return true;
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
