#include "host/event_file.h"

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/regular_file.h"
#include "core/shortest_number.h"
#include "host/json_input.h"

namespace deco {

namespace {

using json = nlohmann::json;
using Type = InputEvent::Type;

struct TypeInfo {
  Type type;
  const char* name;
  std::set<std::string> fields;  // besides type, t and steps
};

const std::vector<TypeInfo>& types() {
  static const std::set<std::string> pointer = {"x", "y", "z", "pointerType", "pressure", "tiltX", "tiltY", "shift", "ctrl", "alt", "meta"};
  static const std::vector<TypeInfo> table = {
      {Type::PointerDown, "pointerdown", pointer},
      {Type::PointerMove, "pointermove", pointer},
      {Type::PointerUp, "pointerup", pointer},
      {Type::Click, "click", {"x", "y"}},
      {Type::Menu, "menu", {"owner", "name", "value", "continues"}},
      {Type::Undo, "undo", {}},
      {Type::Redo, "redo", {}},
      {Type::Key, "key", {"key", "shift", "ctrl", "alt", "meta"}},
      {Type::Symbol, "symbol", {"index", "file", "svg", "color"}},
      {Type::Enable, "enable", {"index", "enabled"}},
      {Type::Shapes, "shapes", {"file", "svg"}},
      {Type::Step, "step", {}},
  };
  return table;
}

const TypeInfo& infoOf(Type type) {
  for (const auto& info : types())
    if (info.type == type) return info;
  throw std::logic_error("event type without a name");
}

// Reads the fields of one event, each error naming the file, the event and the field.
class EventReader {
 public:
  EventReader(const std::string& file, size_t index, const json& object) : file_(file), index_(index), object_(object) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw EventFileError(file_ + ": event " + std::to_string(index_) + (field.empty() ? "" : ": field \"" + field + "\"") +
                         ": " + message);
  }
  bool has(const char* field) const { return object_.contains(field); }
  const json& get(const char* field) const {
    if (!has(field)) fail(field, "missing");
    return object_.at(field);
  }
  // Finite: parseJsonInput refuses a number out of double's range (1e400).
  double number(const char* field, double fallback, bool required = false) const {
    if (!has(field) && !required) return fallback;
    const json& v = get(field);
    if (!v.is_number()) fail(field, "expected a number, got " + excerptJson(v));
    return v.get<double>();
  }
  // A number in [min, max], `fallback` when absent.
  double numberIn(const char* field, double fallback, double min, double max) const {
    if (!has(field)) return fallback;
    const json& v = get(field);
    if (!v.is_number() || !(v.get<double>() >= min && v.get<double>() <= max)) {
      std::string range;
      appendShortest(range, min);
      range += " to ";
      appendShortest(range, max);
      fail(field, "expected a number from " + range + ", got " + excerptJson(v));
    }
    return v.get<double>();
  }
  bool boolean(const char* field, bool fallback, bool required = false) const {
    if (!has(field) && !required) return fallback;
    const json& v = get(field);
    if (!v.is_boolean()) fail(field, "expected true or false, got " + excerptJson(v));
    return v.get<bool>();
  }
  std::string string(const char* field) const {
    const json& v = get(field);
    if (!v.is_string()) fail(field, "expected a string, got " + excerptJson(v));
    return v.get<std::string>();
  }
  // A whole number in [0, max]; `why` explains the maximum.
  uint64_t count(const char* field, uint64_t fallback, uint64_t max, const char* why = "") const {
    if (!has(field)) return fallback;
    const json& v = get(field);
    if (!v.is_number_unsigned() || v.get<uint64_t>() > max)
      fail(field, "expected a whole number from 0 to " + std::to_string(max) + why + ", got " + excerptJson(v));
    return v.get<uint64_t>();
  }

 private:
  const std::string& file_;
  size_t index_;
  const json& object_;
};

Variant menuValue(const EventReader& r, const json& v) {
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array() && (v.size() == 3 || v.size() == 4)) {
    VectorValue vector;
    vector.size = static_cast<int>(v.size());
    double* c[] = {&vector.v.x, &vector.v.y, &vector.v.z, &vector.v.w};
    for (size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number()) r.fail("value", "expected numbers in the vector, got " + excerptJson(v[i]));
      *c[i] = v[i].get<double>();
    }
    return vector;
  }
  r.fail("value", "expected a number, a boolean, a string or a vector [x, y, z], got " + excerptJson(v));
}

