// A scriptal failure as the runtime reports it: the text a ScriptError shows and its position
// (script/script_error.h), read from what errors.js's __decoFormatError describes of a JS
// exception: {text, file, line, column, stack: [{function, file, line, column}]}.
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <cstddef>
#include <string>

#include "script/script_error.h"

namespace deco {

struct ScriptFailure {
  std::string text;
  ScriptPosition where;
};

// The failure `description` (__decoFormatError's result) describes; its text cut to maxTextBytes
// (js::toStringCapped), file and function names to 1 KiB each.
ScriptFailure describedFailure(JSContextRef ctx, JSValueRef description, size_t maxTextBytes);

}  // namespace deco
