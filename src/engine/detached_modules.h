// DetachedModules: the undo journal's hold on modules taken out of the engine (engine.h's
// detachModules / reattachModules / discardModules, defined in detached_modules.cpp).
#pragma once

#include <cstddef>
#include <vector>

namespace deco {

class Engine;

// Modules taken out of the engine by Engine::detachModules (undo, paper Section 10), with
// their state and saved render calls, until reattachModules puts them back or
// discardModules lets them go. Move-only; destroying it without either destroys the modules.
class DetachedModules {
 public:
  DetachedModules();
  ~DetachedModules();
  DetachedModules(DetachedModules&&) noexcept;
  DetachedModules& operator=(DetachedModules&&) noexcept;
  bool empty() const { return size() == 0; }
  size_t size() const;

 private:
  friend class Engine;
  struct Item;
  std::vector<Item> items_;
};

}  // namespace deco
