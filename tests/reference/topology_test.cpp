// Tests of the reference deco::Topology (tests/reference/topology.h; paper Section 5.1 and Appendix H): the add
// variants and their positions, cyclic previous / next, replace, the remove variants,
// removeModule, integer and string labels, the …Old queries, delayed updates and removals,
// move, the error messages; and Loop subdivision of an octahedron written as the vv-system of
// Listing 6 against an independent indexed-mesh Loop subdivision.
#include "reference/topology.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/engine.h"

namespace deco::test {
namespace {

using Ids = Topology::Neighbours;
const Label kVertex = std::string("vertex");

// The message of the EngineError that `call` throws.
template <typename Call>
std::string errorOf(Call call) {
  try {
    call();
  } catch (const EngineError& error) {
    return error.what();
  }
  return "no EngineError";
}

TEST(TopologyAdd, AppendsAndPlacesFirstBeforeAfter) {
  Topology t;
  t.add(1, kVertex, 2);
  t.add(1, kVertex, 3);
  t.addLast(1, kVertex, 4);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{2, 3, 4}));
  t.addFirst(1, kVertex, 5);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{5, 2, 3, 4}));
  t.addBefore(1, kVertex, 5, 6);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{6, 5, 2, 3, 4}));
  t.addAfter(1, kVertex, 4, 7);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{6, 5, 2, 3, 4, 7}));
  t.addAfter(1, kVertex, 2, 8);
  t.addBefore(1, kVertex, 3, 9);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{6, 5, 2, 8, 9, 3, 4, 7}));
}

TEST(TopologyAdd, IsOneDirectional) {
  Topology t;
  t.add(1, kVertex, 2);
  EXPECT_TRUE(t.isConnected(1, kVertex, 2));
  EXPECT_FALSE(t.isConnected(2, kVertex, 1));
  EXPECT_EQ(t.get(2, kVertex), std::nullopt);
}

TEST(TopologyQuery, FirstLastAndCyclicPreviousNext) {
  Topology t;
  t.setAll(1, kVertex, {2, 3, 4});
  EXPECT_EQ(t.get(1, kVertex), 2u);
  EXPECT_EQ(t.getFirst(1, kVertex), 2u);
  EXPECT_EQ(t.getLast(1, kVertex), 4u);
  EXPECT_EQ(t.getNext(1, kVertex, 2), 3u);
  EXPECT_EQ(t.getNext(1, kVertex, 3), 4u);
  EXPECT_EQ(t.getNext(1, kVertex, 4), 2u);      // the next of the last is the first
  EXPECT_EQ(t.getPrevious(1, kVertex, 2), 4u);  // the previous of the first is the last
  EXPECT_EQ(t.getPrevious(1, kVertex, 4), 3u);
  t.setAll(5, kVertex, {6});
  EXPECT_EQ(t.getNext(5, kVertex, 6), 6u);
  EXPECT_EQ(t.getPrevious(5, kVertex, 6), 6u);
}

TEST(TopologyQuery, MissingResultsAreNone) {
  Topology t;
  EXPECT_EQ(t.get(1, kVertex), std::nullopt);
  EXPECT_EQ(t.getFirst(1, kVertex), std::nullopt);
  EXPECT_EQ(t.getLast(1, kVertex), std::nullopt);
  EXPECT_TRUE(t.getAll(1, kVertex).empty());
  EXPECT_FALSE(t.isConnected(1, kVertex, 2));
}

TEST(TopologyLabel, IntegerAndStringLabelsAreDistinct) {
  Topology t;
  t.add(1, Label{int64_t{1}}, 2);
  t.add(1, Label{std::string("1")}, 3);
  t.add(1, Label{int64_t{2}}, 4);
  EXPECT_EQ(t.getAll(1, Label{int64_t{1}}), Ids{2});
  EXPECT_EQ(t.getAll(1, Label{std::string("1")}), Ids{3});
  EXPECT_EQ(t.getAll(1, Label{int64_t{2}}), Ids{4});
  EXPECT_FALSE(t.isConnected(1, Label{std::string("1")}, 2));
  t.remove(1, Label{int64_t{1}});
  EXPECT_EQ(t.getAll(1, Label{std::string("1")}), Ids{3});
}

