#include "render/render_state.h"

#include <algorithm>
#include <cmath>

namespace deco {

bool RenderState::popMatrix() {
  if (stack_.empty()) return false;
  ctm_ = stack_.back();
  stack_.pop_back();
  return true;
}

void RenderState::color(ColorKind kind, Color c) {
  auto clamp01 = [](double v) { return std::isnan(v) ? 0.0 : std::clamp(v, 0.0, 1.0); };
  Color clamped{clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)};
  (kind == ColorKind::Stroke ? style_.stroke : style_.fill) = clamped;
}

}  // namespace deco
