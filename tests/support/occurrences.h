// How often a text holds a piece of text (the paths, colours or ids of an SVG a test counts).
#pragma once

#include <cstddef>
#include <string>

namespace deco::test {

// The number of non-overlapping occurrences of `what` (not empty) in `text`.
inline size_t occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

}  // namespace deco::test
