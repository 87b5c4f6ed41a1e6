#include "host/model_runner.h"

#include "core/constants.h"
#include "script/runtime.h"

namespace deco {

ModelRunner::ModelRunner(const ModelOptions& options, std::function<void(int command)> command)
    : options_(options), engine_(EngineLimits{options.maxModules}) {
  engine_.prng().reseed(options.seed);
  RuntimeOptions ro;
  ro.log = options.log;
  ro.stepTimeLimitSeconds = options.stepTimeLimitSeconds;
  ro.maxResidentBytes = options.maxResidentBytes;
  ro.watchdog = options.watchdog;
  ro.command = std::move(command);
  ro.files = options.files;
  ro.environmentFolders = options.environmentFolders;
  ro.stage = options.stage;
  ro.strict = options.strict;
  runtime_ = std::make_unique<ScriptRuntime>(engine_, std::move(ro));
}

ModelRunner::~ModelRunner() = default;

void ModelRunner::load(const std::filesystem::path& scriptal, const Presets& presets) {
  scriptal_ = scriptal;
  runtime_->presetMenuValues(presets);
  runtime_->load(scriptal);
  applyUnusedPresets(*runtime_);
}

uint64_t ModelRunner::run(Scene& scene, const RunLength& length,
                          const std::function<void(uint64_t step, const Scene& scene)>& afterStep) {
  scene.images = runtime_->imageLibrary();  // what Image.render drew names its ids there
  SceneRecorder recorder(scene);
  uint64_t steps = length.steps ? *length.steps : static_cast<uint64_t>(engine_.getParameter(k::NumSimulationSteps));
  bool untilIdle = !length.steps && steps == 0;
  if (untilIdle) steps = length.maxSteps;
  uint64_t done = 0;
  for (; done < steps && (!untilIdle || !idle()); ++done) {
    recorder.beginFrame();
    engine_.step(recorder);
    scene.sceneBBox = engine_.sceneBBox();
    if (afterStep) afterStep(done + 1, scene);
  }
  if (untilIdle && !idle() && options_.log)
    options_.log(LogLevel::Warning, scriptal_.string() + ": still growing after " + std::to_string(length.maxSteps) +
                                        " steps; stopped" + length.stopHint);
  if (done == 0) {  // nothing was produced: still draw the initial state (the top level's calls)
    recorder.beginFrame();
    engine_.renderPass(recorder);
  }
  scene.sceneBBox = engine_.sceneBBox();
  return done;
}

void ModelRunner::frame(Scene& scene, bool step) {
  SceneRecorder recorder(scene);
  recorder.beginFrame();
  if (step) engine_.step(recorder);
  else engine_.renderPass(recorder);
  scene.sceneBBox = engine_.sceneBBox();
  scene.images = runtime_->imageLibrary();
}

}  // namespace deco
