// Pattern fill (paper Section 9.3, docs/scriptal-api.md "Photoshop pattern-fill mode"): running a
// scriptal the way Photoshop's Fill ▸ Scripted Patterns does. The scriptal's top-level code draws
// through the global RenderAPI (modules may draw too); RenderAPI.getParameter answers the fill's
// parameters (src/script/js/pattern_fill.js documents each); the scene is the fill area in
// pixels, y DOWN, origin at its top-left corner (0…kpsSize). A host runs it with
// recordPatternFill (host/pattern_fill_run.h), which a pattern canvas turns into pixels (deco
// fill, apps/deco/fill_command.cpp; the studio's fill).
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "image/image.h"
#include "render/render_api.h"

namespace deco {

class ScriptRuntime;

struct PatternFillArea {
  int width = 0, height = 0;          // kpsSize, in pixels
  double originX = 0, originY = 0;    // kpsOrigin: the area's top-left corner in the document
  Color foreground{0, 0, 0, 1};       // kpsForegroundColor
  std::vector<std::filesystem::path> selectedPaths;  // kpsSelectedPaths: SVG or OBJ files
};

// Puts `runtime` in pattern-fill mode; call it before the scriptal loads. `pattern` joins the
// runtime's image library and is what kpsPattern answers. Throws ScriptError (a selected path
// that cannot be loaded, named).
void enterPatternFill(ScriptRuntime& runtime, const PatternFillArea& area, std::shared_ptr<const Image> pattern);

}  // namespace deco
