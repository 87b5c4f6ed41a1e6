#include "host/json_input.h"

namespace deco {

using nlohmann::json;

namespace {

// The parser's message quotes the bytes it read, which need not be UTF-8 (a reply holding them
// could not be serialised as JSON) nor printable: each byte outside printable ASCII as \xNN.
std::string printable(std::string_view text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      static const char hex[] = "0123456789abcdef";
      out += {'\\', 'x', hex[c >> 4], hex[c & 0xF]};
    }
  }
  return out;
}

}  // namespace

json parseJsonInput(std::string_view text) {
  // The callback sees each array and object open with the number of those around it.
  auto limitDepth = [](int depth, json::parse_event_t event, json&) {
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth)
      throw JsonInputError("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return json::parse(text, limitDepth);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e400
    throw JsonInputError("not valid JSON: " + excerpt(printable(e.what()), 200));
  }
}

std::string excerpt(std::string_view text, size_t limit) {
  if (text.size() <= limit) return std::string(text);
  size_t end = limit;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;  // not inside a character
  return std::string(text.substr(0, end)) + "…";
}

std::string excerptJson(const json& value) { return excerpt(value.dump()); }

}  // namespace deco
