// A native vertex-vertex Loop subdivision, for bench/loop: the algorithm of
// scriptals/paper/loop-subdivision.js (the paper's Listing 6 as corrected there, with its
// boundary and crease rules), call for call in the same order, on a Topology of rings built
// for speed. It measures what a vv-system costs by itself, apart from what the scriptal's
// runtime (JavaScript, the engine, topology.js) adds; tests/reference/topology.h is the
// reference model of the scriptal's Topology, written for clarity, not this.
//
// The Topology: per label ("vertex", "boundary", "crease") and module id, a cyclic array of
// neighbour ids in one append-only pool of that label, with the Topology calls the scriptal
// makes (getAll / getAllOld, getPrevious, getNext, isConnected, setAll, replace, move). The
// …Old queries see the rings as they were at the start of the produce pass, copy on write: a
// ring's first change in a pass saves its place in the pool, and a ring that lies below the
// pass's start in the pool is copied before it is edited in place, so the saved one stays as
// it was. No hash maps; modules are ids in creation order with their position, generation and
// successor in arrays by id; every module removes itself in its produce (Listing 6), so the
// next pass's modules are those the pass added, in order, as in the engine.
//
// One simplification against topology.js: `move(to, from)` finds the rings that hold `from`
// among `from`'s own neighbours. That is right here because a mesh's rings are symmetric (q is
// in p's ring under a label exactly when p is in q's) wherever an old vertex, the only `from`,
// is involved: the one ring a pass leaves unanswered for a while, a mid-edge vertex's completed
// before its neighbours', names new vertices only. The scriptal's Topology, a directed graph,
// keeps lists of sources for that instead.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/vv_mesh.h"         // MeshLoader's rings
#include "reference/half_edge_loop.h"  // only its Mesh and vector helpers (add, scale)

namespace vvloop {

using loopref::add;
using loopref::Mesh;
using loopref::scale;
using loopref::Vec;

// Where a module's ring under one label is, in its label's pool.
struct RingSlot {
  static constexpr uint32_t kUnsaved = UINT32_MAX;
  uint32_t off = 0, size = 0;                   // the ring now: pool[off, off + size)
  uint32_t savedOff = 0, savedSize = kUnsaved;  // the Old ring, once changed in this pass
};

// The rings of one label. A module has slots here from its first ring under the label on (the
// slots grow to the largest such id), so a label few modules use costs the others nothing.
class Rings {
 public:
  // Room for rings of `modules` more modules and `entries` more ring entries.
  void reserve(size_t modules, size_t entries) {
    slots_.reserve(slots_.size() + modules);
    pool_.reserve(pool_.size() + entries);
  }
  // The number of entries of the rings of `ids`.
  size_t entries(const std::vector<int>& ids) const {
    size_t n = 0;
    for (int id : ids) n += size(id);
    return n;
  }

  // A produce pass starts: the rings as they are now are the Old ones of this pass.
  void beginPass() {
    for (int id : changed_) slots_[id].savedSize = kUnsaved;
    changed_.clear();
    mark_ = static_cast<uint32_t>(pool_.size());
  }

  uint32_t size(int id) const { return slot(id).size; }
  int at(int id, uint32_t i) const { return pool_[slot(id).off + i]; }

  // getAll / getAllOld: the ring, copied into `out`.
  void all(int id, std::vector<int>& out) const { copy(slot(id).off, slot(id).size, out); }
  void allOld(int id, std::vector<int>& out) const {
    const Slot& s = slot(id);
    if (s.savedSize != kUnsaved) copy(s.savedOff, s.savedSize, out);
    else copy(s.off, s.size, out);
  }

  // The position of q's first occurrence in id's ring, -1 if none.
  int indexOf(int id, int q) const {
    const Slot& s = slot(id);
    for (uint32_t i = 0; i < s.size; ++i)
      if (pool_[s.off + i] == q) return static_cast<int>(i);
    return -1;
  }
  bool isConnected(int id, int q) const { return indexOf(id, q) >= 0; }
  int previous(int id, int q) const {
    uint32_t n = size(id);
    return at(id, (found(id, q) + n - 1) % n);
  }
  int next(int id, int q) const { return at(id, (found(id, q) + 1) % size(id)); }