json menuValueJson(const Variant& v) {
  if (auto b = v.get<bool>()) return *b;
  if (auto d = v.get<double>()) return *d;
  if (auto s = v.get<std::string>()) return *s;
  if (auto vec = v.get<VectorValue>()) {
    json a = json::array({vec->v.x, vec->v.y, vec->v.z});
    if (vec->size == 4) a.push_back(vec->v.w);
    return a;
  }
  return nullptr;
}

// "file" or "svg" (not both); `required`: one of them must be there.
void readSvgSource(const EventReader& r, InputEvent& e, bool required) {
  bool file = r.has("file") && !r.get("file").is_null(), svg = r.has("svg") && !r.get("svg").is_null();
  if (file && svg) r.fail("svg", "give either \"file\" or \"svg\", not both");
  if (required && !file && !svg) r.fail("file", "missing (or \"svg\")");
  if (file) e.file = r.string("file");
  if (svg) e.svg = r.string("svg");
}

InputEvent readEvent(const std::string& file, size_t index, const json& object, uint64_t maxSteps) {
  EventReader r(file, index, object);
  if (!object.is_object()) r.fail("", "expected an object {\"type\": …}, got " + excerptJson(object));
  std::string typeName = r.string("type");
  const TypeInfo* info = nullptr;
  for (const auto& t : types())
    if (typeName == t.name) info = &t;
  if (!info) r.fail("type", "unknown event type \"" + typeName + "\"");
  for (const auto& [key, value] : object.items())
    if (key != "type" && key != "t" && key != "steps" && !info->fields.count(key))
      r.fail(key, "not a field of a " + typeName + " event");

  InputEvent e;
  e.type = info->type;
  e.t = r.numberIn("t", 0, 0, kMaxEventTime);
  e.steps = r.count("steps", e.isPointer() ? 1 : 0, maxSteps, " (the most steps an event may run: deco run --max-steps)");
  switch (e.type) {
    case Type::PointerDown:
    case Type::PointerMove:
    case Type::PointerUp:
      if (r.has("pointerType")) {
        std::string type = r.string("pointerType");
        if (type != "mouse" && type != "pen")
          r.fail("pointerType", "expected \"mouse\" or \"pen\", got " + excerptJson(json(type)));
        e.pointer = type == "pen" ? GuiEvent::Pointer::Pen : GuiEvent::Pointer::Mouse;
      }
      e.pressure = r.numberIn("pressure", 1, 0, 1);
      e.tiltX = r.numberIn("tiltX", 0, -90, 90);
      e.tiltY = r.numberIn("tiltY", 0, -90, 90);
      e.position = {r.number("x", 0, true), r.number("y", 0, true), r.number("z", 0)};
      break;
    case Type::Click:
      e.position = {r.number("x", 0, true), r.number("y", 0, true), 0};
      break;
    case Type::Menu:
      e.owner = r.string("owner");
      e.name = r.string("name");
      e.value = menuValue(r, r.get("value"));
      e.continues = r.boolean("continues", false);
      break;
    case Type::Key:
      e.key = r.string("key");
      if (!singleCharacter(e.key)) r.fail("key", "expected one character, got " + excerptJson(json(e.key)));
      break;
    case Type::Symbol: {
      e.index = r.count("index", 0, kMaxEventIndex);
      r.get("index");
      readSvgSource(r, e, false);
      if (r.has("color")) {
        const json& c = r.get("color");
        auto component = [](const json& x) { return x.is_number() && x.get<double>() >= 0 && x.get<double>() <= 1; };
        if (!c.is_array() || c.size() != 3 || !component(c[0]) || !component(c[1]) || !component(c[2]))
          r.fail("color", "expected [r, g, b], each from 0 to 1, got " + excerptJson(c));
        e.color = {c[0].get<double>(), c[1].get<double>(), c[2].get<double>(), 1};
      }
      break;
    }
    case Type::Enable:
      e.index = r.count("index", 0, kMaxEventIndex);
      r.get("index");
      e.enabled = r.boolean("enabled", true, true);
      break;
    case Type::Shapes: readSvgSource(r, e, true); break;
    case Type::Undo:
    case Type::Redo:
    case Type::Step: break;
  }
  if (e.isPointer() || e.type == Type::Key) {
    e.shift = r.boolean("shift", false);
    e.ctrl = r.boolean("ctrl", false);
    e.alt = r.boolean("alt", false);
    e.meta = r.boolean("meta", false);
  }
  return e;
}

}  // namespace

const char* eventTypeName(InputEvent::Type type) { return infoOf(type).name; }

