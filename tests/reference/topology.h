// Topology: the connections between modules of paper Section 5.1. A connection goes one way,
// from m1 to m2, and carries a label, an integer or a string (1 and "1" are different labels).
// Per (module, label) the connections form a cyclic ordered array of neighbours: the previous
// of the first is the last. It knows nothing of JavaScript or of the Engine: modules are ids.
//
// The reference model of the Topology that scriptals use (src/script/js/topology.js): written
// independently of it, it is what tests/script/topology_diff_test.cpp checks the JS one against
// and what bench/topology times it against. Production code does not use it.
//
// Semantics chosen where the paper is silent:
// - A neighbour may appear more than once in an array; every call that names an existing
//   neighbour acts on its first occurrence. An empty array is the same as no array.
// - remove(m1[, label[, m2]]) removes outgoing connections only; removing a connection that
//   is not there does nothing. removeModule(m) also removes every connection pointing at m,
//   which is what removing a module from the engine needs.
// - move(moduleTo, moduleFrom) makes moduleTo take moduleFrom's place: every array that
//   contains moduleFrom (of any module, moduleFrom and moduleTo included) contains moduleTo
//   at the same positions instead, and moduleFrom's arrays are appended to moduleTo's arrays
//   of the same labels; moduleFrom is left with no connections. Listing 6 (Loop subdivision)
//   relies on both halves: the new vertex gets the old vertex's ring, and the neighbours'
//   rings name the new vertex, so that insert() can replace it there.
// - The …Old queries see the topology as it was at the last beginStep(). The first change of
//   a module's connections within a step saves that module's arrays (copy on write per
//   module), so beginStep costs the number of modules changed in the previous step.
// - Under setDelayedUpdates(true) every change is recorded and applied, in the order made, by
//   applyDelayed(); queries see the topology without the recorded changes until then. Ids are
//   checked when the change is made; a change that no longer applies (addBefore a neighbour
//   that is gone) throws from applyDelayed, and the changes recorded after it are dropped.
//   Module removals are deferred by the engine through delayRemoval / takeDelayedRemovals;
//   removeModule itself, which the engine calls when it does remove the module (after
//   applyDelayed), always applies at once.
// - Module id 0 is never a module: passing it anywhere is an EngineError, as is naming, in
//   getPrevious, getNext, addBefore, addAfter or replace, a neighbour m1 does not have.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <variant>
#include <vector>

#include "render/render_api.h"

namespace deco {

using Label = std::variant<int64_t, std::string>;

// A label from a number (a JS number arrives as a double): only integers are labels.
Label labelFromNumber(double value);

class Topology {
 public:
  using Neighbours = std::vector<ModuleId>;

  // Adding connections: add and addLast append, addFirst prepends; addBefore / addAfter put m2
  // next to m1's neighbour `existing`. setAll replaces the whole array (empty: removes it).
  void add(ModuleId m1, const Label& label, ModuleId m2);
  void addFirst(ModuleId m1, const Label& label, ModuleId m2);
  void addLast(ModuleId m1, const Label& label, ModuleId m2);
  void addBefore(ModuleId m1, const Label& label, ModuleId existing, ModuleId m2);
  void addAfter(ModuleId m1, const Label& label, ModuleId existing, ModuleId m2);
  void setAll(ModuleId m1, const Label& label, Neighbours neighbours);

  // Removing and changing connections.
  void remove(ModuleId m1);
  void remove(ModuleId m1, const Label& label);
  void remove(ModuleId m1, const Label& label, ModuleId m2);
  void removeModule(ModuleId m);
  void replace(ModuleId m1, const Label& label, ModuleId oldModule, ModuleId newModule);
  void move(ModuleId moduleTo, ModuleId moduleFrom);

