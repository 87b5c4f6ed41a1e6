#include "render/scene.h"

namespace deco {

void SceneRecorder::beginFrame() {
  scene_->frame.clear();
  state().reset();
  defining_.clear();
  retarget(scene_->frame);
}

bool SceneRecorder::appendCalls(std::span<const double> calls, std::span<const std::string> table,
                                std::span<const MeshRef> meshes) {
  for (size_t i = 0; i < calls.size(); i += commandLength(calls, i)) {
    auto op = static_cast<Op>(static_cast<int>(calls[i]));
    if (op == Op::BeginInstance || (op == Op::EndInstance && !defining_.empty())) return false;
  }
  return Recorder::appendCalls(calls, table, meshes);  // into the frame, or the definition being made
}

void SceneRecorder::beginInstance(const std::string& id) {
  Style style = state().style();
  defining_.push_back({id, state()});
  CommandList& definition = scene_->instances[id];
  definition.clear();
  retarget(definition);
  state().loadIdentity();
  // An instance carries the style it was defined with, so every target draws it the same.
  color(ColorKind::Stroke, style.stroke);
  color(ColorKind::Fill, style.fill);
  lineWidth(style.lineWidth);
}

void SceneRecorder::endInstance() {
  if (defining_.empty()) return;
  Definition done = std::move(defining_.back());
  defining_.pop_back();
  state() = done.saved;
  retarget(defining_.empty() ? scene_->frame : scene_->instances[defining_.back().id]);
  drawInstance(done.id);
}

}  // namespace deco
