#include "host/presets.h"

#include <algorithm>

#include "engine/menu.h"
#include "script/runtime.h"

namespace deco {
namespace {

// "--set NAME: the scriptal has no menu item or variable of that name (menu items: …; variables: …)".
std::string unknownPresetMessage(const std::string& name, const std::vector<MenuPanel>& panels,
                                 const std::vector<std::string>& variables) {
  auto list = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
    return text.empty() ? std::string("none") : text;
  };
  std::vector<std::string> items;
  for (const MenuPanel& panel : panels)
    for (const MenuItem& item : panel.items)
      if (item.type != MenuItem::Type::Divider && !item.name.empty())
        items.push_back(panel.kind == MenuPanel::Kind::Environment ? panel.owner + "." + item.name : item.name);
  std::vector<std::string> others;  // a menu's variable is listed as its item
  for (const std::string& v : variables)
    if (std::find(items.begin(), items.end(), v) == items.end()) others.push_back(v);
  return "--set " + name + ": the scriptal has no menu item or variable of that name (menu items: " + list(items) +
         "; variables: " + list(others) + ")";
}

}  // namespace


void applyUnusedPresets(ScriptRuntime& runtime) {
  std::vector<MenuPanel> panels = runtime.menus();
  for (const auto& [name, value] : runtime.takeUnusedPresets()) {
    size_t dot = name.rfind('.');
    std::string owner = dot == std::string::npos ? "" : name.substr(0, dot);
    bool environment = !owner.empty() && std::any_of(panels.begin(), panels.end(), [&](const MenuPanel& p) {
      return p.kind == MenuPanel::Kind::Environment && p.owner == owner;
    });
    if (environment) {
      runtime.setMenuValueText(owner, name.substr(dot + 1), value);
      continue;
    }
    std::vector<std::string> variables = runtime.settableVariables();
    if (std::find(variables.begin(), variables.end(), name) == variables.end())
      throw UnknownPreset(unknownPresetMessage(name, panels, variables));
    runtime.setVariable(name, value);
  }
}

}  // namespace deco
