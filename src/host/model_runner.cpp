#include "host/model_runner.h"

#include <stdexcept>
#include <utility>

#include "core/at_scope_exit.h"
#include "core/constants.h"
#include "script/runtime.h"

namespace deco {

ModelRunner::ModelRunner(const ModelOptions& options, std::function<void(int command, double option)> command)
    : options_(options), engine_(EngineLimits{options.maxModules}) {
  engine_.prng().reseed(options.seed);
  RuntimeOptions ro;
  ro.log = options.log;
  ro.stepTimeLimitSeconds = options.stepTimeLimitSeconds;
  ro.maxResidentBytes = options.maxResidentBytes;
  ro.watchdog = options.watchdog;
  ro.command = [this, host = std::move(command)](int which, double option) {
    if (which == k::CommandNextFrame) nextFrame(option == k::EmptyFrame);
    if (host) host(which, option);
  };
  ro.files = options.files;
  ro.environmentFolders = options.environmentFolders;
  ro.stage = options.stage;
  ro.strict = options.strict;
  ro.rewriteCache = options.rewriteCache;
  runtime_ = std::make_unique<ScriptRuntime>(engine_, std::move(ro));
}

ModelRunner::~ModelRunner() = default;

void ModelRunner::load(const std::filesystem::path& scriptal, const Presets& presets) {
  scriptal_ = scriptal;
  runtime_->presetMenuValues(presets);
  runtime_->load(scriptal);
  if (runtime_->hasInitialObject()) engine_.setIncrementalRenderDefault(true);  // a Flash tool: the document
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
  CommandList shown;  // the last pass's drawing, until the next one no longer needs it
  for (; done < steps && (!untilIdle || !idle()); ++done) {
    std::swap(shown, scene.frame);
    pass(recorder, scene, true, shown, &shown);
    if (afterStep) afterStep(done + 1, scene);
  }
  if (untilIdle && !idle() && options_.log)
    options_.log(LogLevel::Warning, scriptal_.string() + ": still growing after " + std::to_string(length.maxSteps) +
                                        " steps; stopped" + length.stopHint);
  if (done == 0) {  // nothing was produced: still draw the initial state (the top level's calls)
    std::swap(shown, scene.frame);
    pass(recorder, scene, false, shown, &shown);
  }
  return done;
}

void ModelRunner::frame(Scene& scene, bool step, const CommandList& shown) {
  SceneRecorder recorder(scene);
  pass(recorder, scene, step, shown);
  scene.images = runtime_->imageLibrary();
}

void ModelRunner::pass(SceneRecorder& recorder, Scene& scene, bool step, const CommandList& shown,
                       CommandList* spare) {
  shown_ = &shown;
  AtScopeExit done{[this, &scene, spare] {
    if (spare) {  // the frame's memory populated ahead and not reached (in one of them)
      scene.frame.data.releaseUnreached();
      spare->data.releaseUnreached();
    }
    shown_ = nullptr;
    afterPass_.clear();
    engine_.setDrawingStarts({});
    engine_.setRecording(nullptr, nullptr);
  }};
  for (bool empty : std::exchange(beforePass_, {})) endFrame(shown, empty);  // sent between frames
  recorder.beginFrame();
  if (spare) {
    if (step) spare->data.populateAhead(growth_.whileProducing());  // the frame goes on in its memory
    engine_.setDrawingStarts([this, &recorder, &scene, spare](RenderAPI& target) {
      if (&target != &recorder) return;
      // Grown, when it must, while it still holds the last frame: the engine's watch has no
      // module's calls past its end to copy out, as it would once the new frame began in it.
      spare->data.populateAhead(growth_.forModules(engine_.moduleCount()));
      continueFrameIn(scene.frame, *spare);
    });
    engine_.setRecording(&recorder, &scene.frame);  // the modules' calls may stay in the frame
  }
  if (step) engine_.step(recorder);
  else engine_.renderPass(recorder);
  scene.sceneBBox = engine_.sceneBBox();
  if (spare) growth_ = {growth_.last, scene.frame.data.size(), engine_.moduleCount()};
  emptied_ = false;  // the pass drew the document
  for (bool empty : std::exchange(afterPass_, {})) endFrame(scene.frame, empty);
}

void ModelRunner::continueFrameIn(CommandList& frame, CommandList& spare) {
  spare.data.clear();
  spare.data.append(frame.data);  // what the top level and StartEachRender drew
  std::swap(frame.data, spare.data);
  spare = CommandList{};
  shown_ = nullptr;
}

void ModelRunner::nextFrame(bool empty) {
  if (engine_.drawingModules()) afterPass_.push_back(empty);
  else if (shown_) endFrame(*shown_, empty);  // in this step, before its render pass
  else beforePass_.push_back(empty);
}

void ModelRunner::endFrame(const CommandList& document, bool empty) {
  timeline_.push_back(emptied_ ? CommandList{} : document);
  if (!empty) return;
  emptied_ = true;
  engine_.clearDrawings();
}

void ModelRunner::visitTimelineFrame(Scene& scene, size_t index, const std::function<void(const Scene&)>& visit) {
  if (index >= timelineSize()) throw std::out_of_range("no timeline frame " + std::to_string(index));
  if (index + 1 == timelineSize() && !emptied_) return visit(scene);
  CommandList empty;
  CommandList& frame = index < timeline_.size() ? timeline_[index] : empty;
  std::swap(scene.frame, frame);
  AtScopeExit back{[&] { std::swap(scene.frame, frame); }};
  visit(scene);
}

void ModelRunner::truncateTimeline(size_t size) {
  if (size < timeline_.size()) timeline_.resize(size);
}

}  // namespace deco
