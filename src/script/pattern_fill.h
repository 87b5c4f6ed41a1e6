// Pattern fill (paper Section 9.3, docs/scriptal-api.md "Photoshop pattern-fill mode"): running a
// scriptal the way Photoshop's Fill ▸ Scripted Patterns does. The scriptal's top-level code draws
// through the global RenderAPI (modules may draw too); RenderAPI.getParameter answers the fill's
// parameters (src/script/js/pattern_fill.js documents each); the scene is the fill area in
// pixels, y DOWN, origin at its top-left corner (0…kpsSize). The result is a recorded Scene that
// a pattern canvas turns into pixels (deco fill, apps/deco/fill_command.cpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/file_policy.h"
#include "core/log_level.h"
#include "core/watchdog.h"
#include "engine/menu.h"
#include "image/image.h"
#include "render/render_api.h"
#include "render/scene.h"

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

struct PatternFillRun {
  std::filesystem::path scriptal;
  PatternFillArea area;
  std::shared_ptr<const Image> pattern;
  // --set NAME=VALUE in order: menu values preset before load (ScriptRuntime::presetMenuValues),
  // the ones no menu declares assigned as globals after it.
  std::vector<std::pair<std::string, std::string>> sets;
  uint32_t seed = 1;
  uint64_t maxSteps = 10000;     // modules that keep growing are stopped here, with a warning
  size_t maxModules = 10'000'000;
  double stepTimeoutSeconds = 20;
  size_t maxResidentBytes = 0;  // RuntimeOptions::maxResidentBytes, ::watchdog
  Watchdog* watchdog = nullptr;
  std::function<void(LogLevel, const std::string&)> log;
  FilePolicy files;  // RuntimeOptions::files and environmentFolders
  std::vector<std::filesystem::path> environmentFolders;
};

struct PatternFillResult {
  // The final frame: the top-level calls then the modules' calls, in the y-down scene of the
  // area, with the run's images (Scene::images) and no scene box; render/pattern_canvas.h's
  // renderPatternFill turns it into pixels.
  Scene scene;
  // The scriptal's menus with the values the run used (ScriptRuntime::menus): what a host with a
  // dialog (the studio's fill mode) shows; a change is shown by running again with the values
  // in `sets`.
  std::vector<MenuPanel> menus;
};

// Runs the scriptal in pattern-fill mode — its top level, then simulation steps while a module
// asks to be called again (or the kNumSimulationSteps it sets). Throws as ScriptRuntime::load
// does, and MenuError for a --set value a menu item does not take.
PatternFillResult recordPatternFill(const PatternFillRun& run);

}  // namespace deco