std::optional<uint32_t> singleCharacter(std::string_view text) {
  if (text.empty()) return std::nullopt;
  auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
  size_t length = byte(0) < 0x80 ? 1 : (byte(0) >> 5) == 0x6 ? 2 : (byte(0) >> 4) == 0xE ? 3 : (byte(0) >> 3) == 0x1E ? 4 : 0;
  if (length == 0 || text.size() != length) return std::nullopt;
  uint32_t c = length == 1 ? byte(0) : byte(0) & (0xFF >> (length + 1));
  for (size_t i = 1; i < length; ++i) {
    if ((byte(i) >> 6) != 0x2) return std::nullopt;
    c = (c << 6) | (byte(i) & 0x3F);
  }
  return c;
}

std::string utf8(uint32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

EventLog parseEvents(const std::string& text, const std::string& name, uint64_t maxSteps) {
  json doc;
  try {
    doc = parseJsonInput(text);
  } catch (const JsonInputError& e) {
    throw EventFileError(name + ": " + e.what());
  }
  auto fail = [&](const std::string& message) -> void { throw EventFileError(name + ": " + message); };
  if (!doc.is_object()) fail("expected an object {\"deco-events\": 1, \"events\": […]}");
  for (const auto& [key, value] : doc.items())
    if (key != "deco-events" && key != "seed" && key != "events") fail("unknown field \"" + key + "\"");
  if (!doc.contains("deco-events") || doc["deco-events"] != 1) fail("field \"deco-events\": expected 1 (the format's version)");
  EventLog log;
  if (doc.contains("seed")) {
    const json& s = doc["seed"];
    if (!s.is_number_unsigned() || s.get<uint64_t>() > UINT32_MAX) fail("field \"seed\": expected a whole number in [0, 4294967295]");
    log.seed = s.get<uint32_t>();
  }
  if (!doc.contains("events") || !doc["events"].is_array()) fail("field \"events\": expected an array of events");
  const json& events = doc["events"];
  for (size_t i = 0; i < events.size(); ++i) log.events.push_back(readEvent(name, i, events[i], maxSteps));
  return log;
}

std::string formatEvents(const EventLog& log) {
  // One event per line, fields in a fixed order: the same log gives the same bytes.
  std::ostringstream out;
  out << "{\"deco-events\": 1, \"seed\": " << log.seed << ",\n \"events\": [";
  for (size_t i = 0; i < log.events.size(); ++i) {
    const InputEvent& e = log.events[i];
    json o = json::object();
    o["type"] = eventTypeName(e.type);
    switch (e.type) {
      case Type::PointerDown:
      case Type::PointerMove:
      case Type::PointerUp:
        o["pointerType"] = e.pointer == GuiEvent::Pointer::Pen ? "pen" : "mouse";
        if (e.pointer == GuiEvent::Pointer::Pen) o["pressure"] = e.pressure;
        o["tiltX"] = e.tiltX;
        o["tiltY"] = e.tiltY;
        [[fallthrough]];
      case Type::Click:
        o["x"] = e.position.x;
        o["y"] = e.position.y;
        if (e.position.z != 0) o["z"] = e.position.z;  // 2D recordings keep their bytes
        break;
      case Type::Menu:
        o["owner"] = e.owner;
        o["name"] = e.name;
        o["value"] = menuValueJson(e.value);
        if (e.continues) o["continues"] = true;
        break;
      case Type::Key: o["key"] = e.key; break;
      case Type::Symbol:
        o["index"] = e.index;
        o["color"] = json::array({e.color.r, e.color.g, e.color.b});
        [[fallthrough]];
      case Type::Shapes:
        if (e.file) o["file"] = *e.file;
        if (e.svg) o["svg"] = *e.svg;
        break;
      case Type::Enable:
        o["index"] = e.index;
        o["enabled"] = e.enabled;
        break;
      case Type::Undo:
      case Type::Redo:
      case Type::Step: break;
    }
    if (e.isPointer() || e.type == Type::Key) {
      o["shift"] = e.shift;
      o["ctrl"] = e.ctrl;
      o["alt"] = e.alt;
      o["meta"] = e.meta;
    }
    o["t"] = e.t;
    o["steps"] = e.steps;
    out << (i ? ",\n  " : "\n  ") << o.dump();
  }
  out << "\n]}\n";
  return out.str();
}

EventLog readEventFile(const std::filesystem::path& file, uint64_t maxSteps) {
  return parseEvents(readRegularFile<EventFileError>(file, kEventsFile), file.string(), maxSteps);
}

}  // namespace deco
