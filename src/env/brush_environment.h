// BrushEnvironment: the built-in "Brush" environment (docs/scriptal-api.md "Brush"), the
// pointer as every interactive tool sees it. It follows the host's pointer events (delivered
// by Engine::sendEvent, so a scriptal that adds it with kEnvDontProcessEvents gets none) and
// answers query(kBrushGetMouseInfo) with
//   {mousepos, buttondown, mousedir, pressure, bearing, handle}:
// - mousepos: the last pointer position, in scene units (a Vector3 that setPosition takes);
//   (0, 0, 0) before the first event;
// - buttondown: 1 from a PointerDown to its PointerUp, else 0;
// - mousedir: the unit direction of the stroke — of the last move that changed the position
//   since the PointerDown — or null before the stroke has moved (a hover without the button
//   also moves it: the direction of the last hover move);
// - pressure: on the shipped tools' scale 0…100 — a pen's pressure (0…1) of the last event
//   × 100; a mouse reports 0, so that `if (mouseInfo.pressure)` falls back to the tool's own
//   default (docs/scriptal-api.md "Host semantics the shipped tools rely on");
// - bearing: the pen's bearing in degrees counter-clockwise from +x, atan2(tiltY, tiltX), 0
//   for an upright pen or a mouse;
// - handle: the handle being dragged (see setHandle), or null.
// Other queries are an EnvironmentError naming the query.
#pragma once

#include <optional>
#include <string>

#include "deco/environment.h"

namespace deco {

class BrushEnvironment : public Environment {
 public:
  BrushEnvironment(std::string objectName, EnvironmentHost& host) : Environment(std::move(objectName), host) {}

  static constexpr double kPressureScale = 100;  // a pen's full pressure, as the tools read it

  Args query(const Args& input) override;
  bool sendEvent(const GuiEvent& event) override;

  // The host's pick at PointerDown (src/host/handle_picker.h): the handle the pointer went
  // down on — the kGeometryID it was drawn under, else its module id — held until PointerUp;
  // nullopt for none.
  void setHandle(std::optional<double> handle) { handle_ = handle; }

 private:
  Vector3 position_;
  std::optional<Vector3> direction_;
  bool down_ = false;
  double pressure_ = 0, bearing_ = 0;
  std::optional<double> handle_;
};

}  // namespace deco
