#include "studio/studio_model.h"

#include "engine/constants.h"

namespace deco {

struct StudioModel::Model {
  Engine engine;
  ScriptRuntime runtime;
  Model(const SessionOptions& o, RuntimeOptions r) : engine(EngineLimits{o.maxModules}), runtime(engine, std::move(r)) {
    engine.prng().reseed(o.seed);
  }
};

StudioModel::StudioModel(SessionOptions options) : options_(std::move(options)) {}
StudioModel::~StudioModel() = default;

std::unique_ptr<StudioModel::Model> StudioModel::build(const std::filesystem::path& scriptal) {
  RuntimeOptions r;
  r.log = options_.log;
  r.stepTimeLimitSeconds = options_.stepTimeLimitSeconds;
  auto model = std::make_unique<Model>(options_, r);
  model->runtime.load(scriptal);
  return model;
}

void StudioModel::load(const std::filesystem::path& scriptal) {
  auto model = build(scriptal);  // throws, leaving the current model alone
  current_ = std::move(model);
  path_ = scriptal;
  stroke_ = false;
  running_ = current_->engine.getParameter(k::RunSimulation) != 0;
  render();
}

void StudioModel::reload() { load(path_); }

void StudioModel::reset() {
  if (loaded()) load(path_);
}

void StudioModel::pointer(const GuiEvent& event) {
  if (!loaded()) return;
  if (event.type == GuiEvent::Type::PointerDown) stroke_ = true;
  current_->engine.sendEvent(event);
  if (event.type == GuiEvent::Type::PointerUp) {
    stroke_ = false;
    step();  // the stroke's end is seen by the model
  }
}

void StudioModel::key(const GuiEvent& event) {
  if (loaded()) current_->engine.sendEvent(event);
}

bool StudioModel::tick() {
  if (!loaded() || !(running_ || stroke_)) return false;
  step();
  return true;
}

void StudioModel::step() {
  if (!loaded()) return;
  Scene next;
  next.instances = scene_.instances;
  SceneRecorder recorder(next);
  recorder.beginFrame();
  try {
    current_->engine.step(recorder);
  } catch (...) {
    running_ = false;  // a failing step stops the run; the last good frame stays
    stroke_ = false;
    throw;
  }
  next.sceneBBox = current_->engine.sceneBBox();
  scene_ = std::move(next);
  ++frame_;
}

void StudioModel::render() {
  Scene next;
  SceneRecorder recorder(next);
  recorder.beginFrame();
  current_->engine.renderPass(recorder);
  next.sceneBBox = current_->engine.sceneBBox();
  scene_ = std::move(next);
  ++frame_;
}

uint64_t StudioModel::stepCount() const { return loaded() ? current_->engine.stepCount() : 0; }
size_t StudioModel::moduleCount() const { return loaded() ? current_->engine.moduleCount() : 0; }

std::vector<ExposedGeometryEntry> StudioModel::exposed() const {
  return loaded() ? exposedGeometry(current_->runtime) : std::vector<ExposedGeometryEntry>{};
}

}  // namespace deco
