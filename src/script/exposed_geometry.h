// Exposed geometry (paper Section 8.2, API-NOTES "Engine additions"): the host's side of
// Engine.exposeGeometry. The model — the list of exposed entries, each a Geometry or a callback
// — lives in the prelude (src/script/js/geometry.js); these functions are how a host (deco run
// --boundary, the studio) reads it and hands the scriptal a shape.
//
// Protocol: handing a shape to entry i loads the file as a Geometry (env/geometry_file.h) and,
// when the entry is a callback (a function or the name of a global function), calls it with
// that Geometry — for entry 0, by convention the obstacle, this is "the shape the user clicked
// into", the fill boundary; when the entry is a Geometry, that Geometry's content is replaced
// by the shape. A scriptal that exposes no geometry, or fewer than i + 1, gets a ScriptError
// naming `option`; a file that cannot be loaded, one naming the file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "script/runtime.h"

namespace deco {

struct ExposedGeometryEntry {
  std::string label;
  bool isCallback = false;  // else a Geometry the host may replace
  bool optional = false;    // it has an enable callback (a checkbox beside it)
};

std::vector<ExposedGeometryEntry> exposedGeometry(ScriptRuntime& runtime);

void handExposedGeometry(ScriptRuntime& runtime, size_t index, const std::filesystem::path& file,
                         const std::string& option);

}  // namespace deco