TEST(TopologyLabel, FromNumberAcceptsOnlyIntegers) {
  EXPECT_EQ(labelFromNumber(3.0), Label{int64_t{3}});
  EXPECT_EQ(labelFromNumber(-7.0), Label{int64_t{-7}});
  EXPECT_EQ(errorOf([] { labelFromNumber(1.5); }), "Topology: a label is an integer or a string, not 1.5");
  EXPECT_NE(errorOf([] { labelFromNumber(NAN); }), "no EngineError");
  EXPECT_NE(errorOf([] { labelFromNumber(1e300); }), "no EngineError");
}

TEST(TopologyReplace, KeepsThePosition) {
  Topology t;
  t.setAll(1, kVertex, {2, 3, 4});
  t.replace(1, kVertex, 3, 9);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{2, 9, 4}));
  EXPECT_FALSE(t.isConnected(1, kVertex, 3));
}

TEST(TopologyRemove, OneConnectionOneLabelOrAllOfAModule) {
  Topology t;
  t.setAll(1, kVertex, {2, 3, 4});
  t.add(1, Label{int64_t{0}}, 5);
  t.add(2, kVertex, 1);
  t.remove(1, kVertex, 3);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{2, 4}));
  t.remove(1, kVertex, 8);  // not there: nothing happens
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{2, 4}));
  t.remove(1, kVertex);
  EXPECT_TRUE(t.getAll(1, kVertex).empty());
  EXPECT_EQ(t.get(1, Label{int64_t{0}}), 5u);
  t.remove(1);
  EXPECT_EQ(t.get(1, Label{int64_t{0}}), std::nullopt);
  EXPECT_TRUE(t.isConnected(2, kVertex, 1));  // remove(m1) leaves incoming connections
}

TEST(TopologyRemove, RemoveModuleAlsoRemovesIncomingConnections) {
  Topology t;
  t.setAll(1, kVertex, {2, 3});
  t.setAll(2, kVertex, {1, 3, 1});
  t.add(3, Label{int64_t{7}}, 1);
  t.add(1, kVertex, 1);
  t.removeModule(1);
  EXPECT_TRUE(t.getAll(1, kVertex).empty());
  EXPECT_EQ(t.getAll(2, kVertex), Ids{3});
  EXPECT_EQ(t.get(3, Label{int64_t{7}}), std::nullopt);
  // The bookkeeping of incoming connections stays right after the removal.
  t.add(2, kVertex, 1);
  t.removeModule(1);
  EXPECT_EQ(t.getAll(2, kVertex), Ids{3});
}

TEST(TopologyMove, TakesOverOutgoingAndIncomingConnections) {
  Topology t;
  t.setAll(1, kVertex, {2, 3, 4});
  t.add(1, Label{int64_t{5}}, 6);
  t.setAll(2, kVertex, {4, 1, 3});
  t.setAll(3, kVertex, {1});
  t.add(9, kVertex, 8);
  t.move(9, 1);
  EXPECT_TRUE(t.getAll(1, kVertex).empty());
  EXPECT_EQ(t.get(1, Label{int64_t{5}}), std::nullopt);
  EXPECT_EQ(t.getAll(9, kVertex), (Ids{8, 2, 3, 4}));  // appended to 9's own array
  EXPECT_EQ(t.get(9, Label{int64_t{5}}), 6u);
  EXPECT_EQ(t.getAll(2, kVertex), (Ids{4, 9, 3}));  // re-pointed in place
  EXPECT_EQ(t.getAll(3, kVertex), Ids{9});
  // The moved connections are tracked: removing 9 cleans the re-pointed ones.
  t.removeModule(9);
  EXPECT_EQ(t.getAll(2, kVertex), (Ids{4, 3}));
  EXPECT_TRUE(t.getAll(3, kVertex).empty());
}

TEST(TopologyMove, SelfConnectionsFollowTheModule) {
  Topology t;
  t.setAll(1, kVertex, {1, 2});
  t.move(3, 1);
  EXPECT_EQ(t.getAll(3, kVertex), (Ids{3, 2}));
  t.move(3, 3);
  EXPECT_EQ(t.getAll(3, kVertex), (Ids{3, 2}));
}

