// The events file (README "Events files"): a session's input as JSON — what the studio records
// and `deco run SCRIPTAL --events FILE` replays headless to the same scene, byte for byte.
//
//   { "deco-events": 1, "seed": 1, "events": [ {"type": "pointerdown", "x": 1, "y": 2, …}, … ] }
//
// Each event has a "type" and the fields of that type (all optional unless marked *):
//   pointerdown, pointermove, pointerup: x*, y*, z (scene units; z 0, written only when it is
//                not 0: the pointer in 3D), pointerType ("mouse" or "pen";
//                "mouse"), pressure (a pen's, 0…1; 1), tiltX, tiltY (0, degrees), shift, ctrl,
//                alt, meta (false); written: pointerType always, pressure for a pen
//   click:       x*, y* — a click into a shape of the boundary file (deco run --boundary)
//   menu:        owner*, name*, value* (number, boolean, string, or [x, y, z(, w)])
//   undo, redo
//   key:         key* (one character), shift, ctrl, alt, meta
//   symbol:      index*, file (an SVG file relative to the events file) or svg (SVG text) —
//                neither, or null: back to the default —, color ([r, g, b] in [0, 1], default
//                [0, 0, 0])
//   shapes:      file or svg* — the shapes later clicks click into (deco run --boundary gives
//                the first ones)
//   enable:      index*, enabled*
//   step:        — (only its steps)
// and, for every type: "t" (ms since the session began; informational) and "steps", the
// simulation steps that run after the event before the next one: default 1 for pointer events,
// 0 for the others. "seed" (default 1) seeds the engine's generator.
// Errors (EventFileError) name the file, the event's index (from 0) and the field: an unknown
// type or field, a missing field, a value of the wrong kind or out of range (below); the JSON
// parser's own message (with its line and column) for text that is not JSON. Values are quoted
// in messages cut to 80 bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/gui_event.h"
#include "core/variant.h"
#include "render/render_api.h"

namespace deco {

class EventFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct InputEvent {
  enum class Type { PointerDown, PointerMove, PointerUp, Click, Menu, Undo, Redo, Key, Symbol, Enable, Shapes, Step };
  Type type = Type::Step;
  double t = 0;
  uint64_t steps = 0;
  // Pointer events and clicks: position and pen; pointer events and keys: modifiers.
  Vector3 position;
  GuiEvent::Pointer pointer = GuiEvent::Pointer::Mouse;
  double pressure = 1, tiltX = 0, tiltY = 0;
  bool shift = false, ctrl = false, alt = false, meta = false;
  std::string key;
  // Menu; `continues`: the value continues the change of the same item before it (one slider
  // drag), no undo point of its own.
  std::string owner, name;
  Variant value;
  bool continues = false;
  // Symbol, enable and shapes: an SVG as a file name or as text.
  size_t index = 0;
  std::optional<std::string> file, svg;
  Color color{0, 0, 0, 1};
  bool enabled = true;

  bool isPointer() const { return type == Type::PointerDown || type == Type::PointerMove || type == Type::PointerUp; }
};

struct EventLog {
  uint32_t seed = 1;
  std::vector<InputEvent> events;
};

const char* eventTypeName(InputEvent::Type type);

// A key event's character: the code point of text that is exactly one UTF-8 character
// (nullopt otherwise), and back (GuiEvent::key holds the code point).
std::optional<uint32_t> singleCharacter(std::string_view text);
std::string utf8(uint32_t codePoint);

// Ranges of the fields: "steps" at most `maxSteps` (deco run's --max-steps), "t" from 0 to
// kMaxEventTime, "index" at most kMaxEventIndex, pressure 0…1, tilts -90…90, colour components
// 0…1, every number finite; nesting at most kMaxJsonDepth levels (host/json_input.h).
inline constexpr uint64_t kDefaultMaxEventSteps = 10000;
inline constexpr double kMaxEventTime = 1e15;
inline constexpr uint64_t kMaxEventIndex = 1'000'000;

// `name` is the file's name in error messages.
EventLog parseEvents(const std::string& json, const std::string& name, uint64_t maxSteps = kDefaultMaxEventSteps);
std::string formatEvents(const EventLog& log);
// Reads a file (EventFileError naming it when it cannot be read).
EventLog readEventFile(const std::filesystem::path& file, uint64_t maxSteps = kDefaultMaxEventSteps);

}  // namespace deco
