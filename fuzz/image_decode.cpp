// Fuzz target: file bytes → Image::decode (PNG, 8 or 16 bits, and TGA over stb_image).
// std::runtime_error naming the file is the documented refusal; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "image/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    deco::Image::decode(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.png");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
