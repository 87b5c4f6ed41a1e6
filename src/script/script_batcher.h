// ScriptBatcher: the ModuleBatcher of a scriptal's modules (engine/module.h): a run of
// modules' produce, render or environment calls in one call into JS (engine.js loops over
// them), the batch described in memory shared with engine.js so that each call is one API call
// (each C API entry takes JSC's lock): __decoBatch holds [slot, flags] per module,
// __decoBatchResults the call-again flag of each, and __decoCallFrame the batch's count, done,
// break and current module, and the arguments and output of natives that pass them there.
//
// The modules a produce batch adds wait in __decoAddQueue ([slot, flags, batch item] each)
// instead of crossing into C++ one by one: engine.js gives each the id the engine will (the
// next id and the room under the module limit are in __decoCallFrame) and the engine adds
// them, in order and each as its creator's, before anything of C++ looks at the engine
// (flushAdds: every native through syncBatch, ScriptRuntime::engine()) and when the batch ends.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <cstdint>
#include <span>

#include "core/zero_pages.h"
#include "engine/engine.h"

namespace deco {

class ScriptRuntime;

class ScriptBatcher : public ModuleBatcher {
 public:
  // Installs the shared memory in the runtime's context.
  explicit ScriptBatcher(ScriptRuntime& runtime);
  ScriptBatcher(const ScriptBatcher&) = delete;
  ScriptBatcher& operator=(const ScriptBatcher&) = delete;

  // The command stream of a render batch carries BeginModule(k)/EndModule around item k.
  void produceBatch(Engine& engine, std::span<Module* const> modules, std::span<CallResult> results,
                    size_t& called) override;
  void renderBatch(std::span<Module* const> modules, std::span<const RenderCall> calls, RenderBatchSink& sink,
                   std::span<CallResult> results, size_t& called) override;
  // The environment pass: each module's environment<Name> (or the environment's commonQuery),
  // with the module's frame applied to the environment's transform when calls[k].applyFrame.
  void environmentBatch(Engine& engine, size_t environment, std::span<Module* const> modules,
                        std::span<const RenderCall> calls, std::span<CallResult> results, size_t& called) override;
  // The batch in progress stops after the current module (the engine's pending work changed).
  void breakBatch() { callFrame_[kCallBreak] = 1; }
  // Natives call this before touching the engine: inside a produce batch it adds the queued
  // modules and tells the engine which module is running.
  void syncBatch();
  // The engine gets the modules queued in engine.js (see the top).
  void flushAdds() {
    if (callFrame_[kCallQueued] != 0) addQueued();
  }
  // The next id and the room under the module limit, for the modules engine.js queues (after
  // a module was added straight, by the native addModule).
  void publishQueueState();
  int32_t callArgument(int i) const { return callFrame_[kCallArg0 + i]; }
  void setCallOutput(int32_t v) { callFrame_[kCallOutput] = v; }
  // The call-again flag of each module of the batch in progress (nonzero: CallAgain).
  std::span<const int32_t> results() const { return batchResults_.span(); }

 private:
  // Fills the shared batch description (at most Engine::kMaxBatch modules; the engine goes on
  // with the rest when fewer were called).
  void describeBatch(std::span<Module* const> modules, std::span<const RenderCall> calls);
  void collectBatchResults(std::span<CallResult> results, size_t& called) const;
  void addQueued();

  ScriptRuntime& rt_;
  enum {
    kCallCount, kCallDone, kCallBreak, kCallCurrent,
    kCallArg0, kCallArg1, kCallOutput,
    kCallQueueOpen, kCallQueued, kCallNextId, kCallRoom,
    kCallFrameSize
  };
  static constexpr size_t kMaxQueued = 4096;  // more wait for room (engine.js adds straight)
  int32_t callFrame_[kCallFrameSize] = {};
  // Zeros until a batch writes them: a start-up touches none of their pages.
  ZeroPages<int32_t> batch_, batchResults_, addQueue_;
  bool inProduceBatch_ = false;
};

}  // namespace deco
