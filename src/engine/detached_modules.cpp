#include "engine/detached_modules.h"

#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/engine_internal.h"

namespace deco {

struct DetachedModules::Item {
  Engine::Entry entry;  // moved out of the engine's pool, and back into it on reattach
  std::unique_ptr<Engine::Rare> rare;  // out of the engine's rare_ (entry.hasRare), and back
  ModuleId after = 0;  // the live module that preceded it in the list, 0 for none
  std::vector<double> saved;  // its saved calls, out of the engine's SavedCalls while detached
};

DetachedModules::DetachedModules() = default;
DetachedModules::~DetachedModules() = default;
DetachedModules::DetachedModules(DetachedModules&&) noexcept = default;
DetachedModules& DetachedModules::operator=(DetachedModules&&) noexcept = default;
size_t DetachedModules::size() const { return items_.size(); }

DetachedModules Engine::detachModules(std::span<const ModuleId> ids) {
  if (inPass_) throw EngineError("modules cannot be detached during a pass");
  rebuildOrder();
  std::unordered_map<ModuleId, bool> wanted;
  for (ModuleId id : ids)
    if (findDrawing(id)) wanted[id] = true;
  DetachedModules out;
  EntryList kept;
  kept.reserve(order_.size());
  ModuleId previous = 0;
  for (Entry* e : order_) {
    if (!wanted.count(e->id)) {
      kept.push_back(e);
      previous = e->id;
      continue;
    }
    keepSaved(*e);
    auto calls = savedCalls_.calls(e->saved);
    std::unique_ptr<Rare> rare;
    if (e->hasRare) rare = std::move(rare_.extract(e->id).mapped());
    out.items_.push_back({std::move(*e), std::move(rare), previous, {calls.begin(), calls.end()}});
    savedCalls_.release(out.items_.back().entry.saved);
    entryPool_.destroy(std::exchange(entries_[e->id], nullptr));
  }
  order_ = std::move(kept);
  frameListChanged();
  for (const auto& item : out.items_) {
    if (item.entry.retained) continue;  // a drawing only: its module left the engine before
    --live_;
    if (hooks_) hooks_->moduleRemoved(item.entry.id);
    for (auto& slot : environments_)
      callEnvironment(*slot.environment, "suspendModule", [&] { slot.environment->suspendModule(item.entry.id); });
  }
  return out;
}

void Engine::reattachModules(DetachedModules&& detached) {
  if (inPass_) throw EngineError("modules cannot be reattached during a pass");
  rebuildOrder();
  std::unordered_map<ModuleId, std::vector<Entry*>> following;  // by the module they follow
  std::vector<Entry*> orphans;                                  // it is gone: to the end
  std::vector<ModuleId> restored;
  size_t count = detached.items_.size();
  for (auto& item : detached.items_) {
    Entry* e = entries_[item.entry.id] = entryPool_.make(std::move(item.entry));
    if (item.rare) rare_.emplace(e->id, std::move(item.rare));
    if (!e->retained) restored.push_back(e->id);
    savedCalls_.put(e->saved, e->id, item.saved);
    (item.after == 0 || findDrawing(item.after) ? following[item.after] : orphans).push_back(e);
  }
  detached.items_.clear();
  EntryList order;
  order.reserve(order_.size() + count);
  auto emit = [&](ModuleId after) {
    auto it = following.find(after);
    if (it != following.end()) order.insert(order.end(), it->second.begin(), it->second.end());
  };
  emit(0);
  for (Entry* e : order_) {
    order.push_back(e);
    emit(e->id);
  }
  order.insert(order.end(), orphans.begin(), orphans.end());
  order_ = std::move(order);
  frameListChanged();
  live_ += restored.size();
  for (ModuleId id : restored)
    for (auto& slot : environments_)
      callEnvironment(*slot.environment, "resumeModule", [&] { slot.environment->resumeModule(id); });
}

void Engine::discardModules(DetachedModules&& detached) {
  for (const auto& item : detached.items_)
    if (!item.entry.retained)
      for (auto& slot : environments_)
        callEnvironment(*slot.environment, "removeModule", [&] { slot.environment->removeModule(item.entry.id); });
  detached.items_.clear();
}

}  // namespace deco
