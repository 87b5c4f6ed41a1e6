#include "engine/menu.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "core/shortest_number.h"

namespace deco {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string number(double v) {
  std::string s;
  appendShortest(s, v);
  return s;
}

// owner.name ("label"): how an error names the item.
std::string where(const MenuItem& item, std::string_view owner) {
  std::string s(owner);
  if (!s.empty()) s += '.';
  s += item.name;
  if (std::string_view label = trim(item.label); !label.empty()) s += " (\"" + std::string(label) + "\")";
  return s;
}

std::optional<std::pair<double, double>> range(const MenuItem& item) {
  const double* lo = item.minimum.get<double>();
  const double* hi = item.maximum.get<double>();
  if (lo && hi && *lo < *hi) return std::pair{*lo, *hi};
  return std::nullopt;
}

std::string describe(const Variant& v) {
  if (v.isNull()) return "nothing";
  if (auto* d = v.get<double>()) return number(*d);
  if (auto* b = v.get<bool>()) return *b ? "true" : "false";
  if (auto* s = v.get<std::string>()) return "\"" + *s + "\"";
  if (auto* vec = v.get<VectorValue>()) {
    const double c[4] = {vec->v.x, vec->v.y, vec->v.z, vec->v.w};
    std::string s = "a vector (";
    for (int i = 0; i < std::clamp(vec->size, 2, 4); ++i) s += (i ? ", " : "") + number(c[i]);
    return s + ")";
  }
  if (auto* list = v.get<Args>()) return "a list of " + std::to_string(list->size());
  if (v.is<Frame>()) return "a frame";
  if (v.is<ModuleRef>()) return "a module";
  if (v.is<GeometryRef>()) return "a geometry";
  return "an object";
}

std::string takes(const MenuItem& item) {
  auto r = range(item);
  std::string in = r ? " in [" + number(r->first) + ", " + number(r->second) + "]" : "";
  switch (item.type) {
    case MenuItem::Type::Integer: return "an integer" + in;
    case MenuItem::Type::Float: return "a number" + in;
    case MenuItem::Type::Boolean: return "true or false (or 1 or 0)";
    case MenuItem::Type::String: return "a string";
    case MenuItem::Type::Vector: return "a colour: 3 or 4 components" + (r ? in : std::string(" (numbers)"));
    case MenuItem::Type::Choice: {
      std::string s = "one of ";
      for (size_t i = 0; i < item.choices.size(); ++i)
        s += (i ? i + 1 == item.choices.size() ? " or " : ", " : "") + ("\"" + std::string(trim(item.choices[i])) + "\"");
      return s + " (or its number, 1 to " + std::to_string(item.choices.size()) + ")";
    }
    case MenuItem::Type::Divider: break;
  }
  return "nothing";
}

[[noreturn]] void reject(const MenuItem& item, std::string_view owner, const std::string& got) {
  throw MenuError(where(item, owner) + ": takes " + takes(item) + ", got " + got);
}

bool inRange(const MenuItem& item, double v) {
  auto r = range(item);
  return std::isfinite(v) && (!r || (v >= r->first && v <= r->second));
}

std::optional<double> parseNumber(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "#rrggbb", "#rrggbbaa" or "r,g,b[,a]" as the components; nullopt when it is neither.
std::optional<Args> parseColour(std::string_view text) {
  text = trim(text);
  Args parts;
  if (!text.empty() && text.front() == '#') {
    if (text.size() != 7 && text.size() != 9) return std::nullopt;
    for (size_t i = 1; i < text.size(); i += 2) {
      unsigned byte = 0;
      auto [end, ec] = std::from_chars(text.data() + i, text.data() + i + 2, byte, 16);
      if (ec != std::errc() || end != text.data() + i + 2) return std::nullopt;
      parts.push_back(byte / 255.0);
    }
    return parts;
  }
  for (size_t start = 0;;) {
    size_t comma = text.find(',', start);
    auto v = parseNumber(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (!v) return std::nullopt;
    parts.push_back(*v);
    if (comma == std::string_view::npos) return parts;
    start = comma + 1;
  }
}

}  // namespace

const char* menuItemTypeName(MenuItem::Type type) {
  switch (type) {
    case MenuItem::Type::Integer: return "integer";
    case MenuItem::Type::Float: return "float";
    case MenuItem::Type::Vector: return "vector";
    case MenuItem::Type::Boolean: return "boolean";
    case MenuItem::Type::String: return "string";
    case MenuItem::Type::Divider: return "divider";
    case MenuItem::Type::Choice: return "choice";
  }
  return "float";
}

MenuItem::Type menuItemType(std::string_view name) {
  for (auto type : {MenuItem::Type::Integer, MenuItem::Type::Float, MenuItem::Type::Vector, MenuItem::Type::Boolean,
                    MenuItem::Type::String, MenuItem::Type::Divider, MenuItem::Type::Choice})
    if (name == menuItemTypeName(type)) return type;
  throw MenuError("no menu item type \"" + std::string(name) + "\"");
}

Variant checkMenuValue(const MenuItem& item, const Variant& value, std::string_view owner) {
  const double* d = value.get<double>();
  switch (item.type) {
    case MenuItem::Type::Divider: throw MenuError(where(item, owner) + ": is a divider, it holds no value");
    case MenuItem::Type::Integer:
      if (!d || std::floor(*d) != *d || !inRange(item, *d)) reject(item, owner, describe(value));
      return *d;
    case MenuItem::Type::Float:
      if (!d || !inRange(item, *d)) reject(item, owner, describe(value));
      return *d;
    case MenuItem::Type::Boolean:
      if (auto* b = value.get<bool>()) return *b;
      if (d && (*d == 0 || *d == 1)) return *d == 1;
      reject(item, owner, describe(value));
    case MenuItem::Type::String:
      if (auto* s = value.get<std::string>()) return *s;
      reject(item, owner, describe(value));
    case MenuItem::Type::Choice: {
      double n = static_cast<double>(item.choices.size());
      if (d && std::floor(*d) == *d && *d >= 1 && *d <= n) return *d;
      if (auto* s = value.get<std::string>())
        for (size_t i = 0; i < item.choices.size(); ++i)
          if (trim(item.choices[i]) == trim(*s)) return static_cast<double>(i + 1);
      reject(item, owner, describe(value));
    }
    case MenuItem::Type::Vector: {
      Args components;
      if (auto* vec = value.get<VectorValue>(); vec && (vec->size == 3 || vec->size == 4)) {
        components = {vec->v.x, vec->v.y, vec->v.z};
        if (vec->size == 4) components.push_back(vec->v.w);
      }
      if (auto* list = value.get<Args>()) components = *list;
      if (components.size() != 3 && components.size() != 4) reject(item, owner, describe(value));
      double c[4] = {0, 0, 0, 0};
      for (size_t i = 0; i < components.size(); ++i) {
        const double* x = components[i].get<double>();
        if (!x || !inRange(item, *x))
          reject(item, owner, "component " + std::to_string(i + 1) + " = " + describe(components[i]));
        c[i] = *x;
      }
      return VectorValue{{c[0], c[1], c[2], c[3]}, static_cast<int>(components.size())};
    }
  }
  reject(item, owner, describe(value));
}

Variant parseMenuValue(const MenuItem& item, std::string_view text, std::string_view owner) {
  std::string got = "\"" + std::string(text) + "\"";
  switch (item.type) {
    case MenuItem::Type::Divider: return checkMenuValue(item, Variant{}, owner);
    case MenuItem::Type::Integer:
    case MenuItem::Type::Float:
      if (auto v = parseNumber(text)) return checkMenuValue(item, *v, owner);
      reject(item, owner, got);
    case MenuItem::Type::Boolean: {
      std::string t = lower(trim(text));
      if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
      if (t == "false" || t == "0" || t == "no" || t == "off") return false;
      reject(item, owner, got);
    }
    case MenuItem::Type::String: return std::string(text);
    case MenuItem::Type::Choice:
      if (auto v = parseNumber(text)) return checkMenuValue(item, *v, owner);
      return checkMenuValue(item, std::string(text), owner);
    case MenuItem::Type::Vector:
      if (auto parts = parseColour(text)) return checkMenuValue(item, *parts, owner);
      throw MenuError(where(item, owner) + ": takes a colour as #rrggbb or r,g,b (components" +
                      (range(item) ? " in [" + number(range(item)->first) + ", " + number(range(item)->second) + "]"
                                   : std::string()) +
                      "), got " + got);
  }
  reject(item, owner, got);
}

std::string menuValueText(const Variant& v) {
  if (auto* d = v.get<double>()) return number(*d);
  if (auto* b = v.get<bool>()) return *b ? "true" : "false";
  if (auto* s = v.get<std::string>()) return *s;
  std::string s;
  if (auto* vec = v.get<VectorValue>()) {
    const double c[4] = {vec->v.x, vec->v.y, vec->v.z, vec->v.w};
    for (int i = 0; i < std::clamp(vec->size, 2, 4); ++i) s += (i ? "," : "") + number(c[i]);
  } else if (auto* list = v.get<Args>()) {
    for (const Variant& x : *list) s += (s.empty() ? "" : ",") + menuValueText(x);
  }
  return s;
}

std::string formatMenuValue(const MenuItem& item) { return menuValueText(item.value); }

std::vector<std::pair<std::string, std::string>> menuPresets(const std::vector<MenuPanel>& panels) {
  std::vector<std::pair<std::string, std::string>> presets;
  for (const MenuPanel& panel : panels) {
    if (panel.kind == MenuPanel::Kind::Environment) continue;
    for (const MenuItem& item : panel.items)
      if (item.type != MenuItem::Type::Divider) presets.emplace_back(panel.owner + "." + item.name, formatMenuValue(item));
  }
  return presets;
}

}  // namespace deco
