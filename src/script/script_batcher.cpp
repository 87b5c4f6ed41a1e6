#include "script/script_batcher.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/at_scope_exit.h"
#include "script/command_buffer.h"
#include "script/prelude_functions.h"
#include "script/runtime.h"
#include "script/script_module.h"

namespace deco {

namespace {

JSObjectRef typedArray(JSContextRef ctx, JSTypedArrayType type, void* bytes, size_t size) {
  return JSObjectMakeTypedArrayWithBytesNoCopy(ctx, type, bytes, size, nullptr, nullptr, nullptr);
}

}  // namespace

ScriptBatcher::ScriptBatcher(ScriptRuntime& runtime)
    : rt_(runtime), batch_(2 * Engine::kMaxBatch), batchResults_(Engine::kMaxBatch), addQueue_(3 * kMaxQueued) {
  JSContextRef ctx = rt_.context();
  JSObjectRef g = JSContextGetGlobalObject(ctx);
  js::setProperty(ctx, g, "__decoCallFrame",
                  typedArray(ctx, kJSTypedArrayTypeInt32Array, callFrame_, sizeof(callFrame_)));
  js::setProperty(ctx, g, "__decoBatch",
                  typedArray(ctx, kJSTypedArrayTypeInt32Array, batch_.data(), batch_.size() * sizeof(int32_t)));
  js::setProperty(ctx, g, "__decoBatchResults",
                  typedArray(ctx, kJSTypedArrayTypeInt32Array, batchResults_.data(),
                             batchResults_.size() * sizeof(int32_t)));
  js::setProperty(ctx, g, "__decoAddQueue",
                  typedArray(ctx, kJSTypedArrayTypeInt32Array, addQueue_.data(), addQueue_.size() * sizeof(int32_t)));
}

void ScriptBatcher::describeBatch(std::span<Module* const> modules, std::span<const RenderCall> calls) {
  size_t n = std::min(modules.size(), Engine::kMaxBatch);
  for (size_t k = 0; k < n; ++k) {
    batch_[2 * k] = static_cast<ScriptModule*>(modules[k])->slot();  // batcher() is ours only
    batch_[2 * k + 1] = calls.empty() ? 0 : (calls[k].applyFrame ? 1 : 0) | (calls[k].byEnvironment ? 2 : 0);
  }
  callFrame_[kCallCount] = static_cast<int32_t>(n);
  callFrame_[kCallDone] = callFrame_[kCallBreak] = callFrame_[kCallCurrent] = 0;
}

void ScriptBatcher::collectBatchResults(std::span<CallResult> results, size_t& called) const {
  called = static_cast<size_t>(callFrame_[kCallDone]);
  for (size_t k = 0; k < called; ++k)
    results[k] = batchResults_[k] != 0 ? CallResult::CallAgain : CallResult::DontCallAgain;
}

void ScriptBatcher::produceBatch(Engine& engine, std::span<Module* const> modules, std::span<CallResult> results,
                                 size_t& called) {
  (void)engine;
  flushAdds();  // an outer batch's (a module produced from inside another's produce)
  describeBatch(modules, {});
  ++rt_.passDepth_;
  inProduceBatch_ = true;
  publishQueueState();
  int32_t outerOpen = std::exchange(callFrame_[kCallQueueOpen], 1);
  AtScopeExit left{[&] {
    callFrame_[kCallQueueOpen] = outerOpen;
    --rt_.passDepth_;
    inProduceBatch_ = false;
    collectBatchResults(results, called);
  }};
  // What the batch added before a produce threw is in the engine, as if added straight.
  try {
    rt_.call(rt_.prelude_->produceBatch, {});
  } catch (...) {
    flushAdds();
    throw;
  }
  flushAdds();
}

void ScriptBatcher::environmentBatch(Engine& engine, size_t environment, std::span<Module* const> modules,
                                     std::span<const RenderCall> calls, std::span<CallResult> results,
                                     size_t& called) {
  (void)engine;
  rt_.commands_->flush();
  describeBatch(modules, calls);
  ++rt_.passDepth_;
  AtScopeExit left{[&] {
    --rt_.passDepth_;
    collectBatchResults(results, called);
  }};
  rt_.call(rt_.prelude_->environmentBatch, {JSValueMakeNumber(rt_.ctx_, static_cast<double>(environment))});
  rt_.commands_->flush();
}

void ScriptBatcher::syncBatch() {
  flushAdds();
  if (inProduceBatch_) rt_.engine_.enterBatchItem(static_cast<size_t>(callFrame_[kCallCurrent]));
}

void ScriptBatcher::addQueued() {
  size_t n = static_cast<size_t>(callFrame_[kCallQueued]);
  callFrame_[kCallQueued] = 0;
  Engine& engine = rt_.engine_;
  ModuleId expected = static_cast<ModuleId>(callFrame_[kCallNextId]);
  for (size_t i = 0; i < n; ++i, ++expected) {
    const int32_t* q = &addQueue_[3 * i];
    engine.enterBatchItem(static_cast<size_t>(q[2]));  // each joins the list as its creator's
    if (engine.addModule(ScriptModule::make(rt_, q[0], q[1])) != expected)
      throw std::logic_error("internal error: a queued module did not get the id engine.js gave it");
  }
  publishQueueState();
}

void ScriptBatcher::publishQueueState() {
  constexpr size_t kMax = std::numeric_limits<int32_t>::max();
  const Engine& engine = rt_.engine_;
  bool idsFit = engine.idEnd() + kMaxQueued <= kMax;  // engine.js keeps ids as int32
  callFrame_[kCallNextId] = idsFit ? static_cast<int32_t>(engine.idEnd()) : 0;
  callFrame_[kCallRoom] = idsFit ? static_cast<int32_t>(std::min(engine.moduleRoom(), kMaxQueued)) : 0;
}

void ScriptBatcher::renderBatch(std::span<Module* const> modules, std::span<const RenderCall> calls,
                                RenderBatchSink& sink, std::span<CallResult> results, size_t& called) {
  rt_.commands_->flush();
  describeBatch(modules, calls);
  ++rt_.passDepth_;
  CommandBuffer::RenderBatchState outer = rt_.commands_->enterRenderBatch(sink);
  AtScopeExit restore{[&] {
    rt_.commands_->leaveRenderBatch(outer);
    --rt_.passDepth_;
    collectBatchResults(results, called);
  }};
  rt_.call(rt_.prelude_->renderBatch, {});
  rt_.commands_->flush();
}

}  // namespace deco