  void setAll(int id, const int* list, uint32_t n) {
    Slot& s = save(id);
    if (s.off < mark_ || s.size < n) {  // the Old ring's storage, or too small: a new place
      s.off = static_cast<uint32_t>(pool_.size());
      pool_.resize(pool_.size() + n);
    }
    s.size = n;
    std::copy(list, list + n, pool_.begin() + s.off);
  }
  void setAll(int id, std::initializer_list<int> list) {
    setAll(id, list.begin(), static_cast<uint32_t>(list.size()));
  }

  // The first q in id's ring becomes r.
  void replace(int id, int q, int r) {
    uint32_t i = found(id, q);
    pool_[own(id).off + i] = r;
  }

  // move's second half: `to`, which has no ring under this label (a new vertex here), is
  // handed `from`'s, and `from` has none left.
  void takeRing(int to, int from) {
    if (size(from) == 0) return;
    if (size(to) != 0) throw std::logic_error("vv_loop: move into module " + std::to_string(to) + ", which has a ring");
    save(from);
    Slot& t = save(to);  // no reference to from's slot before: saving `to` may grow the slots
    Slot& f = slots_[from];
    t.off = f.off, t.size = f.size;
    f.off = f.size = 0;
  }

 private:
  static constexpr uint32_t kUnsaved = RingSlot::kUnsaved;
  using Slot = RingSlot;
  static constexpr Slot kNone{};

  const Slot& slot(int id) const { return static_cast<size_t>(id) < slots_.size() ? slots_[id] : kNone; }
  void copy(uint32_t off, uint32_t n, std::vector<int>& out) const {
    out.assign(pool_.begin() + off, pool_.begin() + off + n);
  }
  uint32_t found(int id, int q) const {
    int i = indexOf(id, q);
    if (i < 0) throw std::logic_error("vv_loop: module " + std::to_string(q) + " is not a neighbour of " + std::to_string(id));
    return static_cast<uint32_t>(i);
  }
  // Before a ring's first change in this pass: its place is its Old ring's.
  Slot& save(int id) {
    if (static_cast<size_t>(id) >= slots_.size()) slots_.resize(id + 1);
    Slot& s = slots_[id];
    if (s.savedSize == kUnsaved) {
      s.savedOff = s.off, s.savedSize = s.size;
      changed_.push_back(id);
    }
    return s;
  }
  // Before an edit in place: a ring still in the Old storage is copied to the pool's end.
  Slot& own(int id) {
    Slot& s = save(id);
    if (s.off < mark_) {
      auto off = static_cast<uint32_t>(pool_.size());
      pool_.resize(pool_.size() + s.size);
      std::copy(pool_.begin() + s.off, pool_.begin() + s.off + s.size, pool_.begin() + off);
      s.off = off;
    }
    return s;
  }

  std::vector<int> pool_;
  std::vector<Slot> slots_;
  std::vector<int> changed_;  // the ids whose Old ring is saved in this pass
  uint32_t mark_ = 0;         // the pool's size at the pass's start: what lies below is Old
};

enum Label { kVertex, kBoundary, kCrease, kLabels };

class Topology {
 public:
  Rings& operator[](Label l) { return rings_[l]; }
  void beginPass() {
    for (Rings& r : rings_) r.beginPass();
  }
  // `to` takes `from`'s place in every ring, and `from`'s rings (topology.js appends them to
  // any `to` has; here `to` has none).
  void move(int to, int from) {
    for (Rings& r : rings_) {
      for (uint32_t i = 0; i < r.size(from); ++i) r.replace(r.at(from, i), from, to);
      r.takeRing(to, from);
    }
  }

