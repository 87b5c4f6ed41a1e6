#include "studio/client_message.h"

#include <cmath>
#include <limits>

#include "host/json_input.h"

namespace deco {
namespace {

using nlohmann::json;

class Fields {
 public:
  Fields(const json& object, std::string type) : o_(object), type_(std::move(type)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw MessageError{type_ + ": field \"" + field + "\" " + what, field, type_};
  }
  const json* find(const char* name) const {
    auto it = o_.find(name);
    return it == o_.end() ? nullptr : &*it;
  }
  const json& require(const char* name) const {
    const json* v = find(name);
    if (!v) fail(name, "is missing");
    return *v;
  }
  double number(const char* name) const { return numberAt(require(name), name); }
  double number(const char* name, double fallback, double min, double max) const {
    const json* v = find(name);
    if (!v) return fallback;
    double d = numberAt(*v, name);
    if (d < min || d > max) fail(name, "must be between " + std::to_string(min) + " and " + std::to_string(max));
    return d;
  }
  double numberAt(const json& v, const char* name) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(name, "must be a finite number");
    return v.get<double>();
  }
  size_t index(const char* name) const {
    const json& v = require(name);
    if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() > 1'000'000)
      fail(name, "must be an integer from 0 to 1000000");
    return v.get<size_t>();
  }
  std::string string(const char* name) const {
    const json& v = require(name);
    if (!v.is_string()) fail(name, "must be a string");
    return v.get<std::string>();
  }
  bool boolean(const char* name, std::optional<bool> fallback = std::nullopt) const {
    const json* v = find(name);
    if (!v) {
      if (!fallback) fail(name, "is missing");
      return *fallback;
    }
    if (!v->is_boolean()) fail(name, "must be true or false");
    return v->get<bool>();
  }
  // One of `choices`; `fallback` when absent (empty: required).
  std::string choice(const char* name, std::initializer_list<const char*> choices, const char* fallback = "") const {
    const json* v = find(name);
    if (!v && *fallback) return fallback;
    std::string list;
    for (const char* c : choices) list += std::string(list.empty() ? "" : ", ") + '"' + c + '"';
    if (!v || !v->is_string()) fail(name, v ? "must be one of " + list : "is missing");
    for (const char* c : choices)
      if (v->get<std::string>() == c) return c;
    fail(name, "must be one of " + list);
  }
  void modifiers(GuiEvent& e) const {
    e.shift = boolean("shift", false);
    e.control = boolean("ctrl", false);
    e.alt = boolean("alt", false);
    e.meta = boolean("meta", false);
  }

 private:
  const json& o_;
  std::string type_;
};

Variant menuValue(const Fields& f) {
  const json& v = f.require("value");
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return f.numberAt(v, "value");
  if (v.is_array() && !v.empty() && v.size() <= 4) {
    Args items;
    for (const json& x : v) items.emplace_back(f.numberAt(x, "value"));
    return items;
  }
  f.fail("value", "must be a number, a boolean, a string or an array of 1 to 4 numbers");
}

}  // namespace

