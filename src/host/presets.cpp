#include "host/presets.h"

#include <algorithm>

#include "script/runtime.h"

namespace deco {

void applyUnusedPresets(ScriptRuntime& runtime) {
  std::vector<MenuPanel> panels = runtime.menus();
  for (const auto& [name, value] : runtime.takeUnusedPresets()) {
    size_t dot = name.rfind('.');
    std::string owner = dot == std::string::npos ? "" : name.substr(0, dot);
    bool environment = !owner.empty() && std::any_of(panels.begin(), panels.end(), [&](const MenuPanel& p) {
      return p.kind == MenuPanel::Kind::Environment && p.owner == owner;
    });
    if (environment)
      runtime.setMenuValueText(owner, name.substr(dot + 1), value);
    else
      runtime.setVariable(name, value);
  }
}

}  // namespace deco
