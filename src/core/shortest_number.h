// appendShortest: a double as the shortest decimal that reads back to the same double
// (std::to_chars), -0 written as 0 — for outputs that must round-trip exactly (the OBJ target,
// the mesh handed to MeshLoader's JS half).
#pragma once

#include <charconv>
#include <string>

namespace deco {

inline void appendShortest(std::string& out, double v) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v + 0.0);  // -0 + 0 is +0
  out.append(buffer, end);
}

}  // namespace deco
