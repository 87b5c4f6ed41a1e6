#include "script/command_buffer.h"

#include <algorithm>
#include <utility>

#include "render/command_ops.h"
#include "script/script_error.h"

namespace deco {

namespace {

constexpr size_t kCommandBufferDoubles = 1 << 16;

JSObjectRef typedArray(JSContextRef ctx, JSTypedArrayType type, void* bytes, size_t size) {
  return JSObjectMakeTypedArrayWithBytesNoCopy(ctx, type, bytes, size, nullptr, nullptr, nullptr);
}

}  // namespace

CommandBuffer::CommandBuffer(JSContextRef ctx, Engine& engine, std::span<const int32_t> batchResults)
    : ctx_(ctx), engine_(engine), batchResults_(batchResults), commands_(new double[kCommandBufferDoubles]) {
  sink_ = &topLevelRecorder_;
  JSObjectRef g = JSContextGetGlobalObject(ctx_);
  js::setProperty(ctx_, g, "__decoCmd",
                  typedArray(ctx_, kJSTypedArrayTypeFloat64Array, commands_.get(), kCommandBufferDoubles * sizeof(double)));
  js::setProperty(ctx_, g, "__decoCmdHead",
                  typedArray(ctx_, kJSTypedArrayTypeInt32Array, commandHeader_, sizeof(commandHeader_)));
  JSObjectRef strings = JSObjectMakeArray(ctx_, 0, nullptr, nullptr);
  js::setProperty(ctx_, g, "__decoCmdStrings", strings);
  commandStrings_ = js::Protected(ctx_, strings);
}

void CommandBuffer::flush() {
  size_t n = static_cast<size_t>(commandHeader_[0]);
  size_t stringCount = static_cast<size_t>(commandHeader_[1]);
  bool routed = bufferSink_ != 0 || commandHeader_[3] != 0;
  commandHeader_[0] = commandHeader_[1] = commandHeader_[3] = 0;
  if (n == 0) return;
  std::vector<std::string> strings;
  strings.reserve(stringCount);
  for (size_t i = 0; i < stringCount; ++i)
    strings.push_back(js::toString(ctx_, JSObjectGetPropertyAtIndex(ctx_, commandStrings_.object(), i, nullptr)));
  std::span<const double> data(commands_.get(), std::min(n, kCommandBufferDoubles));
  try {
    if (routed)
      routeBySink(data, strings);
    else
      deliver(data, strings);
  } catch (const CommandStreamError& e) {
    throw ScriptError(std::string("internal error: ") + e.what());
  }
}

RenderAPI& CommandBuffer::drawingSink() {
  flush();  // after a flush, bufferSink_ is the sink at the end of the buffer
  return bufferSink_ == 0 ? *sink_ : sinkAt(bufferSink_);
}

void CommandBuffer::deliver(std::span<const double> calls, std::span<const std::string> strings) {
  if (calls.empty()) return;
  if (renderBatch_)
    replayRenderBatch(calls, strings);
  else
    replay(calls, strings, *sink_);
}

RenderAPI& CommandBuffer::sinkAt(int sink) {
  if (sink == 0) return *sink_;
  if (sink < 0 || static_cast<size_t>(sink) > engine_.environmentCount())
    throw ScriptError("internal error: the command stream names sink " + std::to_string(sink));
  return engine_.environment(static_cast<size_t>(sink - 1));
}

void CommandBuffer::routeBySink(std::span<const double> data, std::span<const std::string> strings) {
  size_t from = 0;
  auto flushPart = [&](size_t to) {
    auto part = data.subspan(from, to - from);
    if (bufferSink_ == 0)
      deliver(part, strings);
    else if (!part.empty())
      replay(part, strings, sinkAt(bufferSink_));
  };
  for (size_t i = 0; i < data.size(); i += commandLength(data, i)) {
    if (static_cast<Op>(static_cast<int>(data[i])) != Op::Sink) continue;
    flushPart(i);
    bufferSink_ = static_cast<int>(data[i + 1]);
    from = i + 2;
  }
  flushPart(data.size());
}

void CommandBuffer::drop() {
  commandHeader_[0] = commandHeader_[1] = commandHeader_[2] = commandHeader_[3] = 0;
  bufferSink_ = 0;
}

// Splits a render batch's stream at its BeginModule(k)/EndModule markers, sending each
// module's calls where the engine's sink says.
void CommandBuffer::replayRenderBatch(std::span<const double> data, std::span<const std::string> strings) {
  size_t from = 0;
  for (size_t i = 0; i < data.size(); i += commandLength(data, i)) {
    auto op = static_cast<Op>(static_cast<int>(data[i]));
    if (op != Op::BeginModule && op != Op::EndModule) continue;
    flushBatchSegment(data.subspan(from, i - from), strings);
    if (op == Op::BeginModule) {
      renderItem_ = static_cast<size_t>(data[i + 1]);
      sink_ = &renderBatch_->beginItem(renderItem_);
      inRenderItem_ = true;
    } else {
      inRenderItem_ = false;
      renderBatch_->endItem(renderItem_, batchResults_[renderItem_] != 0 ? CallResult::CallAgain
                                                                          : CallResult::DontCallAgain);
    }
    from = i + commandLength(data, i);
  }
  flushBatchSegment(data.subspan(from), strings);
}

void CommandBuffer::flushBatchSegment(std::span<const double> calls, std::span<const std::string> strings) {
  if (calls.empty()) return;
  if (inRenderItem_)
    renderBatch_->itemCalls(renderItem_, calls, strings);
  else
    replay(calls, strings, *sink_);
}

CommandBuffer::RenderBatchState CommandBuffer::enterRenderBatch(RenderBatchSink& sink) {
  RenderBatchState outer{renderBatch_, renderItem_, inRenderItem_, sink_};
  renderBatch_ = &sink;
  inRenderItem_ = false;
  return outer;
}

void CommandBuffer::leaveRenderBatch(const RenderBatchState& outer) {
  drop();  // drop what a failed render left behind
  renderBatch_ = outer.batch;
  renderItem_ = outer.item;
  inRenderItem_ = outer.inItem;
  sink_ = outer.sink;
}

}  // namespace deco
