// Menus (paper Section 8.1): the panels a plug-in layer shows for a model, and the checks a
// value passes before it reaches the model. The items themselves are MenuItem
// (core/menu_item.h): an environment's menu() and the scriptal's menus (Flash-style
// Engine.makeMenu, Photoshop-CC-style decoMenu; src/script/js/menu.js) share that model.
//
// Conventions:
// - A panel's `owner` names what its variables belong to: the class name given to makeMenu
//   ("Initial": static variables of the constructor), an object's constructor name (its
//   instance variables; "Name#2" for a second object of the same name in one menu),
//   "modelParameters" (decoMenu), or an environment's object name ("EnvironmentCollision").
//   The same owner may have several panels; (owner, item name) identifies a variable.
// - Values are checked against the item: checkMenuValue returns the value in the item's own
//   form (a Choice accepts its 1-based number or one of its labels, a Boolean true/false or
//   1/0, a Vector a VectorValue or a list of 3 or 4 numbers) or throws MenuError naming
//   owner.name, the label and what the item takes.
// - Text values (the CLI's --set, saved presets) read with parseMenuValue: numbers as C++
//   from_chars reads them; booleans true/false/1/0/yes/no/on/off; a Choice its label or 1-based
//   number; a Vector "#rrggbb" (each component / 255) or "r,g,b[,a]" in the item's range.
//   formatMenuValue writes what parseMenuValue reads back to the same value.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/menu_item.h"

namespace deco {

struct MenuPanel {
  // Where the variables live, and what a change does:
  // - Scriptal: Engine.makeMenu's; setMenuValue assigns the variable and calls the owner's
  //   variableUpdated(name).
  // - ModelParameters: decoMenu's, bound to fields of the global modelParameters, which the
  //   scriptal's run(api, parameters, scale) reads once: a host shows a change by running the
  //   scriptal again with the panel's values preset (menuPresets).
  // - Environment: an environment's menu(); setMenuValue calls its setParamValue.
  enum class Kind { Scriptal, ModelParameters, Environment };
  std::string title, owner;
  std::vector<MenuItem> items;
  Kind kind = Kind::Scriptal;
};

// A value a menu item does not take, or an item that does not exist.
class MenuError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "integer", "float", "vector", "boolean", "string", "divider", "choice".
const char* menuItemTypeName(MenuItem::Type type);
// The inverse; throws MenuError for another name.
MenuItem::Type menuItemType(std::string_view name);

// `value` as `item` (of `owner`) holds it; throws MenuError.
Variant checkMenuValue(const MenuItem& item, const Variant& value, std::string_view owner);
// `text` read as a value of `item`, then checked; throws MenuError.
Variant parseMenuValue(const MenuItem& item, std::string_view text, std::string_view owner);
// The item's current value as text that parseMenuValue reads back.
std::string formatMenuValue(const MenuItem& item);
// A value in that text form: numbers shortest round-trip, booleans true/false, vectors and
// lists of numbers comma-separated.
std::string menuValueText(const Variant& value);

// Every value of the scriptal's panels (not the environments') as "owner.name" = text, in panel
// order: what ScriptRuntime::presetMenuValues takes to run the scriptal again with them.
std::vector<std::pair<std::string, std::string>> menuPresets(const std::vector<MenuPanel>& panels);

}  // namespace deco
