// Fuzz target: SVG text → importSvgText (svg++ over libxml2). SvgError is the documented refusal;
// anything else escaping (another exception, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "geometry/svg_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    deco::importSvgText(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.svg");
  } catch (const deco::SvgError&) {
  }
  return 0;
}