TEST(TopologyOld, SeesTheTopologyOfTheStepStart) {
  Topology t;
  t.setAll(1, kVertex, {2, 3, 4});
  t.beginStep();
  t.replace(1, kVertex, 3, 9);
  t.add(1, kVertex, 5);
  t.add(7, kVertex, 8);
  t.move(10, 1);
  EXPECT_EQ(t.getAll(10, kVertex), (Ids{2, 9, 4, 5}));
  EXPECT_EQ(t.getAllOld(1, kVertex), (Ids{2, 3, 4}));
  EXPECT_EQ(t.getOld(1, kVertex), 2u);
  EXPECT_EQ(t.getFirstOld(1, kVertex), 2u);
  EXPECT_EQ(t.getLastOld(1, kVertex), 4u);
  EXPECT_EQ(t.getPreviousOld(1, kVertex, 2), 4u);
  EXPECT_EQ(t.getNextOld(1, kVertex, 3), 4u);
  EXPECT_TRUE(t.isConnectedOld(1, kVertex, 3));
  EXPECT_FALSE(t.isConnectedOld(1, kVertex, 9));
  EXPECT_TRUE(t.getAllOld(10, kVertex).empty());
  EXPECT_EQ(t.getOld(7, kVertex), std::nullopt);
  // A second change in the same step keeps the first saved state.
  t.remove(10);
  EXPECT_EQ(t.getAllOld(1, kVertex), (Ids{2, 3, 4}));
  t.beginStep();
  EXPECT_TRUE(t.getAllOld(1, kVertex).empty());
  EXPECT_EQ(t.getAllOld(7, kVertex), Ids{8});
}

TEST(TopologyOld, UnchangedModulesAnswerFromTheCurrentState) {
  Topology t;
  t.setAll(1, kVertex, {2, 3});
  t.beginStep();
  EXPECT_EQ(t.getAllOld(1, kVertex), (Ids{2, 3}));
  t.beginStep();
  EXPECT_EQ(t.getAllOld(1, kVertex), (Ids{2, 3}));
}

TEST(TopologyDelayed, ChangesWaitForApplyDelayedAndKeepTheirOrder) {
  Topology t;
  t.setAll(1, kVertex, {2, 3});
  t.setDelayedUpdates(true);
  EXPECT_TRUE(t.delayedUpdates());
  t.add(1, kVertex, 4);
  t.addBefore(1, kVertex, 4, 5);  // needs the add before it
  t.replace(1, kVertex, 2, 6);
  t.remove(1, kVertex, 3);
  t.move(7, 1);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{2, 3}));
  EXPECT_TRUE(t.getAll(7, kVertex).empty());
  t.applyDelayed();
  EXPECT_TRUE(t.getAll(1, kVertex).empty());
  EXPECT_EQ(t.getAll(7, kVertex), (Ids{6, 5, 4}));
  t.applyDelayed();  // nothing left
  EXPECT_EQ(t.getAll(7, kVertex), (Ids{6, 5, 4}));
}

TEST(TopologyDelayed, TurningItOffAppliesTheRecordedChanges) {
  Topology t;
  t.setDelayedUpdates(true);
  t.add(1, kVertex, 2);
  t.setDelayedUpdates(false);
  EXPECT_EQ(t.getAll(1, kVertex), Ids{2});
  t.add(1, kVertex, 3);
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{2, 3}));
}

TEST(TopologyDelayed, AChangeThatNoLongerAppliesThrowsFromApplyDelayed) {
  Topology t;
  t.setAll(1, kVertex, {2});
  t.setDelayedUpdates(true);
  t.remove(1, kVertex, 2);
  t.addAfter(1, kVertex, 2, 3);
  t.add(1, kVertex, 4);
  EXPECT_EQ(errorOf([&] { t.applyDelayed(); }),
            "Topology.addAfter: module 2 is not a neighbour of module 1 with label \"vertex\"");
  EXPECT_TRUE(t.getAll(1, kVertex).empty());  // the add after the failed change is dropped
}

TEST(TopologyDelayed, RemoveModuleAppliesAtOnce) {
  Topology t;
  t.setAll(1, kVertex, {2});
  t.add(2, kVertex, 1);
  t.setDelayedUpdates(true);
  t.removeModule(1);
  EXPECT_TRUE(t.getAll(1, kVertex).empty());
  EXPECT_TRUE(t.getAll(2, kVertex).empty());
}

TEST(TopologyDelayed, RemovalsAreQueuedInOrderOnce) {
  Topology t;
  t.delayRemoval(3);
  t.delayRemoval(1);
  t.delayRemoval(3);
  EXPECT_EQ(t.takeDelayedRemovals(), (Ids{3, 1}));
  EXPECT_TRUE(t.takeDelayedRemovals().empty());
  t.delayRemoval(3);
  EXPECT_EQ(t.takeDelayedRemovals(), Ids{3});
}

