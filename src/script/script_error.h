// ScriptError: a failure inside a scriptal — a syntax error, an exception thrown by its code,
// Engine.error(), a bad return value — with the message already in `file:line:col: message`
// form followed by the scriptal's own stack frames.
#pragma once

#include <stdexcept>

namespace deco {

class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace deco

namespace deco {

// A file the scriptal or the user named could not be read (exit code 2 in the CLI).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace deco
