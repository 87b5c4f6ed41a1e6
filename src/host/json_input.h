// JSON that comes from outside (events files, the studio's client messages): parsed with a limit
// on nesting, so that a value nested 100 000 deep is an error rather than a crash in code that
// walks it recursively, and quoted in error messages in a few dozen characters at most.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace deco {

// Deeper than any value the formats hold (an events file needs 4 levels, a client message 3).
inline constexpr int kMaxJsonDepth = 64;

// Text that is not JSON (a number out of double's range, 1e400, counts as not JSON: every number
// read is finite), or nested deeper than kMaxJsonDepth arrays and objects; what() is
// "not valid JSON: " and the parser's message (with the line and column, cut to 200 bytes), or
// "nested deeper than 64 levels".
struct JsonInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

nlohmann::json parseJsonInput(std::string_view text);

// `text` cut to at most `limit` bytes (on a UTF-8 character boundary) followed by "…" when cut.
std::string excerpt(std::string_view text, size_t limit = 80);
// A value as JSON text for a message: excerpt(value.dump()).
std::string excerptJson(const nlohmann::json& value);

}  // namespace deco
