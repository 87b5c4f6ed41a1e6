// The reference Topology (paper Section 5.1): see topology.h for the semantics. Every change but the
// engine's removeModule goes through change(), which applies it now or records it under
// delayed updates, and every edit of an array goes through edit(), which saves the module's
// Old arrays on its first change in a step.
#include "reference/topology.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "engine/engine.h"

namespace deco {
namespace {

std::string describe(const Label& label) {
  if (const auto* text = std::get_if<std::string>(&label)) return "\"" + *text + "\"";
  return std::to_string(std::get<int64_t>(label));
}

void checkId(const char* method, ModuleId m) {
  if (m == 0) throw EngineError(std::string("Topology.") + method + ": 0 is not a module id");
}

[[noreturn]] void notANeighbour(const char* method, ModuleId m1, const Label& label, ModuleId m2) {
  throw EngineError(std::string("Topology.") + method + ": module " + std::to_string(m2) +
                    " is not a neighbour of module " + std::to_string(m1) + " with label " + describe(label));
}

std::optional<size_t> indexOf(const Topology::Neighbours& neighbours, ModuleId m) {
  auto it = std::find(neighbours.begin(), neighbours.end(), m);
  if (it == neighbours.end()) return std::nullopt;
  return static_cast<size_t>(it - neighbours.begin());
}

}  // namespace

Label labelFromNumber(double value) {
  // 2^63 as a double: the integers in [-2^63, 2^63) are int64_t values.
  constexpr double kLimit = 9223372036854775808.0;
  if (!std::isfinite(value) || std::trunc(value) != value || value < -kLimit || value >= kLimit) {
    std::ostringstream text;
    text.precision(17);
    text << value;
    throw EngineError("Topology: a label is an integer or a string, not " + text.str());
  }
  return static_cast<int64_t>(value);
}

// --- Adding connections ---------------------------------------------------------------------

void Topology::add(ModuleId m1, const Label& label, ModuleId m2) {
  checkId("add", m1);
  checkId("add", m2);
  change([=](Topology& t) { t.insert(m1, label, kEnd, m2); });
}

void Topology::addFirst(ModuleId m1, const Label& label, ModuleId m2) {
  checkId("addFirst", m1);
  checkId("addFirst", m2);
  change([=](Topology& t) { t.insert(m1, label, 0, m2); });
}

void Topology::addLast(ModuleId m1, const Label& label, ModuleId m2) {
  checkId("addLast", m1);
  checkId("addLast", m2);
  change([=](Topology& t) { t.insert(m1, label, kEnd, m2); });
}

void Topology::addBefore(ModuleId m1, const Label& label, ModuleId existing, ModuleId m2) {
  checkId("addBefore", m1);
  checkId("addBefore", existing);
  checkId("addBefore", m2);
  change([=](Topology& t) { t.insertNextTo("addBefore", m1, label, existing, m2, 0); });
}

void Topology::addAfter(ModuleId m1, const Label& label, ModuleId existing, ModuleId m2) {
  checkId("addAfter", m1);
  checkId("addAfter", existing);
  checkId("addAfter", m2);
  change([=](Topology& t) { t.insertNextTo("addAfter", m1, label, existing, m2, 1); });
}

void Topology::setAll(ModuleId m1, const Label& label, Neighbours neighbours) {
  checkId("setAll", m1);
  for (ModuleId m : neighbours) checkId("setAll", m);
  change([m1, label, neighbours = std::move(neighbours)](Topology& t) mutable {
    t.assign(m1, label, std::move(neighbours));
  });
}

// --- Removing and changing connections ------------------------------------------------------

void Topology::remove(ModuleId m1) {
  checkId("remove", m1);
  change([=](Topology& t) { t.erase(m1); });
}

void Topology::remove(ModuleId m1, const Label& label) {
  checkId("remove", m1);
  change([=](Topology& t) { t.erase(m1, label); });
}

void Topology::remove(ModuleId m1, const Label& label, ModuleId m2) {
  checkId("remove", m1);
  checkId("remove", m2);
  change([=](Topology& t) {
    const Neighbours* neighbours = t.find(m1, label, View::Current);
    if (!neighbours) return;
    std::optional<size_t> index = indexOf(*neighbours, m2);
    if (!index) return;
    Neighbours& edited = t.edit(m1, label);
    edited.erase(edited.begin() + static_cast<ptrdiff_t>(*index));
    t.unlink(m1, m2);
    t.dropEmpty(m1);
  });
}

void Topology::removeModule(ModuleId m) {
  checkId("removeModule", m);
  erase(m);
  auto incoming = incoming_.find(m);
  if (incoming == incoming_.end()) return;
  std::vector<ModuleId> sources;
  for (const auto& [source, count] : incoming->second) sources.push_back(source);
  for (ModuleId source : sources) {
    for (LabelledNeighbours& list : edit(source)) {
      size_t before = list.neighbours.size();
      std::erase(list.neighbours, m);
      for (size_t i = list.neighbours.size(); i < before; ++i) unlink(source, m);
    }
    dropEmpty(source);
  }
}

void Topology::replace(ModuleId m1, const Label& label, ModuleId oldModule, ModuleId newModule) {
  checkId("replace", m1);
  checkId("replace", oldModule);
  checkId("replace", newModule);
  change([=](Topology& t) {
    const Neighbours* neighbours = t.find(m1, label, View::Current);
    std::optional<size_t> index;
    if (neighbours) index = indexOf(*neighbours, oldModule);
    if (!index) notANeighbour("replace", m1, label, oldModule);
    t.edit(m1, label)[*index] = newModule;
    t.unlink(m1, oldModule);
    t.link(m1, newModule);
  });
}

void Topology::move(ModuleId moduleTo, ModuleId moduleFrom) {
  checkId("move", moduleTo);
  checkId("move", moduleFrom);
  change([=](Topology& t) {
    if (moduleTo == moduleFrom) return;
    t.repoint(moduleFrom, moduleTo);
    if (!t.current_.contains(moduleFrom)) return;
    Connections taken = std::move(t.edit(moduleFrom));
    t.current_.erase(moduleFrom);
    for (const LabelledNeighbours& list : taken) {
      Neighbours& target = t.edit(moduleTo, list.label);
      for (ModuleId m : list.neighbours) {
        t.unlink(moduleFrom, m);
        target.push_back(m);
        t.link(moduleTo, m);
      }
    }
  });
}

// --- Queries --------------------------------------------------------------------------------

std::optional<ModuleId> Topology::get(ModuleId m1, const Label& label) const {
  return first("get", m1, label, View::Current);
}
std::optional<ModuleId> Topology::getFirst(ModuleId m1, const Label& label) const {
  return first("getFirst", m1, label, View::Current);
}
std::optional<ModuleId> Topology::getLast(ModuleId m1, const Label& label) const {
  return last("getLast", m1, label, View::Current);
}
ModuleId Topology::getPrevious(ModuleId m1, const Label& label, ModuleId m2) const {
  return around("getPrevious", m1, label, m2, View::Current, -1);
}
ModuleId Topology::getNext(ModuleId m1, const Label& label, ModuleId m2) const {
  return around("getNext", m1, label, m2, View::Current, 1);
}
Topology::Neighbours Topology::getAll(ModuleId m1, const Label& label) const {
  return all("getAll", m1, label, View::Current);
}
bool Topology::isConnected(ModuleId m1, const Label& label, ModuleId m2) const {
  return connected("isConnected", m1, label, m2, View::Current);
}

std::optional<ModuleId> Topology::getOld(ModuleId m1, const Label& label) const {
  return first("getOld", m1, label, View::Old);
}
std::optional<ModuleId> Topology::getFirstOld(ModuleId m1, const Label& label) const {
  return first("getFirstOld", m1, label, View::Old);
}
std::optional<ModuleId> Topology::getLastOld(ModuleId m1, const Label& label) const {
  return last("getLastOld", m1, label, View::Old);
}
ModuleId Topology::getPreviousOld(ModuleId m1, const Label& label, ModuleId m2) const {
  return around("getPreviousOld", m1, label, m2, View::Old, -1);
}
ModuleId Topology::getNextOld(ModuleId m1, const Label& label, ModuleId m2) const {
  return around("getNextOld", m1, label, m2, View::Old, 1);
}
Topology::Neighbours Topology::getAllOld(ModuleId m1, const Label& label) const {
  return all("getAllOld", m1, label, View::Old);
}
bool Topology::isConnectedOld(ModuleId m1, const Label& label, ModuleId m2) const {
  return connected("isConnectedOld", m1, label, m2, View::Old);
}

const Topology::Neighbours* Topology::find(ModuleId m1, const Label& label, View view) const {
  const Connections* connections = nullptr;
  if (view == View::Old) {
    if (auto saved = saved_.find(m1); saved != saved_.end()) connections = &saved->second;
  }
  if (!connections) {
    auto current = current_.find(m1);
    if (current == current_.end()) return nullptr;
    connections = &current->second;
  }
  for (const LabelledNeighbours& list : *connections) {
    if (list.label == label) return &list.neighbours;
  }
  return nullptr;
}

std::optional<ModuleId> Topology::first(const char* method, ModuleId m1, const Label& label, View view) const {
  checkId(method, m1);
  const Neighbours* neighbours = find(m1, label, view);
  if (!neighbours) return std::nullopt;
  return neighbours->front();
}

std::optional<ModuleId> Topology::last(const char* method, ModuleId m1, const Label& label, View view) const {
  checkId(method, m1);
  const Neighbours* neighbours = find(m1, label, view);
  if (!neighbours) return std::nullopt;
  return neighbours->back();
}

ModuleId Topology::around(const char* method, ModuleId m1, const Label& label, ModuleId m2, View view,
                          int direction) const {
  checkId(method, m1);
  checkId(method, m2);
  const Neighbours* neighbours = find(m1, label, view);
  std::optional<size_t> index;
  if (neighbours) index = indexOf(*neighbours, m2);
  if (!index) notANeighbour(method, m1, label, m2);
  size_t size = neighbours->size();
  size_t position = direction < 0 ? *index + size - 1 : *index + 1;
  return (*neighbours)[position % size];
}

Topology::Neighbours Topology::all(const char* method, ModuleId m1, const Label& label, View view) const {
  checkId(method, m1);
  const Neighbours* neighbours = find(m1, label, view);
  return neighbours ? *neighbours : Neighbours{};
}

bool Topology::connected(const char* method, ModuleId m1, const Label& label, ModuleId m2, View view) const {
  checkId(method, m1);
  checkId(method, m2);
  const Neighbours* neighbours = find(m1, label, view);
  return neighbours && indexOf(*neighbours, m2).has_value();
}

// --- Steps and delayed updates --------------------------------------------------------------

void Topology::beginStep() { saved_.clear(); }

void Topology::setDelayedUpdates(bool on) {
  if (!on) applyDelayed();
  delayed_ = on;
}

void Topology::applyDelayed() {
  std::vector<Change> changes = std::exchange(pending_, {});
  for (Change& recorded : changes) recorded(*this);
}

void Topology::delayRemoval(ModuleId m) {
  checkId("delayRemoval", m);
  if (removalSet_.insert(m).second) removals_.push_back(m);
}

std::vector<ModuleId> Topology::takeDelayedRemovals() {
  removalSet_.clear();
  return std::exchange(removals_, {});
}

// --- Editing primitives ---------------------------------------------------------------------

Topology::Connections& Topology::edit(ModuleId m1) {
  auto [saved, fresh] = saved_.try_emplace(m1);
  Connections& connections = current_[m1];
  if (fresh) saved->second = connections;
  return connections;
}

Topology::Neighbours& Topology::edit(ModuleId m1, const Label& label) {
  Connections& connections = edit(m1);
  for (LabelledNeighbours& list : connections) {
    if (list.label == label) return list.neighbours;
  }
  return connections.emplace_back(LabelledNeighbours{label, {}}).neighbours;
}

void Topology::dropEmpty(ModuleId m1) {
  auto it = current_.find(m1);
  if (it == current_.end()) return;
  std::erase_if(it->second, [](const LabelledNeighbours& list) { return list.neighbours.empty(); });
  if (it->second.empty()) current_.erase(it);
}

void Topology::insert(ModuleId m1, const Label& label, size_t position, ModuleId m2) {
  Neighbours& neighbours = edit(m1, label);
  if (position >= neighbours.size()) {
    neighbours.push_back(m2);
  } else {
    neighbours.insert(neighbours.begin() + static_cast<ptrdiff_t>(position), m2);
  }
  link(m1, m2);
}

void Topology::insertNextTo(const char* method, ModuleId m1, const Label& label, ModuleId existing, ModuleId m2,
                            size_t offset) {
  const Neighbours* neighbours = find(m1, label, View::Current);
  std::optional<size_t> index;
  if (neighbours) index = indexOf(*neighbours, existing);
  if (!index) notANeighbour(method, m1, label, existing);
  insert(m1, label, *index + offset, m2);
}

void Topology::assign(ModuleId m1, const Label& label, Neighbours neighbours) {
  Neighbours& target = edit(m1, label);
  for (ModuleId m : target) unlink(m1, m);
  target = std::move(neighbours);
  for (ModuleId m : target) link(m1, m);
  dropEmpty(m1);
}

void Topology::erase(ModuleId m1, const Label& label) {
  if (!find(m1, label, View::Current)) return;
  assign(m1, label, {});
}

void Topology::erase(ModuleId m1) {
  if (!current_.contains(m1)) return;
  for (const LabelledNeighbours& list : edit(m1)) {
    for (ModuleId m : list.neighbours) unlink(m1, m);
  }
  current_.erase(m1);
}

void Topology::link(ModuleId from, ModuleId to) { ++incoming_[to][from]; }

void Topology::unlink(ModuleId from, ModuleId to) {
  auto incoming = incoming_.find(to);
  auto count = incoming->second.find(from);
  if (--count->second == 0) incoming->second.erase(count);
  if (incoming->second.empty()) incoming_.erase(incoming);
}

void Topology::repoint(ModuleId from, ModuleId to) {
  auto incoming = incoming_.find(from);
  if (incoming == incoming_.end()) return;
  std::vector<ModuleId> sources;
  for (const auto& [source, count] : incoming->second) sources.push_back(source);
  for (ModuleId source : sources) {
    for (LabelledNeighbours& list : edit(source)) {
      for (ModuleId& m : list.neighbours) {
        if (m != from) continue;
        m = to;
        unlink(source, from);
        link(source, to);
      }
    }
  }
}

}  // namespace deco
