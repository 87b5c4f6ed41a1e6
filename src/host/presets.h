// Presets: the one rule by which a host's "NAME" or "OWNER.NAME" = text values (--set, a
// reload's menu values, the studio's fill dialog) reach a scriptal (ModelRunner::load).
// Menus first: a menu item that declares the name takes its value when the menu is made
// (ScriptRuntime::presetMenuValues, before the top level draws). After the load, the values no
// menu took (ScriptRuntime::takeUnusedPresets): "ENVIRONMENT.NAME" of a loaded environment with
// a menu goes to that menu (ScriptRuntime::setMenuValueText: its setParamValue); any other name
// is a global the scriptal declares (ScriptRuntime::setVariable, then variableUpdated(NAME)).
// Errors are theirs: MenuError, ScriptError naming the variable; a name that is neither a
// menu item nor a variable the scriptal declares is UnknownPreset, listing the names there are.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace deco {

class ScriptRuntime;

using Presets = std::vector<std::pair<std::string, std::string>>;

// A host's usage error (`deco` exits 2): the message lists the menu items and variables.
struct UnknownPreset : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

void applyUnusedPresets(ScriptRuntime& runtime);

}  // namespace deco
