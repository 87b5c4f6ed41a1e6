// Presets after a load: the --set values (Session::load's presets) that no menu took while the
// scriptal loaded (ScriptRuntime::takeUnusedPresets) — "ENVIRONMENT.NAME" of a loaded
// environment with a menu goes to that menu (ScriptRuntime::setMenuValueText: its
// setParamValue), any other name is a global the scriptal declares (ScriptRuntime::setVariable,
// then variableUpdated(NAME)). Errors are theirs: MenuError, ScriptError naming the variable.
#pragma once

#include "script/runtime.h"

namespace deco {

void applyUnusedPresets(ScriptRuntime& runtime);

}  // namespace deco