TEST(TopologyErrors, ModuleIdZero) {
  Topology t;
  EXPECT_EQ(errorOf([&] { t.add(0, kVertex, 1); }), "Topology.add: 0 is not a module id");
  EXPECT_EQ(errorOf([&] { t.add(1, kVertex, 0); }), "Topology.add: 0 is not a module id");
  EXPECT_EQ(errorOf([&] { (void)t.get(0, kVertex); }), "Topology.get: 0 is not a module id");
  EXPECT_EQ(errorOf([&] { (void)t.getAllOld(0, kVertex); }), "Topology.getAllOld: 0 is not a module id");
  EXPECT_EQ(errorOf([&] { t.setAll(1, kVertex, {2, 0}); }), "Topology.setAll: 0 is not a module id");
  EXPECT_EQ(errorOf([&] { t.move(0, 1); }), "Topology.move: 0 is not a module id");
  EXPECT_EQ(errorOf([&] { t.removeModule(0); }), "Topology.removeModule: 0 is not a module id");
  EXPECT_EQ(errorOf([&] { t.delayRemoval(0); }), "Topology.delayRemoval: 0 is not a module id");
  t.setDelayedUpdates(true);  // checked when the change is made, not when applied
  EXPECT_EQ(errorOf([&] { t.remove(0); }), "Topology.remove: 0 is not a module id");
}

TEST(TopologyErrors, NeighbourNotInTheArrayNamesBothIdsAndTheLabel) {
  Topology t;
  t.setAll(1, kVertex, {2, 3});
  EXPECT_EQ(errorOf([&] { (void)t.getPrevious(1, kVertex, 4); }),
            "Topology.getPrevious: module 4 is not a neighbour of module 1 with label \"vertex\"");
  EXPECT_EQ(errorOf([&] { (void)t.getNext(1, Label{int64_t{3}}, 2); }),
            "Topology.getNext: module 2 is not a neighbour of module 1 with label 3");
  EXPECT_EQ(errorOf([&] { (void)t.getNextOld(5, kVertex, 2); }),
            "Topology.getNextOld: module 2 is not a neighbour of module 5 with label \"vertex\"");
  EXPECT_EQ(errorOf([&] { t.addBefore(1, kVertex, 4, 5); }),
            "Topology.addBefore: module 4 is not a neighbour of module 1 with label \"vertex\"");
  EXPECT_EQ(errorOf([&] { t.addAfter(1, kVertex, 4, 5); }),
            "Topology.addAfter: module 4 is not a neighbour of module 1 with label \"vertex\"");
  EXPECT_EQ(errorOf([&] { t.replace(1, kVertex, 4, 5); }),
            "Topology.replace: module 4 is not a neighbour of module 1 with label \"vertex\"");
  EXPECT_EQ(t.getAll(1, kVertex), (Ids{2, 3}));
}

// --- Loop subdivision ------------------------------------------------------------------------

using Vec3 = std::array<double, 3>;

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }

// Loop's weight of each of the n old neighbours on a vertex's new position.
double loopWeight(size_t n) {
  double c = 3.0 / 8.0 + 0.25 * std::cos(2 * std::numbers::pi / static_cast<double>(n));
  return (5.0 / 8.0) / static_cast<double>(n) - c * c / static_cast<double>(n);
}

using Triangle = std::array<size_t, 3>;

