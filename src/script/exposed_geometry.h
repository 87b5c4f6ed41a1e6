// Exposed geometry (paper Section 8.2, docs/scriptal-api.md "Engine additions"): the host's side of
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

#include "render/command_list.h"
#include "render/render_api.h"

namespace deco {

class ScriptRuntime;

struct ExposedGeometryEntry {
  std::string label;
  bool isCallback = false;  // else a Geometry the host may replace
  bool optional = false;    // it has an enable callback (a checkbox beside it)
  bool symbol = false;      // a callback with a default Geometry: a tool's replaceable art
};

std::vector<ExposedGeometryEntry> exposedGeometry(ScriptRuntime& runtime);

void handExposedGeometry(ScriptRuntime& runtime, size_t index, const std::filesystem::path& file,
                         const std::string& option);
// The same with a shape already loaded (one shape of a file the user clicks into:
// host/shape_picker.h); null hands the callback null — the click hit no shape.
void handExposedShape(ScriptRuntime& runtime, size_t index, const CommandList* shape, const std::string& option);
// The user replaced symbol `index` (docs/scriptal-api.md "Global functions the engine calls by
// name"): a callback entry gets callbackName(newGeometry, changeType, newColor) — changeType 1 and
// the new shape, or 0 and null when `shape` is null (back to the default, recoloured with `color`,
// a Vector3); a Geometry entry gets the shape as its content (null: the content it had before the
// first replacement).
void replaceExposedSymbol(ScriptRuntime& runtime, size_t index, const CommandList* shape, Color color,
                          const std::string& option);
// The checkbox beside an optional symbol: its enable callback, enableCallbackName(enabled); an
// entry without one is a ScriptError naming `option`.
void enableExposedSymbol(ScriptRuntime& runtime, size_t index, bool enabled, const std::string& option);

}  // namespace deco
