#include "env/brush_environment.h"

#include <cmath>
#include <numbers>

#include "core/constants.h"

namespace deco {

bool BrushEnvironment::sendEvent(const GuiEvent& event) {
  using Type = GuiEvent::Type;
  if (event.type == Type::KeyDown || event.type == Type::KeyUp) return false;
  if (event.type == Type::PointerDown) {
    down_ = true;
    direction_.reset();
  } else {
    Vector3 d = event.position - position_;
    double length = d.length();
    if (length > 0) direction_ = d / length;
  }
  position_ = event.position;
  pressure_ = event.pointer == GuiEvent::Pointer::Pen ? kPressureScale * event.pressure : 0;
  bearing_ = event.tiltX == 0 && event.tiltY == 0 ? 0 : std::atan2(event.tiltY, event.tiltX) * 180 / std::numbers::pi;
  if (event.type == Type::PointerUp) {
    down_ = false;
    handle_.reset();
  }
  return true;
}

Args BrushEnvironment::query(const Args& input) {
  double which = numberArg(input, 0, "query");
  if (which != k::BrushGetMouseInfo)
    throw EnvironmentError("query: unknown query " + std::to_string(which) + " (the Brush answers kBrushGetMouseInfo)");
  auto vector = [](Vector3 v) { return Variant(VectorValue{Vector4{v.x, v.y, v.z, 0}, 3}); };
  return {"mousepos",  vector(position_),
          "buttondown", down_ ? 1.0 : 0.0,
          "mousedir",  direction_ ? vector(*direction_) : Variant(),
          "pressure",  pressure_,
          "bearing",   bearing_,
          "handle",    handle_ ? Variant(*handle_) : Variant()};
}

}  // namespace deco
