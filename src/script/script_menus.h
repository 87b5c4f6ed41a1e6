// ScriptMenus: the scriptal's menus as the plug-in layer sees them (paper Section 8.1), behind
// ScriptRuntime::menus / setMenuValue / presetMenuValues. The items and their bindings to
// variables live in JS (src/script/js/menu.js: Engine.makeMenu, decoMenu read by
// Engine.evalFile("_Deco Menu.jsx")); this side turns them into MenuPanels, checks every value
// a host sets (engine/menu.h), keeps the preset values until a menu declares their names, and
// adds each environment's menu() as a panel of its own.
//
// Presets: ("name" | "owner.name", text) pairs. While a makeMenu call (or the decoMenu read)
// declares its items, an item takes the last preset naming it — "owner.name" for that owner's
// item, "name" for every item of that name in the call — instead of its initial value; the
// presets it took are used up when the call ends, so a menu made again later keeps the values
// the variables have then. takeUnused() hands back the presets no menu took.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <string>
#include <utility>
#include <vector>

#include "engine/menu.h"
#include "script/js_handles.h"

namespace deco {

class ScriptRuntime;

class ScriptMenus {
 public:
  explicit ScriptMenus(ScriptRuntime& runtime);
  ~ScriptMenus();

  std::vector<MenuPanel> panels();
  void setValue(const std::string& owner, const std::string& name, const Variant& value);
  void preset(std::vector<std::pair<std::string, std::string>> values);
  std::vector<std::pair<std::string, std::string>> takeUnused();

  // Called by menu.js through the natives (installMenuNatives): the value a preset gives the
  // item `descriptor` of `owner` (null when none does), and the end of a declaring call.
  JSValueRef presetFor(const std::string& owner, JSObjectRef descriptor);
  void declared();

 private:
  struct Preset {
    std::string key, text;
    bool taken = false, usedUp = false;
  };
  MenuItem itemFromJS(JSObjectRef descriptor);

  ScriptRuntime& rt_;
  std::vector<Preset> presets_;
  js::Protected panelsFn_, assignFn_;
};

// __native.menuPreset(owner, descriptor) and __native.menuDeclared().
void installMenuNatives(JSContextRef ctx, JSObjectRef natives);

}  // namespace deco
