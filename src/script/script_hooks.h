// ScriptHooks: the engine's hooks (EngineHooks, engine/engine.h) for a scriptal — each step's
// StartEach and the render pass's StartEachRender / EndEachRender call the prelude's
// (engine.js), and the Topology hooks of topology.js run once a Topology was used. It also
// holds the JS slots of destroyed modules until the next StartEach or EndEachRender releases
// them (a module may be destroyed while JS runs).
#pragma once

#include <span>
#include <vector>

#include "engine/engine.h"

namespace deco {

class ScriptRuntime;

class ScriptHooks : public EngineHooks {
 public:
  explicit ScriptHooks(ScriptRuntime& runtime) : rt_(runtime) {}
  ScriptHooks(const ScriptHooks&) = delete;
  ScriptHooks& operator=(const ScriptHooks&) = delete;

  void startEach() override;
  void endEach() override;
  void startEachRender(RenderAPI& api) override;
  void endEachRender(RenderAPI& api) override;
  // The Topology hooks (topology.js) call into JS only once a Topology was used.
  void beginProducePass() override;
  void endProducePass() override;
  void moduleRemoved(ModuleId id) override;
  void modulesCleared(ModuleId end) override;

  // Called by the natives: a Topology was first used; modules removed from JS (topology.js
  // removes their connections itself, so moduleRemoved does not report them back).
  void activateTopology() { topologyActive_ = true; }
  void removeModules(std::span<const ModuleId> ids);
  // A ScriptModule was destroyed: its JS slot is released at the next StartEach or EndEachRender.
  void releaseSlot(int slot) { releasedSlots_.push_back(slot); }

 private:
  void releasePendingSlots();

  ScriptRuntime& rt_;
  bool topologyActive_ = false;
  bool removingFromScript_ = false;
  std::vector<int> releasedSlots_;
};

}  // namespace deco
