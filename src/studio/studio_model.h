// StudioModel: the model one studio session edits — an Engine and its ScriptRuntime, the last
// rendered Scene — with the shape of the host layer's Session (src/host/session.h, issue 5) that
// replaces it: load/reload keep the previous model when the new one fails, pointer input goes to
// the environments that take events, tick() steps while running or while a stroke is active.
//
// Not yet here (they come with Session): undo/redo, menus, shapes and symbols, the recording.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/log_level.h"
#include "deco/environment.h"
#include "engine/engine.h"
#include "render/scene.h"
#include "script/exposed_geometry.h"
#include "script/runtime.h"

namespace deco {

struct SessionOptions {
  uint32_t seed = 1;
  bool yDown = false;
  double stepTimeLimitSeconds = 2;
  size_t maxModules = 10'000'000;
  std::function<void(LogLevel, const std::string&)> log;
};

class StudioModel {
 public:
  explicit StudioModel(SessionOptions options);
  ~StudioModel();

  // Throws ScriptError / EngineError / InputError and keeps the previous model.
  void load(const std::filesystem::path& scriptal);
  void reload();
  const std::filesystem::path& scriptal() const { return path_; }
  bool loaded() const { return current_ != nullptr; }

  void pointer(const GuiEvent& event);
  void key(const GuiEvent& event);

  void play() { running_ = true; }
  void pause() { running_ = false; }
  bool running() const { return running_; }
  bool strokeActive() const { return stroke_; }
  // One step when running or during a stroke; false when nothing ran.
  bool tick();
  void step();
  void reset();

  const Scene& scene() const { return scene_; }
  uint64_t frameNumber() const { return frame_; }
  uint64_t stepCount() const;
  size_t moduleCount() const;
  bool yDown() const { return options_.yDown; }
  std::vector<ExposedGeometryEntry> exposed() const;

 private:
  struct Model;
  std::unique_ptr<Model> build(const std::filesystem::path& scriptal);
  void render();

  SessionOptions options_;
  std::filesystem::path path_;
  std::unique_ptr<Model> current_;
  Scene scene_;
  uint64_t frame_ = 0;
  bool running_ = false, stroke_ = false;
};

}  // namespace deco
