// ModelRunner: the one way a host runs a model (docs/architecture.md, "The one path a model
// takes"). It owns an Engine and its ScriptRuntime (its own JavaScriptCore context, kept out of
// this header), set up from one ModelOptions; loads a scriptal with presets (host/presets.h:
// the one preset rule); and steps it — into a Scene, either as a run (`deco run`, `deco fill`,
// the studio's fill: steps until idle, the one stop rule) or one frame at a time (Session, which
// sits on a ModelRunner and adds input, undo and the recording). `deco check` only loads.
//
// The Flash-style host, the same for `deco run`, `--events` and the studio:
// - The document (engine/engine.h): a scriptal that sets an initial object
//   (Engine.setInitialObject, the Flash tools' entry point) runs with kIncrementalRender on
//   unless it sets the parameter itself, so what its modules drew stays after they are removed.
// - Timeline frames: RenderAPI.command(kCommandNextFrame[, kEmptyFrame]) ends the current
//   timeline frame; the next one starts as a copy of it, or empty with kEmptyFrame (the
//   document is emptied: Engine::clearDrawings). Frames end between render passes: a command
//   sent while a render pass draws (a module's render, EndEachRender) ends the frame after that
//   pass, one sent anywhere else (the top level, StartEach, a produce, StartEachRender, an
//   interaction) ends it with the last pass drawn, before the next one. The timeline is the
//   finished frames, then the current one (the scene); a scriptal that sends no
//   kCommandNextFrame has none.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/file_policy.h"
#include "core/log_level.h"
#include "core/watchdog.h"
#include "engine/engine.h"
#include "host/presets.h"
#include "render/scene.h"
#include "render/view.h"

namespace deco {

class RewriteCache;
class ScriptRuntime;

// What every host chooses for the model it runs (RuntimeOptions and EngineLimits are made from it).
struct ModelOptions {
  uint32_t seed = 1;                 // the engine's random generator (Math.random)
  double stepTimeLimitSeconds = 2;   // runaway budget per step (the command line gives its --step-timeout)
  size_t maxModules = 10'000'000;    // EngineLimits::maxModules
  // RuntimeOptions::maxResidentBytes (0: no cap) and ::watchdog (not owned; none: no backstop).
  size_t maxResidentBytes = 0;
  Watchdog* watchdog = nullptr;
  std::function<void(LogLevel, const std::string&)> log;  // the scriptal's log, and the stop warning
  FilePolicy files;  // what the scriptal may read and write (RuntimeOptions::files)
  std::vector<std::filesystem::path> environmentFolders;  // --env-path (RuntimeOptions::environmentFolders)
  // RuntimeOptions::stage: deco run's output (--size, --margin); the studio keeps the default.
  OutputOptions stage;
  bool strict = false;  // --strict: a NaN coordinate ends the run (RuntimeOptions::strict)
  const RewriteCache* rewriteCache = nullptr;  // RuntimeOptions::rewriteCache (not owned)
};

// How long a run() steps: `steps` when given (deco run --steps), else the scriptal's
// kNumSimulationSteps, else until idle — no module asks to be called again — stopped after
// maxSteps with a warning (logged, ending with `stopHint`).
struct RunLength {
  std::optional<uint64_t> steps;
  uint64_t maxSteps = 10000;
  std::string stopHint;
};

class ModelRunner {
 public:
  // `command`: the scriptal's RenderAPI.command(which, option) (RuntimeOptions::command), after
  // the runner took kCommandNextFrame for the timeline; none ignores them.
  explicit ModelRunner(const ModelOptions& options, std::function<void(int command, double option)> command = {});
  ~ModelRunner();
  ModelRunner(const ModelRunner&) = delete;
  ModelRunner& operator=(const ModelRunner&) = delete;

  // Runs the scriptal's top level with `presets` (host/presets.h). Throws ScriptError,
  // EngineError, InputError (the file cannot be read) and MenuError (a value a menu does not take).
  void load(const std::filesystem::path& scriptal, const Presets& presets = {});
  const std::filesystem::path& scriptal() const { return scriptal_; }