 private:
  Rings rings_[kLabels];
};

// The vv-system: the modules (vertices) and the Topology.
class LoopSystem {
 public:
  // One module per vertex of `mesh` on a face, connected as MeshLoader connects them: the rings
  // under "vertex" and "boundary" are buildVvMesh's (src/geometry/vv_mesh.h), those under
  // "crease" the neighbours across mesh.creases, in ring order.
  explicit LoopSystem(const Mesh& mesh) {
    deco::ObjMesh obj;
    for (const Vec& p : mesh.points) obj.positions.push_back({p[0], p[1], p[2]});
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
      const loopref::Tri& t = mesh.faces[f];
      obj.faces.push_back({{uint32_t(t[0]), uint32_t(t[1]), uint32_t(t[2])}, 0, static_cast<int>(f + 1)});
    }
    deco::VvMesh vv = deco::buildVvMesh(obj, {.creaseAngleDegrees = 180});  // no creases by angle
    std::vector<std::vector<int>> creases(mesh.points.size());
    for (auto [a, b] : mesh.creases) creases[a].push_back(b), creases[b].push_back(a);
    for (size_t v = 0; v < vv.positions.size(); ++v) addModule({vv.positions[v].x, vv.positions[v].y, vv.positions[v].z}, 0);
    auto connect = [&](Label label, int id, const std::vector<int>& list) {
      if (!list.empty()) topology_[label].setAll(id, list.data(), static_cast<uint32_t>(list.size()));
    };
    for (size_t v = 0; v < vv.positions.size(); ++v) {
      std::vector<int> ring(vv.vertex[v].begin(), vv.vertex[v].end()), crease;
      const std::vector<int>& across = creases[vv.objIndex[v]];
      for (int q : ring)
        if (std::find(across.begin(), across.end(), static_cast<int>(vv.objIndex[q])) != across.end()) crease.push_back(q);
      int id = static_cast<int>(v);
      connect(kVertex, id, ring);
      connect(kBoundary, id, std::vector<int>(vv.boundary[v].begin(), vv.boundary[v].end()));
      connect(kCrease, id, crease);
    }
  }

  // One produce pass: every vertex subdivides its part of the mesh.
  void step() {
    topology_.beginPass();
    std::vector<int> order = std::move(added_);
    added_.clear();
    reserve(order);
    for (int id : order) produce(id);
  }

  // The triangles (v, q, r) of consecutive neighbours, each taken once by its smallest vertex
  // (the scriptal's render), and the positions, vertices numbered in module order.
  Mesh mesh() {
    Mesh out;
    std::vector<int> index(position_.size(), -1), ring;
    for (int id : added_) {
      index[id] = static_cast<int>(out.points.size());
      out.points.push_back(position_[id]);
    }
    for (int id : added_) {
      topology_[kVertex].all(id, ring);
      size_t n = ring.size(), faces = topology_[kBoundary].size(id) > 0 ? n - 1 : n;
      for (size_t i = 0; i < faces; ++i) {
        int q = ring[i], r = ring[(i + 1) % n];
        if (id < q && id < r) out.faces.push_back({index[id], index[q], index[r]});
      }
    }
    return out;
  }

 private:
  // Room for what a pass over `order` adds, as the half-edge reference reserves its output: a
  // module per vertex and per edge (half the ring entries), whose rings take an entry per old
  // ring entry (the Old ring copied once) and 2 + 6 per edge vertex (its two setAll); boundary
  // and crease rings grow as they need.
  void reserve(const std::vector<int>& order) {
    size_t entries = topology_[kVertex].entries(order), modules = order.size() + entries / 2;
    position_.reserve(position_.size() + modules);
    generation_.reserve(generation_.size() + modules);
    successor_.reserve(successor_.size() + modules);
    added_.reserve(modules);
    topology_[kVertex].reserve(modules, entries + 8 * (entries / 2));
  }

  int addModule(Vec p, int generation) {
    int id = static_cast<int>(position_.size());
    position_.push_back(p);
    generation_.push_back(generation);
    successor_.push_back(-1);
    added_.push_back(id);
    return id;
  }
  static double loopWeight(size_t n) {
    double c = 3.0 / 8 + 0.25 * std::cos(2 * std::numbers::pi / static_cast<double>(n));
    return (5.0 / 8 - c * c) / static_cast<double>(n);
  }
  static bool contains(const std::vector<int>& list, int q) { return std::find(list.begin(), list.end(), q) != list.end(); }

