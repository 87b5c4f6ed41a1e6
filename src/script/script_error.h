// ScriptError: a failure inside a scriptal — a syntax error, an exception thrown by its code,
// Engine.error(), a bad return value — with the message already in `file:line:col: message`
// form followed by the scriptal's own stack frames (what()), and the same position and frames
// as fields (ScriptPosition), for a host that points at them (the studio's log).
#pragma once

#include <exception>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace deco {

// One frame of a scriptal's stack: the function ("" for top-level code) and where in it.
struct ScriptFrame {
  std::string function;
  std::string file;
  int line = 0;
  int column = 0;  // 1-based; 0 when only the line is known
  bool operator==(const ScriptFrame&) const = default;
};

// Where a scriptal failed: the position its message names — file "" when it names none, column
// 0 when only the line is known (a runaway or memory stop: JavaScriptCore's stack has no columns
// then) — and the scriptal's own stack frames, innermost first, without the prelude's (a frame
// that deep recursion repeats is listed once).
struct ScriptPosition {
  std::string file;
  int line = 0;
  int column = 0;
  std::vector<ScriptFrame> stack;
};

class ScriptError : public std::runtime_error, public ScriptPosition {
 public:
  explicit ScriptError(const std::string& message, ScriptPosition where = {})
      : std::runtime_error(message), ScriptPosition(std::move(where)) {}
};

// The position a failure carries: a ScriptError's, or that of an EngineError raised by a
// scriptal's engine call (script/runtime.h, ScriptEngineError); null for any other exception.
inline const ScriptPosition* scriptPositionOf(const std::exception& e) { return dynamic_cast<const ScriptPosition*>(&e); }

// A file the scriptal or the user named could not be read (exit code 2 in the CLI).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace deco