  // Queries of the current topology; get is getFirst.
  std::optional<ModuleId> get(ModuleId m1, const Label& label) const;
  std::optional<ModuleId> getFirst(ModuleId m1, const Label& label) const;
  std::optional<ModuleId> getLast(ModuleId m1, const Label& label) const;
  // The neighbour before / after m2 in m1's cyclic array (m2 must be there).
  ModuleId getPrevious(ModuleId m1, const Label& label, ModuleId m2) const;
  ModuleId getNext(ModuleId m1, const Label& label, ModuleId m2) const;
  Neighbours getAll(ModuleId m1, const Label& label) const;
  bool isConnected(ModuleId m1, const Label& label, ModuleId m2) const;

  // The same queries of the topology at the last beginStep().
  std::optional<ModuleId> getOld(ModuleId m1, const Label& label) const;
  std::optional<ModuleId> getFirstOld(ModuleId m1, const Label& label) const;
  std::optional<ModuleId> getLastOld(ModuleId m1, const Label& label) const;
  ModuleId getPreviousOld(ModuleId m1, const Label& label, ModuleId m2) const;
  ModuleId getNextOld(ModuleId m1, const Label& label, ModuleId m2) const;
  Neighbours getAllOld(ModuleId m1, const Label& label) const;
  bool isConnectedOld(ModuleId m1, const Label& label, ModuleId m2) const;

  // The start of a simulation step: the current topology becomes the Old one.
  void beginStep();

  // kDelayedUpdates. Turning it off first applies the recorded changes, keeping their order.
  void setDelayedUpdates(bool on);
  bool delayedUpdates() const { return delayed_; }
  void applyDelayed();
  // Module removals the engine defers to the end of the produce pass, in request order, each
  // id once.
  void delayRemoval(ModuleId m);
  std::vector<ModuleId> takeDelayedRemovals();

 private:
  struct LabelledNeighbours {
    Label label;
    Neighbours neighbours;
  };
  // One module's arrays, one per label.
  using Connections = std::vector<LabelledNeighbours>;
  using Change = std::function<void(Topology&)>;

  enum class View { Current, Old };
  const Neighbours* find(ModuleId m1, const Label& label, View view) const;
  std::optional<ModuleId> first(const char* method, ModuleId m1, const Label& label, View view) const;
  std::optional<ModuleId> last(const char* method, ModuleId m1, const Label& label, View view) const;
  ModuleId around(const char* method, ModuleId m1, const Label& label, ModuleId m2, View view, int direction) const;
  Neighbours all(const char* method, ModuleId m1, const Label& label, View view) const;
  bool connected(const char* method, ModuleId m1, const Label& label, ModuleId m2, View view) const;

  // Applies a change now, or records it under delayed updates.
  template <typename Apply>
  void change(Apply&& apply) {
    if (delayed_) {
      pending_.emplace_back(std::forward<Apply>(apply));
    } else {
      apply(*this);
    }
  }
  // The editing primitives; each keeps saved_ and incoming_ up to date.
  Connections& edit(ModuleId m1);
  Neighbours& edit(ModuleId m1, const Label& label);
  void dropEmpty(ModuleId m1);
  static constexpr size_t kEnd = SIZE_MAX;  // an insert position: append
  void insert(ModuleId m1, const Label& label, size_t position, ModuleId m2);
  void insertNextTo(const char* method, ModuleId m1, const Label& label, ModuleId existing, ModuleId m2, size_t offset);
  void assign(ModuleId m1, const Label& label, Neighbours neighbours);
  void erase(ModuleId m1, const Label& label);
  void erase(ModuleId m1);
  void link(ModuleId from, ModuleId to);
  void unlink(ModuleId from, ModuleId to);
  void repoint(ModuleId from, ModuleId to);

  std::unordered_map<ModuleId, Connections> current_;
  // The Old arrays of the modules changed since beginStep (empty: it had none).
  std::unordered_map<ModuleId, Connections> saved_;
  // For each module, the modules whose arrays contain it, with the number of occurrences.
  std::unordered_map<ModuleId, std::unordered_map<ModuleId, uint32_t>> incoming_;
  bool delayed_ = false;
  std::vector<Change> pending_;
  std::vector<ModuleId> removals_;
  std::unordered_set<ModuleId> removalSet_;
};

}  // namespace deco
