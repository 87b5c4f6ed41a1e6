// Base64 (RFC 4648, standard alphabet, '=' padding): PNG data: URIs in SVG output, binary files
// in the studio's JSON messages (exports, fills, images, dropped patterns).
#pragma once

#include <string>
#include <string_view>

namespace deco {

// Appends the base64 text of `bytes` to `out`.
void appendBase64(std::string& out, std::string_view bytes);
std::string base64(std::string_view bytes);

// The bytes of base64 text (padding optional); throws std::invalid_argument naming the first
// character (1-based) that is not base64, or a length no encoding has.
std::string base64Decode(std::string_view text);

}  // namespace deco