  // Steps as `length` says into `scene`, one frame per step (the images the scriptal drew with
  // and the scene box set after each); a run of no step draws the initial state (a render
  // pass). Calls afterStep(n, scene) after step n. Returns the number of steps run.
  uint64_t run(Scene& scene, const RunLength& length,
               const std::function<void(uint64_t step, const Scene& scene)>& afterStep = {});
  // One frame into `scene`: a simulation step, or a render pass alone (`step` false); the scene
  // box and images are set as in run(). `shown` is the frame the host shows (the last one
  // drawn): a timeline frame that ends before this pass is a copy of it.
  void frame(Scene& scene, bool step, const CommandList& shown);
  // The timeline (see the top): the number of frames (0: the scriptal made none), and frame
  // `index` shown to `visit` as `scene` with that frame in place of its own (the last frame is
  // `scene`'s own, or empty when the last kCommandNextFrame asked for kEmptyFrame and nothing
  // was drawn since).
  size_t timelineSize() const { return timeline_.empty() ? 0 : timeline_.size() + 1; }
  void visitTimelineFrame(Scene& scene, size_t index, const std::function<void(const Scene&)>& visit);
  // Keeps the first `size` frames (undo of a step that made frames); the current one stays.
  void truncateTimeline(size_t size);
  // No module asks to be called again: stepping would change nothing.
  bool idle() const { return !engine_.active(); }

  Engine& engine() { return engine_; }
  const Engine& engine() const { return engine_; }
  ScriptRuntime& runtime() { return *runtime_; }
  const ModelOptions& options() const { return options_; }

 private:
  // kCommandNextFrame, kEmptyFrame or not.
  void nextFrame(bool empty);
  // Ends the current timeline frame with `document` (the last pass drawn).
  void endFrame(const CommandList& document, bool empty);
  // One pass into `recorder` (a step, or a render pass alone), with the timeline's cuts.
  // `spare`, when given, is `shown` and the runner's own: once the pass draws its modules
  // nothing needs it any more (a cut then ends the frame after the pass), and the frame goes
  // on in its memory (continueFrameIn).
  void pass(SceneRecorder& recorder, Scene& scene, bool step, const CommandList& shown, CommandList* spare = nullptr);
  // Moves what `frame` holds so far into `spare`'s buffer, makes that the frame's and frees the
  // rest of `spare`: one frame stays resident instead of two, and it is drawn into pages the
  // passes before touched already (the buffer the last frame grew to).
  void continueFrameIn(CommandList& frame, CommandList& spare);

  // The sizes of the last two frames run() drew and the modules after the last: what the next
  // frame's size is guessed from, so that its memory is made resident ahead of the recording
  // (CommandData::populateAhead) — during the produce pass, when a core is free, by the ratio
  // the frames grew the step before, then, once the modules to draw are known, as much as the
  // last frame recorded a module each. Either guess is at most twice the last frame (as the
  // array's own growth would double it): a frame that grew 100,000-fold once is not expected to
  // do it again. A model that stops growing asks for nothing more; what a guess populated too
  // much is given back after the pass (CommandData::releaseUnreached).
  struct FrameGrowth {
    size_t before = 0, last = 0, modules = 0;
    size_t atMostTwiceTheLast(double guess) const {
      return static_cast<size_t>(std::min(guess, 2 * static_cast<double>(last)));
    }
    size_t whileProducing() const {
      return before && last > before
                 ? atMostTwiceTheLast(static_cast<double>(last) / static_cast<double>(before) * static_cast<double>(last))
                 : last;
    }
    size_t forModules(size_t drawn) const {
      return modules ? atMostTwiceTheLast(static_cast<double>(last) / static_cast<double>(modules) *
                                          static_cast<double>(drawn))
                     : 0;
    }
  };

  ModelOptions options_;
  std::filesystem::path scriptal_;
  std::vector<CommandList> timeline_;  // the finished frames
  const CommandList* shown_ = nullptr;  // during a pass: what the host shows (the last pass)
  std::vector<bool> afterPass_;         // cuts sent while the pass draws: kEmptyFrame or not
  std::vector<bool> beforePass_;        // cuts sent outside a pass, for the next one
  bool emptied_ = false;  // the last cut asked for kEmptyFrame, and no pass has drawn since
  FrameGrowth growth_;
  Engine engine_;
  std::unique_ptr<ScriptRuntime> runtime_;  // destroyed before the engine
};

}  // namespace deco
