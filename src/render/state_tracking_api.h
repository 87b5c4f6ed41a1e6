// StateTrackingAPI: a RenderAPI that keeps the transform stack and style (RenderState) and
// draws nothing — primitives and instances are ignored unless a subclass overrides them. The
// base of the RenderAPIs that look at some calls only: environments (include/deco/
// environment.h), the OBJ target, the geometry outline, and the Recorder's state catch-up.
//
// state_ is the RenderState the calls act on: the object's own, or one given to the
// constructor (then it must outlive this object).
#pragma once

#include <span>
#include <string>

#include "render/render_api.h"
#include "render/render_state.h"

namespace deco {

class StateTrackingAPI : public RenderAPI {
 public:
  StateTrackingAPI() : state_(own_) {}
  explicit StateTrackingAPI(RenderState& state) : state_(state) {}
  StateTrackingAPI(const StateTrackingAPI&) = delete;
  StateTrackingAPI& operator=(const StateTrackingAPI&) = delete;

  void line(Vector3, Vector3) override {}
  void circle(Vector3, double) override {}
  void point(Vector3) override {}
  void polygon(std::span<const Vector3>) override {}
  void arc(double, double) override {}
  void bezier(Vector3, Vector3, Vector3, Vector3, double, double) override {}
  void multMatrix(const Frame& f) override { state_.multMatrix(f); }
  void translate(Vector3 v) override { state_.translate(v); }
  void loadIdentity() override { state_.loadIdentity(); }
  void pushMatrix() override { state_.pushMatrix(); }
  void popMatrix() override { state_.popMatrix(); }
  Frame currentFrame() const override { return state_.ctm(); }
  void color(ColorKind kind, Color c) override { state_.color(kind, c); }
  void lineWidth(double width) override { state_.lineWidth(width); }
  void material(MaterialFace face, const std::optional<Material>& m) override { state_.material(face, m); }
  void beginInstance(const std::string&) override {}
  void endInstance() override {}
  void drawInstance(const std::string&) override {}

 protected:
  RenderState& state_;

 private:
  RenderState own_;
};

}  // namespace deco
