// GuiEvent: an input event from the host application (pointer in scene units). Hosts make them
// (the events file, the studio's messages), the engine hands them to its environments
// (Environment::sendEvent in the SDK, include/deco/environment.h) and to the scriptal.
#pragma once

#include "core/vector.h"

namespace deco {

struct GuiEvent {
  enum class Type { PointerDown, PointerMove, PointerUp, KeyDown, KeyUp } type = Type::PointerMove;
  // What made a pointer event: a mouse (or a finger) has no pressure, a pen has.
  enum class Pointer { Mouse, Pen } pointer = Pointer::Mouse;
  Vector3 position;
  double pressure = 1, tiltX = 0, tiltY = 0;  // pressure: a pen's, 0…1 (a mouse's means nothing)
  int button = 0, key = 0;
  bool shift = false, control = false, alt = false, meta = false;
};

}  // namespace deco
