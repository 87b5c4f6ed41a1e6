#include "script/script_menus.h"

#include "script/native_function.h"
#include "script/runtime.h"

namespace deco {
namespace {

JSObjectRef objectProperty(JSContextRef ctx, JSObjectRef o, const char* name) {
  JSValueRef v = js::property(ctx, o, name);
  return JSValueIsObject(ctx, v) ? JSValueToObject(ctx, v, nullptr) : nullptr;
}

std::string stringProperty(JSContextRef ctx, JSObjectRef o, const char* name) {
  JSValueRef v = js::property(ctx, o, name);
  return JSValueIsString(ctx, v) ? js::toString(ctx, v) : std::string();
}

unsigned length(JSContextRef ctx, JSObjectRef array) {
  return static_cast<unsigned>(js::toNumber(ctx, js::property(ctx, array, "length")));
}

JSObjectRef globalFunction(JSContextRef ctx, const char* name) {
  JSObjectRef f = objectProperty(ctx, JSContextGetGlobalObject(ctx), name);
  if (!f || !JSObjectIsFunction(ctx, f)) throw ScriptError(std::string("internal error: the prelude lacks ") + name);
  return f;
}

}  // namespace

ScriptMenus::ScriptMenus(ScriptRuntime& runtime)
    : rt_(runtime),
      panelsFn_(runtime.context(), globalFunction(runtime.context(), "__decoMenuPanels")),
      assignFn_(runtime.context(), globalFunction(runtime.context(), "__decoMenuAssign")) {}

ScriptMenus::~ScriptMenus() = default;

MenuItem ScriptMenus::itemFromJS(JSObjectRef d) {
  JSContextRef ctx = rt_.context();
  ScriptEnvironmentHost& host = rt_.environmentHost();
  MenuItem item;
  item.type = menuItemType(stringProperty(ctx, d, "type"));
  item.name = stringProperty(ctx, d, "name");
  item.label = stringProperty(ctx, d, "label");
  item.unit = stringProperty(ctx, d, "unit");
  item.value = host.fromJS(js::property(ctx, d, "value"));
  item.minimum = host.fromJS(js::property(ctx, d, "min"));
  item.maximum = host.fromJS(js::property(ctx, d, "max"));
  item.step = host.fromJS(js::property(ctx, d, "step"));
  if (JSObjectRef choices = objectProperty(ctx, d, "choices"))
    for (unsigned i = 0, n = length(ctx, choices); i < n; ++i)
      item.choices.push_back(js::toString(ctx, JSObjectGetPropertyAtIndex(ctx, choices, i, nullptr)));
  JSValueRef precision = js::property(ctx, d, "precision");
  if (JSValueIsNumber(ctx, precision)) item.precision = static_cast<int>(js::toNumber(ctx, precision));
  return item;
}

std::vector<MenuPanel> ScriptMenus::panels() {
  JSContextRef ctx = rt_.context();
  std::vector<MenuPanel> panels;
  JSValueRef list = rt_.callMethod(panelsFn_.object(), nullptr, {});
  JSObjectRef array = JSValueToObject(ctx, list, nullptr);
  for (unsigned p = 0, n = length(ctx, array); p < n; ++p) {
    JSObjectRef o = JSValueToObject(ctx, JSObjectGetPropertyAtIndex(ctx, array, p, nullptr), nullptr);
    MenuPanel panel;
    panel.title = stringProperty(ctx, o, "title");
    panel.owner = stringProperty(ctx, o, "owner");
    panel.kind = stringProperty(ctx, o, "kind") == "modelParameters" ? MenuPanel::Kind::ModelParameters
                                                                     : MenuPanel::Kind::Scriptal;
    JSObjectRef items = objectProperty(ctx, o, "items");
    for (unsigned i = 0, m = length(ctx, items); i < m; ++i)
      panel.items.push_back(itemFromJS(JSValueToObject(ctx, JSObjectGetPropertyAtIndex(ctx, items, i, nullptr), nullptr)));
    panels.push_back(std::move(panel));
  }
  Engine& engine = rt_.engine();
  for (size_t e = 0; e < engine.environmentCount(); ++e) {
    Environment& env = engine.environment(e);
    std::vector<MenuItem> items = env.menu();
    if (!items.empty())
      panels.push_back({env.objectName(), env.objectName(), std::move(items), MenuPanel::Kind::Environment});
  }
  return panels;
}

void ScriptMenus::setValue(const std::string& owner, const std::string& name, const Variant& value) {
  std::vector<MenuPanel> all = panels();
  for (const MenuPanel& panel : all) {
    if (panel.owner != owner) continue;
    for (const MenuItem& item : panel.items) {
      if (item.name != name || item.type == MenuItem::Type::Divider) continue;
      Variant checked = checkMenuValue(item, value, owner);
      if (panel.kind == MenuPanel::Kind::Environment) {
        Engine& engine = rt_.engine();
        for (size_t e = 0; e < engine.environmentCount(); ++e) {
          Environment& env = engine.environment(e);
          if (env.objectName() != owner) continue;
          bool taken = false;
          try {
            taken = env.setParamValue(name, checked);
          } catch (const std::exception& error) {
            throw MenuError(owner + "." + name + ": " + error.what());
          }
          if (!taken) throw MenuError(owner + "." + name + ": the environment's setParamValue refused the value");
          return;
        }
      }
      JSContextRef ctx = rt_.context();
      JSValueRef args[3] = {js::makeString(ctx, owner), js::makeString(ctx, name), rt_.environmentHost().toJS(checked)};
      rt_.callMethod(assignFn_.object(), nullptr, args);
      return;
    }
  }
  std::string known;
  for (const MenuPanel& panel : all)
    for (const MenuItem& item : panel.items)
      if (item.type != MenuItem::Type::Divider) known += (known.empty() ? "" : ", ") + panel.owner + "." + item.name;
  throw MenuError("setMenuValue: no menu item " + owner + "." + name +
                  (known.empty() ? " (the scriptal has no menu)" : " (the menus have " + known + ")"));
}

void ScriptMenus::preset(std::vector<std::pair<std::string, std::string>> values) {
  presets_.clear();
  for (auto& [key, text] : values) presets_.push_back({std::move(key), std::move(text)});
}

std::vector<std::pair<std::string, std::string>> ScriptMenus::takeUnused() {
  std::vector<std::pair<std::string, std::string>> unused;
  for (Preset& p : presets_)
    if (!p.taken && !p.usedUp) unused.emplace_back(std::move(p.key), std::move(p.text));
  presets_.clear();
  return unused;
}

JSValueRef ScriptMenus::presetFor(const std::string& owner, JSObjectRef descriptor) {
  MenuItem item = itemFromJS(descriptor);
  Preset* found = nullptr;
  for (Preset& p : presets_)
    if (!p.usedUp && (p.key == item.name || p.key == owner + "." + item.name)) {
      p.taken = true;  // an earlier one for the same item is overridden, not left over
      found = &p;
    }
  if (!found) return JSValueMakeNull(rt_.context());
  Variant value;
  try {
    value = parseMenuValue(item, found->text, owner);
  } catch (const MenuError& e) {
    throw MenuError("preset " + found->key + "=" + found->text + ": " + e.what());
  }
  return rt_.environmentHost().toJS(value);
}

void ScriptMenus::declared() {
  for (Preset& p : presets_)
    if (p.taken) p.usedUp = true;
}

namespace {

DECO_NATIVE(menuPreset) {
  return guarded(ctx, self, exception, [&] {
    if (argc < 2 || !JSValueIsObject(ctx, argv[1])) throw std::logic_error("internal error: menuPreset(owner, item)");
    return runtimeOf(self).menuModel().presetFor(js::toString(ctx, argv[0]), JSValueToObject(ctx, argv[1], nullptr));
  });
}

DECO_NATIVE(menuDeclared) {
  return guarded(ctx, self, exception, [&] {
    runtimeOf(self).menuModel().declared();
    return JSValueMakeUndefined(ctx);
  });
}

}  // namespace

void installMenuNatives(JSContextRef ctx, JSObjectRef natives) {
  static constexpr NativeEntry kNatives[] = {
      {"menuPreset", menuPreset},
      {"menuDeclared", menuDeclared},
  };
  addNatives(ctx, natives, kNatives);
}

}  // namespace deco
