// The calls a module leaves in the frame (Engine::setRecording). A module whose render asks to
// be called again draws anew in every pass: its saved calls are read only in the few cases that
// draw it without calling it (kCall, kRender 0 set later; a drawing the document retains; undo;
// a render pass inside another). So instead of a copy in savedCalls_, its record says where its
// calls are in the recorded frame (Entry::inFrame), and the engine watches the frame's array
// (FrameWatch, a CommandWatch): the calls are copied into savedCalls_ before the array writes
// over them (the next pass's frame goes on in the memory of this one, ModelRunner::run) or lets
// them go, and before anything reads them (keepSaved).
//
// The calls in the frame lie in list order: a pass draws the list in order, and the list keeps
// its order between passes (modules join and leave it, none moves). So the watch goes down the
// list once as the writes go down the frame, and starts again when a write goes back.
#include "engine/engine_internal.h"

namespace deco {

class Engine::FrameWatch : public CommandWatch {
 public:
  explicit FrameWatch(Engine& engine) : engine_(engine) {}
  ~FrameWatch() override {
    if (data_) data_->watch(nullptr);
  }
  FrameWatch(const FrameWatch&) = delete;
  FrameWatch& operator=(const FrameWatch&) = delete;

  const CommandData* data() const { return data_; }
  // Watches `data` from now on; what modules keep in the array watched so far is copied out.
  void watch(CommandData& data) {
    if (data_) {
      overwriting(*data_, 0, SIZE_MAX);
      data_->watch(nullptr);
    }
    data_ = &data;
    data.watch(this);
    restart();
  }
  // The list changed: the walk starts again from its top.
  void restart() { cursor_ = lastFrom_ = 0; }

  size_t overwriting(const CommandData&, size_t from, size_t to) override {
    if (from < lastFrom_) cursor_ = 0;
    lastFrom_ = from;
    const EntryList& order = engine_.order_;
    for (; cursor_ < order.size(); ++cursor_) {
      Entry& e = *order[cursor_];
      if (!e.inFrame || e.saved.at + e.saved.length <= from) continue;
      if (e.saved.at >= to) return e.saved.at;
      engine_.keepSaved(e);
    }
    return SIZE_MAX;
  }
  void movedTo(CommandData* data) override { data_ = data; }

 private:
  Engine& engine_;
  CommandData* data_ = nullptr;
  size_t cursor_ = 0;    // order_[cursor_] is the first module that may keep calls at or past lastFrom_
  size_t lastFrom_ = 0;  // where the last write began
};

bool Engine::framesCalls(const Entry& e, const RenderAPI& target) {
  if (!framing_ || &target != recordingTarget_ || incrementalRender_ || symmetryOf(e)) return false;
  CommandData& data = recordingFrame_->data;
  if (!frameWatch_) frameWatch_.reset(new FrameWatch(*this));
  if (frameWatch_->data() != &data) frameWatch_->watch(data);
  return true;
}

void Engine::keepSaved(Entry& e) {
  if (!e.inFrame) return;
  SavedSpan at = std::exchange(e.saved, {});
  e.inFrame = false;
  savedCalls_.put(e.saved, e.id, {frameWatch_->data()->data() + at.at, at.length});
}

void Engine::frameListChanged() {
  if (frameWatch_) frameWatch_->restart();
}

void Engine::FrameWatchRelease::operator()(FrameWatch* watch) const { delete watch; }

}  // namespace deco
