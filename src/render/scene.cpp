#include "render/scene.h"

namespace deco {

void SceneRecorder::beginFrame() {
  scene_->frame.clear();
  state().reset();
  defining_.clear();
  retarget(scene_->frame);
}

void SceneRecorder::beginInstance(const std::string& id) {
  if (!defining_.empty()) return;  // nested definitions are drawn inline into the outer one
  defining_ = id;
  saved_ = state();
  CommandList& definition = scene_->instances[id];
  definition.clear();
  retarget(definition);
  state().loadIdentity();
  // An instance carries the style it was defined with, so every target draws it the same.
  Style style = saved_.style();
  color(ColorKind::Stroke, style.stroke);
  color(ColorKind::Fill, style.fill);
  lineWidth(style.lineWidth);
}

void SceneRecorder::endInstance() {
  if (defining_.empty()) return;
  std::string id = defining_;
  defining_.clear();
  state() = saved_;
  retarget(scene_->frame);
  drawInstance(id);
}

}  // namespace deco
