// RenderState: the transform stack and style that a RenderAPI implementation tracks. Targets
// and recorders hold one so that currentFrame() is always answerable.
#pragma once

#include <vector>

#include "core/frame.h"
#include "render/render_api.h"

namespace deco {

struct Style {
  Color stroke{0, 0, 0, 1};
  Color fill{0, 0, 0, 0};  // no fill until a Color(kFillColor, …) call
  double lineWidth = 1;    // in output pixels
  FaceMaterials materials;  // setMaterial (render/lighting.h)
  bool operator==(const Style&) const = default;
};

class RenderState {
 public:
  const Frame& ctm() const { return ctm_; }
  const Style& style() const { return style_; }

  void multMatrix(const Frame& f) { ctm_ = ctm_ * f; }
  void translate(Vector3 v) { ctm_.position = ctm_.position + v; }
  void loadIdentity() { ctm_ = Frame::identity(); }
  void pushMatrix() { stack_.push_back(ctm_); }
  // Returns false (and leaves the matrix alone) when nothing was pushed.
  bool popMatrix();
  void color(ColorKind kind, Color c);
  void lineWidth(double w) { style_.lineWidth = w; }
  void material(MaterialFace face, const std::optional<Material>& m) { style_.materials.set(face, m); }
  void reset() { *this = RenderState(); }

 private:
  Frame ctm_;
  std::vector<Frame> stack_;
  Style style_;
};

}  // namespace deco
