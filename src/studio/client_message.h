// Client messages of the studio's WebSocket (docs/studio-protocol.md, "Client → server"): JSON
// text parsed and validated into one typed value per message type. Anything malformed — not
// JSON, nested deeper than 64 levels, over the size limit, an unknown type, a missing or wrongly
// typed field, a value out of range — throws MessageError naming the field, for the `error` reply.
#pragma once

#include <array>
#include <cstddef>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/gui_event.h"
#include "core/variant.h"
#include "render/render_api.h"

namespace deco {

inline constexpr size_t kMaxClientMessageBytes = 1 << 20;
inline constexpr int kMaxFillSide = 8192;  // a `fill` area's width and height
inline constexpr int kMaxExportSide = 8192;  // an `export`'s width and height

// A client message refused: `message` is the reply's text, and what() too (up to a NUL in it,
// since what() is a C string: a refused name may hold one).
struct MessageError : std::exception {
  MessageError(std::string message, std::string field, std::string request)
      : message(std::move(message)), field(std::move(field)), request(std::move(request)) {}
  const char* what() const noexcept override { return message.c_str(); }
  std::string message;
  std::string field;    // empty: the text as a whole
  std::string request;  // the message type, when known
};

namespace msg {
struct OpenLibrary { std::string path; size_t root; };
struct OpenSource { std::string source, name; };
struct Pointer { GuiEvent event; double t = 0; };  // PointerDown/Move/Up, scene units
struct Key { GuiEvent event; std::string key; };
struct Click { double x, y; };
struct Shapes { std::string svg; };
struct Symbol { size_t index; std::optional<std::string> svg; Color color; };
struct EnableSymbol { size_t index; bool enabled; };
// continues: the value continues the change of the same item before it (a slider drag).
struct Menu { std::string owner, name; Variant value; bool continues = false; };
enum class ControlKind { Play, Pause, Step, Reset, Undo, Redo };
struct Control { ControlKind kind; };
// svg, png, pdf, glb or obj; webm, mp4 or gif (an animation); width and height in pixels (PDF:
// points), 0 derived as deco run's --size (the pictures and animations).
struct Export { std::string format; int width = 0, height = 0; };
struct Recording {};
// The timeline frame the page shows (kCommandNextFrame's frames), nullopt: the live scene.
struct Timeline { std::optional<size_t> index; };
// The pattern-fill mode: `pattern` a path in `root`, or a "data:image/png;base64," URL.
struct Fill {
  std::string path;
  size_t root;
  std::string pattern;
  int width, height;
  std::vector<Menu> values;
  uint32_t seed;
};
}  // namespace msg

using ClientMessage = std::variant<msg::OpenLibrary, msg::OpenSource, msg::Pointer, msg::Key, msg::Click, msg::Shapes,
                                   msg::Symbol, msg::EnableSymbol, msg::Menu, msg::Control, msg::Export,
                                   msg::Recording, msg::Fill, msg::Timeline>;

ClientMessage parseClientMessage(std::string_view text);

// The `error` reply for a MessageError.
nlohmann::json errorReply(const MessageError& error);

}  // namespace deco