// The octahedron, faces counter-clockwise seen from outside.
const std::vector<Vec3> kOctahedronPoints = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
const std::vector<Triangle> kOctahedronFaces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                                {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

// The reference: Loop subdivision of an indexed triangle list with an edge map. Old vertex i
// stays index i; the edge points follow.
struct IndexedMesh {
  std::vector<Vec3> points;
  std::vector<Triangle> faces;
  std::map<std::pair<size_t, size_t>, size_t> edgePoint;  // of the last subdivision

  void subdivide() {
    std::map<std::pair<size_t, size_t>, std::vector<size_t>> opposite;
    std::vector<std::set<size_t>> neighbours(points.size());
    for (const Triangle& f : faces) {
      for (int i = 0; i < 3; ++i) {
        size_t a = f[i], b = f[(i + 1) % 3], c = f[(i + 2) % 3];
        opposite[std::minmax(a, b)].push_back(c);
        neighbours[a].insert(b);
        neighbours[b].insert(a);
      }
    }
    std::vector<Vec3> next(points.size());
    for (size_t v = 0; v < points.size(); ++v) {
      double w = loopWeight(neighbours[v].size());
      Vec3 p = (1 - static_cast<double>(neighbours[v].size()) * w) * points[v];
      for (size_t q : neighbours[v]) p = p + w * points[q];
      next[v] = p;
    }
    edgePoint.clear();
    for (const auto& [edge, across] : opposite) {
      edgePoint[edge] = next.size();
      next.push_back(3.0 / 8.0 * points[edge.first] + 3.0 / 8.0 * points[edge.second] +
                     1.0 / 8.0 * points[across.at(0)] + 1.0 / 8.0 * points[across.at(1)]);
    }
    std::vector<Triangle> split;
    for (const Triangle& f : faces) {
      size_t ab = edgePoint[std::minmax(f[0], f[1])];
      size_t bc = edgePoint[std::minmax(f[1], f[2])];
      size_t ca = edgePoint[std::minmax(f[2], f[0])];
      split.push_back({f[0], ab, ca});
      split.push_back({f[1], bc, ab});
      split.push_back({f[2], ca, bc});
      split.push_back({ab, bc, ca});
    }
    points = std::move(next);
    faces = std::move(split);
  }
};

// Listing 6 run by a minimal stand-in for the engine: the module list, moduleProcessed, the
// deferred removal; vertex positions are kept per id. Each vertex also records which reference
// index it corresponds to, to compare the two subdivisions.
class VvLoop {
 public:
  VvLoop() {
    for (const Vec3& p : kOctahedronPoints) create(p, modules_.size());
    index_ = std::exchange(nextIndex_, {});
    // Around vertex a of face (a, b, c), c follows b: chain these into each vertex's ring.
    std::vector<std::map<ModuleId, ModuleId>> follows(modules_.size());
    for (const Triangle& f : kOctahedronFaces) {
      for (int i = 0; i < 3; ++i) follows[f[i]][modules_[f[(i + 1) % 3]]] = modules_[f[(i + 2) % 3]];
    }
    for (size_t v = 0; v < modules_.size(); ++v) {
      Ids ring{follows[v].begin()->first};
      while (follows[v].at(ring.back()) != ring.front()) ring.push_back(follows[v].at(ring.back()));
      topology.setAll(modules_[v], kVertex, ring);
    }
  }

  // One simulation step: a produce pass over the modules present at its start.
  void step(const IndexedMesh& reference) {
    reference_ = &reference;
    topology.beginStep();
    processed_.clear();
    std::vector<ModuleId> pass = modules_;
    for (ModuleId v : pass) {
      processed_.insert(v);
      produce(v);
    }
    topology.applyDelayed();
    for (ModuleId m : topology.takeDelayedRemovals()) {
      topology.removeModule(m);
      std::erase(modules_, m);
      pos_.erase(m);
    }
    index_ = std::exchange(nextIndex_, {});
  }

  const std::vector<ModuleId>& modules() const { return modules_; }
  const Vec3& position(ModuleId m) const { return pos_.at(m); }
  size_t referenceIndex(ModuleId m) const { return index_.at(m); }

  Topology topology;

 private:
  ModuleId create(const Vec3& p, size_t referenceIndex) {
    ModuleId id = ++lastId_;
    modules_.push_back(id);
    pos_[id] = p;
    nextIndex_[id] = referenceIndex;
    processed_.insert(id);  // created in this pass: not produced in it
    return id;
  }

  // Listing 6's insert: puts v between p and q.
  void insert(ModuleId v, ModuleId p, ModuleId q) {
    topology.setAll(v, kVertex, {p, q});
    topology.replace(q, kVertex, p, v);
    topology.replace(p, kVertex, q, v);
  }

  // Listing 6's Vertex.prototype.produce.
  void produce(ModuleId self) {
    Ids neighbours = topology.getAllOld(self, kVertex);
    size_t n = neighbours.size();
    double w = loopWeight(n);
    ModuleId newVertex = create((1 - static_cast<double>(n) * w) * pos_[self], index_[self]);
    topology.move(newVertex, self);
    for (ModuleId q : neighbours) {
      pos_[newVertex] = pos_[newVertex] + w * pos_[q];
      if (processed_.contains(q)) continue;  // to avoid creating twice
      Vec3 vpos = 3.0 / 8.0 * pos_[self] + 3.0 / 8.0 * pos_[q] +
                  1.0 / 8.0 * pos_[topology.getPreviousOld(self, kVertex, q)] +
                  1.0 / 8.0 * pos_[topology.getNextOld(self, kVertex, q)];
      ModuleId edgeVertex = create(vpos, reference_->edgePoint.at(std::minmax(index_[self], index_[q])));
      insert(edgeVertex, newVertex, q);
    }
    for (ModuleId midEdge : topology.getAll(newVertex, kVertex)) {
      ModuleId edgeNeighbour = topology.getPrevious(midEdge, kVertex, newVertex);
      if (!processed_.contains(edgeNeighbour)) continue;  // edgeNeighbour is not created yet
      topology.setAll(
          midEdge, kVertex,
          {newVertex, topology.getPrevious(newVertex, kVertex, midEdge),
           topology.getNext(edgeNeighbour, kVertex, midEdge), edgeNeighbour,
           topology.getPrevious(edgeNeighbour, kVertex, midEdge), topology.getNext(newVertex, kVertex, midEdge)});
    }
    topology.delayRemoval(self);  // engine.removeModule(this), deferred to the end of the pass
  }

  std::vector<ModuleId> modules_;
  std::map<ModuleId, Vec3> pos_;
  std::map<ModuleId, size_t> index_;      // reference index, this step's numbering
  std::map<ModuleId, size_t> nextIndex_;  // reference index, the next step's numbering
  std::set<ModuleId> processed_;
  const IndexedMesh* reference_ = nullptr;
  ModuleId lastId_ = 0;
};

// The faces of a vv mesh: a face of vertex a's ring is (a, q, next of q); following the
// directed edge a→b to b→(previous of a around b) walks around it.
struct VvFaces {
  std::vector<Triangle> faces;  // as reference indices
  size_t directedEdges = 0;
};

VvFaces facesOf(const VvLoop& mesh) {
  const Topology& t = mesh.topology;
  VvFaces result;
  std::set<std::pair<ModuleId, ModuleId>> visited;
  for (ModuleId a : mesh.modules()) {
    for (ModuleId b : t.getAll(a, kVertex)) {
      ++result.directedEdges;
      EXPECT_TRUE(t.isConnected(b, kVertex, a)) << a << " → " << b << " has no way back";
      if (visited.contains({a, b})) continue;
      std::vector<ModuleId> cycle;
      ModuleId from = a, to = b;
      while (!visited.contains({from, to})) {
        visited.insert({from, to});
        cycle.push_back(from);
        ModuleId after = t.getPrevious(to, kVertex, from);
        from = to;
        to = after;
      }
      // Each directed edge lies in exactly one face: the walk closes where it started.
      EXPECT_EQ(std::make_pair(from, to), std::make_pair(a, b));
      EXPECT_EQ(cycle.size(), 3u);
      if (cycle.size() != 3) continue;
      // The ring order agrees: around a, the face's third vertex follows b.
      EXPECT_EQ(t.getNext(a, kVertex, b), cycle[2]);
      result.faces.push_back(
          {mesh.referenceIndex(cycle[0]), mesh.referenceIndex(cycle[1]), mesh.referenceIndex(cycle[2])});
    }
  }
  return result;
}

// A face as the rotation of its indices that starts with the smallest.
Triangle canonical(Triangle f) {
  while (f[0] > f[1] || f[0] > f[2]) f = {f[1], f[2], f[0]};
  return f;
}

TEST(TopologyLoopSubdivision, ListingSixMatchesAnIndexedMeshSubdivision) {
  IndexedMesh reference{kOctahedronPoints, kOctahedronFaces, {}};
  VvLoop mesh;
  size_t expectedFaces = kOctahedronFaces.size();
  for (int step = 1; step <= 2; ++step) {
    reference.subdivide();
    mesh.step(reference);
    expectedFaces *= 4;
    SCOPED_TRACE("step " + std::to_string(step));

    VvFaces vv = facesOf(mesh);
    size_t vertices = mesh.modules().size();
    size_t edges = vv.directedEdges / 2;
    EXPECT_EQ(vv.faces.size(), expectedFaces);
    EXPECT_EQ(static_cast<long>(vertices) - static_cast<long>(edges) + static_cast<long>(vv.faces.size()), 2);
    EXPECT_EQ(vertices, reference.points.size());

    std::set<Triangle> vvFaces, referenceFaces;
    for (const Triangle& f : vv.faces) vvFaces.insert(canonical(f));
    for (const Triangle& f : reference.faces) referenceFaces.insert(canonical(f));
    EXPECT_EQ(vvFaces, referenceFaces);

    for (ModuleId m : mesh.modules()) {
      const Vec3& expected = reference.points.at(mesh.referenceIndex(m));
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(mesh.position(m)[i], expected[i], 1e-12) << "module " << m;
      }
    }
  }
}

}  // namespace
}  // namespace deco::test
