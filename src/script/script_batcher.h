// ScriptBatcher: the ModuleBatcher of a scriptal's modules (engine/module.h): a run of
// modules' produce, render or environment calls in one call into JS (engine.js loops over
// them), the batch described in memory shared with engine.js so that each call is one API call
// (each C API entry takes JSC's lock): __decoBatch holds [slot, flags] per module,
// __decoBatchResults the call-again flag of each, and __decoCallFrame the batch's count, done,
// break and current module, and the arguments and output of natives that pass them there.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <cstdint>
#include <span>
#include <vector>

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
  // Natives call this before touching the engine: inside a produce batch it tells the engine
  // which module is running.
  void syncBatch();
  int32_t callArgument(int i) const { return callFrame_[kCallArg0 + i]; }
  void setCallOutput(int32_t v) { callFrame_[kCallOutput] = v; }
  // The call-again flag of each module of the batch in progress (nonzero: CallAgain).
  std::span<const int32_t> results() const { return batchResults_; }

 private:
  // Fills the shared batch description (at most Engine::kMaxBatch modules; the engine goes on
  // with the rest when fewer were called).
  void describeBatch(std::span<Module* const> modules, std::span<const RenderCall> calls);
  void collectBatchResults(std::span<CallResult> results, size_t& called) const;

  ScriptRuntime& rt_;
  enum {
    kCallCount, kCallDone, kCallBreak, kCallCurrent,
    kCallArg0, kCallArg1, kCallOutput,
    kCallFrameSize
  };
  int32_t callFrame_[kCallFrameSize] = {};
  std::vector<int32_t> batch_, batchResults_;
  bool inProduceBatch_ = false;
};

}  // namespace deco
