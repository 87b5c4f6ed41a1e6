// MenuItem: one item of a menu (paper Section 8.1). An environment's menu() (the SDK,
// include/deco/environment.h) and the scriptal's Engine.makeMenu / decoMenu panels share this
// model; src/engine/menu.h has the panels and the value checks. It sits in core, not beside the
// panels in the engine, because the SDK's Environment interface returns it and the SDK lies
// below the engine.
// - value: Integer and Float a number, Boolean a bool, String a string, Vector a VectorValue
//   (a colour, components in [minimum, maximum], usually [0, 1]), Choice the 1-based number of
//   the chosen entry of `choices` (a drop-down), Divider nothing (a separator line).
// - minimum/maximum: numbers bounding Integer, Float and Vector values when minimum < maximum
//   (a [0, 0] range, or none, leaves the value unbounded).
// - step: the slider's increment, a number, or null when the host chooses.
// - precision: the digits shown after the decimal point, -1 when unspecified.
#pragma once

#include <string>
#include <vector>

#include "core/variant.h"

namespace deco {

struct MenuItem {
  enum class Type { Integer, Float, Vector, Boolean, String, Divider, Choice } type = Type::Float;
  std::string name, label, unit;
  Variant value, minimum, maximum, step;
  std::vector<std::string> choices;
  int precision = -1;
};

}  // namespace deco