  // Listing 6's insert: v between p and q under label l.
  void insert(Label l, int v, int p, int q) {
    Rings& r = topology_[l];
    r.setAll(v, {p, q});
    r.replace(q, p, v);
    r.replace(p, q, v);
  }

  void produce(int self) {
    Rings &vertex = topology_[kVertex], &boundaryRings = topology_[kBoundary];
    vertex.allOld(self, neighbors_);
    boundaryRings.allOld(self, boundary_);
    topology_[kCrease].allOld(self, crease_);
    sharp_.assign(boundary_.begin(), boundary_.end());
    sharp_.insert(sharp_.end(), crease_.begin(), crease_.end());
    size_t n = neighbors_.size();
    const Vec p = position_[self];
    const int generation = generation_[self];

    Vec pos;
    if (sharp_.size() == 2) {
      pos = add(scale(3.0 / 4, p), scale(1.0 / 8, add(position_[sharp_[0]], position_[sharp_[1]])));
    } else if (sharp_.size() > 2) {
      pos = p;
    } else {
      double w = loopWeight(n);
      Vec sum{0, 0, 0};
      for (int q : neighbors_) sum = add(sum, position_[q]);
      pos = add(scale(1 - static_cast<double>(n) * w, p), scale(w, sum));
    }

    int newVertex = addModule(pos, generation + 1);
    topology_.move(newVertex, self);
    successor_[self] = newVertex;

    for (size_t i = 0; i < n; ++i) {
      int q = neighbors_[i];
      if (successor_[q] >= 0) continue;  // q made this edge's vertex already
      bool onBoundary = contains(boundary_, q), onCrease = contains(crease_, q);
      Vec vpos;
      if (onBoundary || onCrease) {
        vpos = scale(1.0 / 2, add(p, position_[q]));
      } else {
        int r = neighbors_[(i + n - 1) % n], s = neighbors_[(i + 1) % n];
        vpos = add(scale(3.0 / 8, add(p, position_[q])), scale(1.0 / 8, add(position_[r], position_[s])));
      }
      int edgeVertex = addModule(vpos, generation + 1);
      insert(kVertex, edgeVertex, newVertex, q);
      if (onBoundary) insert(kBoundary, edgeVertex, newVertex, q);
      if (onCrease) insert(kCrease, edgeVertex, newVertex, q);
    }

    // Complete the rings of the mid-edge vertices whose both ends now exist; newVertex's ring
    // is all mid-edge vertices now, and stays as it is in this loop.
    vertex.all(newVertex, ring_);
    size_t m = ring_.size();
    for (size_t i = 0; i < m; ++i) {
      int midEdge = ring_[i], before = ring_[(i + m - 1) % m], after = ring_[(i + 1) % m];
      int edgeNeighbor = vertex.previous(midEdge, newVertex);  // the old edge's other end
      if (generation_[edgeNeighbor] == generation) continue;    // not created yet
      if (!boundary_.empty() && boundaryRings.isConnected(midEdge, newVertex)) {
        // An open fan over the one face of the edge, from boundary neighbour to boundary neighbour.
        if (i == 0) {
          vertex.setAll(midEdge, {edgeNeighbor, vertex.previous(edgeNeighbor, midEdge), after, newVertex});
          boundaryRings.setAll(midEdge, {edgeNeighbor, newVertex});
        } else {
          vertex.setAll(midEdge, {newVertex, before, vertex.next(edgeNeighbor, midEdge), edgeNeighbor});
          boundaryRings.setAll(midEdge, {newVertex, edgeNeighbor});
        }
      } else {
        vertex.setAll(midEdge, {newVertex, before, vertex.next(edgeNeighbor, midEdge), edgeNeighbor,
                                vertex.previous(edgeNeighbor, midEdge), after});
      }
    }
    // engine.removeModule(this): it is not among the next pass's modules (added_).
  }

  std::vector<Vec> position_;
  std::vector<int> generation_, successor_;  // by id; successor -1 until the vertex is processed
  Topology topology_;
  std::vector<int> added_;  // the modules added since the last pass began, in order
  std::vector<int> neighbors_, boundary_, crease_, sharp_, ring_;  // produce's scratch, reused
};

}  // namespace vvloop
