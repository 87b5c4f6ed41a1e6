// A pattern-fill run (script/pattern_fill.h; `deco fill` and the studio's fill): a ModelRunner
// in pattern-fill mode loads the scriptal with its presets and runs it until idle; the result
// is the recorded Scene that render/pattern_canvas.h's renderPatternFill turns into pixels.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "engine/menu.h"
#include "host/model_runner.h"
#include "host/presets.h"
#include "image/image.h"
#include "render/scene.h"
#include "script/pattern_fill.h"

namespace deco {

struct PatternFillRun {
  ModelOptions model;  // the seed, the step budget, the limits, the log, the file policy
  std::filesystem::path scriptal;
  PatternFillArea area;
  std::shared_ptr<const Image> pattern;
  Presets sets;              // --set NAME=VALUE (or OWNER.NAME=VALUE) in order: host/presets.h
  uint64_t maxSteps = 10000;  // modules that keep growing are stopped here, with a warning
};

struct PatternFillResult {
  // The final frame: the top-level calls then the modules' calls, in the y-down scene of the
  // area, with the run's images (Scene::images); renderPatternFill turns it into pixels (it
  // does not use the scene box).
  Scene scene;
  // The scriptal's menus with the values the run used (ScriptRuntime::menus): what a host with a
  // dialog (the studio's fill mode) shows; a change is shown by running again with the values
  // in `sets`.
  std::vector<MenuPanel> menus;
};

// Runs the scriptal in pattern-fill mode — its top level, then simulation steps while a module
// asks to be called again (or the kNumSimulationSteps it sets): ModelRunner::run. Throws as
// ModelRunner::load does.
PatternFillResult recordPatternFill(const PatternFillRun& run);

}  // namespace deco