ClientMessage parseClientMessage(std::string_view text) {
  if (text.size() > kMaxClientMessageBytes)
    throw MessageError{"message of " + std::to_string(text.size()) + " bytes is over the limit of " +
                           std::to_string(kMaxClientMessageBytes), "", ""};
  json o;
  try {
    o = parseJsonInput(text);
  } catch (const JsonInputError& e) {
    throw MessageError{std::string("message: ") + e.what(), "", ""};
  }
  if (!o.is_object()) throw MessageError{"message must be a JSON object", "", ""};
  auto t = o.find("type");
  if (t == o.end() || !t->is_string()) throw MessageError{"message needs a string field \"type\"", "type", ""};
  std::string type = t->get<std::string>();
  Fields f(o, type);
  using namespace msg;
  if (type == "open") {
    if (f.find("source")) return OpenSource{f.string("source"), f.find("name") ? f.string("name") : "dropped.js"};
    return OpenLibrary{f.string("path"), f.index("root")};
  }
  if (type == "pointer") {
    Pointer p;
    std::string phase = f.choice("phase", {"down", "move", "up"});
    p.event.type = phase == "down" ? GuiEvent::Type::PointerDown
                   : phase == "up" ? GuiEvent::Type::PointerUp
                                   : GuiEvent::Type::PointerMove;
    p.event.position = {f.number("x"), f.number("y"), f.number("z", 0, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max())};
    p.event.pointer = f.choice("pointerType", {"mouse", "pen"}, "mouse") == std::string("pen") ? GuiEvent::Pointer::Pen
                                                                                               : GuiEvent::Pointer::Mouse;
    p.event.pressure = f.number("pressure", 1, 0, 1);
    p.event.tiltX = f.number("tiltX", 0, -90, 90);
    p.event.tiltY = f.number("tiltY", 0, -90, 90);
    p.event.button = static_cast<int>(f.number("buttons", 1, 0, 65535));
    f.modifiers(p.event);
    p.t = f.number("t", 0, 0, 1e15);
    return p;
  }
  if (type == "key") {
    Key k;
    k.key = f.string("key");
    if (k.key.empty() || k.key.size() > 32) f.fail("key", "must be a key name of 1 to 32 bytes");
    k.event.type = f.choice("phase", {"down", "up"}, "down") == std::string("down") ? GuiEvent::Type::KeyDown
                                                                                    : GuiEvent::Type::KeyUp;
    // A single character is its code point's first byte's value; named keys (Escape…) are 0.
    k.event.key = k.key.size() == 1 ? static_cast<unsigned char>(k.key[0]) : 0;
    f.modifiers(k.event);
    return k;
  }
  if (type == "click") return Click{f.number("x"), f.number("y")};
  if (type == "shapes") return Shapes{f.string("svg")};
  if (type == "symbol") {
    Symbol s{f.index("index"), std::nullopt, Color{0, 0, 0, 1}};
    const json& svg = f.require("svg");
    if (!svg.is_null()) s.svg = f.string("svg");
    if (const json* c = f.find("color")) {
      if (!c->is_array() || c->size() != 3) f.fail("color", "must be [r, g, b] with components 0 to 1");
      double rgb[3];
      for (int i = 0; i < 3; ++i) {
        rgb[i] = f.numberAt((*c)[i], "color");
        if (rgb[i] < 0 || rgb[i] > 1) f.fail("color", "must be [r, g, b] with components 0 to 1");
      }
      s.color = {rgb[0], rgb[1], rgb[2], 1};
    }
    return s;
  }
  if (type == "enableSymbol") return EnableSymbol{f.index("index"), f.boolean("enabled")};
  if (type == "menu") return Menu{f.string("owner"), f.string("name"), menuValue(f), f.boolean("continues", false)};
  static const std::pair<const char*, ControlKind> controls[] = {
      {"play", ControlKind::Play}, {"pause", ControlKind::Pause}, {"step", ControlKind::Step},
      {"reset", ControlKind::Reset}, {"undo", ControlKind::Undo}, {"redo", ControlKind::Redo}};
  for (auto& [name, kind] : controls)
    if (type == name) return Control{kind};
  if (type == "export") {
    Export e{f.choice("format", {"svg", "png", "pdf", "glb", "obj", "webm", "mp4", "gif"}), 0, 0};
    for (auto [name, side] : {std::pair{"width", &e.width}, {"height", &e.height}}) {
      const json* v = f.find(name);
      if (!v) continue;
      if (!v->is_number_integer() || v->get<int64_t>() < 1 || v->get<int64_t>() > kMaxExportSide)
        f.fail(name, "must be an integer from 1 to " + std::to_string(kMaxExportSide));
      *side = v->get<int>();
    }
    return e;
  }
  if (type == "recording") return Recording{};
  if (type == "timeline") {
    if (f.require("index").is_null()) return Timeline{std::nullopt};
    return Timeline{f.index("index")};
  }
  if (type == "fill") {
    Fill fill{f.string("path"), f.index("root"), f.string("pattern"), 0, 0, {}, 1};
    for (auto [name, side] : {std::pair{"width", &fill.width}, {"height", &fill.height}}) {
      const json& v = f.require(name);
      if (!v.is_number_integer() || v.get<int64_t>() < 1 || v.get<int64_t>() > kMaxFillSide)
        f.fail(name, "must be an integer from 1 to " + std::to_string(kMaxFillSide));
      *side = v.get<int>();
    }
    double seed = f.number("seed", 1, 0, 4294967295.0);
    if (seed != std::floor(seed)) f.fail("seed", "must be an integer");
    fill.seed = static_cast<uint32_t>(seed);
    if (const json* values = f.find("values")) {
      if (!values->is_array()) f.fail("values", "must be an array of {owner, name, value}");
      for (size_t i = 0; i < values->size(); ++i) {
        const json& item = (*values)[i];
        if (!item.is_object()) f.fail("values", "must be an array of {owner, name, value}");
        try {
          Fields v(item, "fill");
          fill.values.push_back(Menu{v.string("owner"), v.string("name"), menuValue(v)});
        } catch (const MessageError& e) {
          throw MessageError{"fill: values[" + std::to_string(i) + "]: " + e.message.substr(e.message.find(' ') + 1),
                             "values", "fill"};
        }
      }
    }
    return fill;
  }
  throw MessageError{"unknown message type \"" + type + "\"", "type", type};
}

nlohmann::json errorReply(const MessageError& error) {
  json reply = {{"type", "error"}, {"message", error.message}};
  if (!error.field.empty()) reply["field"] = error.field;
  if (!error.request.empty()) reply["request"] = error.request;
  return reply;
}

}  // namespace deco
