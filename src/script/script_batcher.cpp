#include "script/script_batcher.h"

#include <algorithm>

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
    : rt_(runtime), batch_(2 * Engine::kMaxBatch), batchResults_(Engine::kMaxBatch) {
  JSContextRef ctx = rt_.context();
  JSObjectRef g = JSContextGetGlobalObject(ctx);
  js::setProperty(ctx, g, "__decoCallFrame",
                  typedArray(ctx, kJSTypedArrayTypeInt32Array, callFrame_, sizeof(callFrame_)));
  js::setProperty(ctx, g, "__decoBatch",
                  typedArray(ctx, kJSTypedArrayTypeInt32Array, batch_.data(), batch_.size() * sizeof(int32_t)));
  js::setProperty(ctx, g, "__decoBatchResults",
                  typedArray(ctx, kJSTypedArrayTypeInt32Array, batchResults_.data(),
                             batchResults_.size() * sizeof(int32_t)));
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
  describeBatch(modules, {});
  ++rt_.passDepth_;
  inProduceBatch_ = true;
  AtScopeExit left{[&] {
    --rt_.passDepth_;
    inProduceBatch_ = false;
    collectBatchResults(results, called);
  }};
  rt_.call(rt_.prelude_->produceBatch, {});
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
  if (inProduceBatch_) rt_.engine_.enterBatchItem(static_cast<size_t>(callFrame_[kCallCurrent]));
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
