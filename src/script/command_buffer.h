// CommandBuffer: where the RenderAPI calls of scriptal code arrive from render_api.js, and the
// sinks they go to. The JS side fills a Float64Array over this buffer's memory (the encoding is
// src/render/command_list.h) with a header of int32 [length, string count, sink at the end of
// the buffer, Sink markers in it] and the strings in an array; flush() decodes what is there
// and sends it on: Op::Sink markers switch between the RenderAPI's own sink (sink()) and an
// environment's (sinkAt), and inside a render batch BeginModule(k)/EndModule markers hand
// each module's calls to the engine's RenderBatchSink. Outside a module's render the own sink
// is the top-level list (topLevel()), drawn first in every frame.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/engine.h"
#include "render/command_list.h"
#include "script/js_handles.h"

namespace deco {

class CommandBuffer {
 public:
  // Installs the buffer in `ctx` (__decoCmd, __decoCmdHead, __decoCmdStrings). A render
  // batch's items end with the call-again flag of `batchResults` (ScriptBatcher::results).
  CommandBuffer(JSContextRef ctx, Engine& engine, std::span<const int32_t> batchResults);
  CommandBuffer(const CommandBuffer&) = delete;
  CommandBuffer& operator=(const CommandBuffer&) = delete;

  // Sends the calls in the buffer to their sinks and empties it. Throws ScriptError for a
  // malformed stream (an internal error).
  void flush();
  // flush(), then the RenderAPI the buffer's last calls went to (the module's own in a render
  // batch, an environment's after a Sink marker): what a native draws into directly, as if its
  // calls had been in the buffer.
  RenderAPI& drawingSink();
  // Empties the buffer without sending anything (what a failed render left behind).
  void drop();
  RenderAPI& sink() { return *sink_; }
  // A sink of the command stream: 0 is sink(), k ≥ 1 the engine's environment k - 1.
  RenderAPI& sinkAt(int sink);
  // Makes `api` the own sink; returns the one it replaces.
  RenderAPI* setSink(RenderAPI* api) { return std::exchange(sink_, api); }
  const CommandList& topLevel() const { return topLevel_; }

  // A render batch being decoded: enterRenderBatch starts decoding into `sink` and returns the
  // state of the batch it interrupts (Engine.render inside a render), which leaveRenderBatch
  // restores after dropping what the batch left in the buffer.
  struct RenderBatchState {
    RenderBatchSink* batch;
    size_t item;
    bool inItem;
    RenderAPI* sink;
  };
  RenderBatchState enterRenderBatch(RenderBatchSink& sink);
  void leaveRenderBatch(const RenderBatchState& outer);

 private:
  // Sends calls that go to the RenderAPI's own sink (the render batch's, outside environments).
  void deliver(std::span<const double> calls, std::span<const std::string> strings);
  // Splits the stream at its Sink markers (Op::Sink), each part to its sink.
  void routeBySink(std::span<const double> calls, std::span<const std::string> strings);
  void replayRenderBatch(std::span<const double> data, std::span<const std::string> strings);
  void flushBatchSegment(std::span<const double> calls, std::span<const std::string> strings);

  JSContextRef ctx_;
  Engine& engine_;
  std::span<const int32_t> batchResults_;
  // Not zeroed: JS writes each double before C++ reads it, so only the pages a run uses are touched.
  std::unique_ptr<double[]> commands_;
  int32_t commandHeader_[4] = {0, 0, 0, 0};
  int bufferSink_ = 0;  // the sink the buffer's first calls go to
  js::Protected commandStrings_;
  RenderAPI* sink_ = nullptr;
  CommandList topLevel_;
  Recorder topLevelRecorder_{topLevel_};
  RenderBatchSink* renderBatch_ = nullptr;  // the render batch being decoded
  size_t renderItem_ = 0;                   // its item whose calls are being decoded
  bool inRenderItem_ = false;               // between that item's BeginModule and EndModule
};

}  // namespace deco
