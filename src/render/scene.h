// Scene: one recorded frame of the model — the render calls of every module in list order,
// grouped by BeginModule/EndModule — plus the library of instances (paper Section 7.2) that
// frames refer to with DrawInstance. Output targets (SVG, PNG, PDF) are written from a Scene.
// SceneRecorder is the RenderAPI that builds it: it moves each instance definition out of the
// frame into the library, leaving a DrawInstance in its place; a definition begun inside
// another becomes its own library entry, drawn from the outer one. A definition starts with the
// style current at beginInstance; drawing an instance must not change the caller's style.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/command_list.h"
#include "render/image_library.h"

namespace deco {

struct SceneBBox {
  Vector3 min, max;
};

struct Scene {
  CommandList frame;
  std::map<std::string, CommandList> instances;
  std::optional<SceneBBox> sceneBBox;  // Engine.setSceneBBox, if the scriptal gave one
  std::shared_ptr<ImageLibrary> images;  // the images Op::Image names; null if none are drawn
};

class SceneRecorder : public Recorder {
 public:
  explicit SceneRecorder(Scene& scene) : Recorder(scene.frame), scene_(&scene) {}

  // Starts a new frame; the instance library is kept.
  void beginFrame();
  bool instanceExists(const std::string& id) const { return scene_->instances.count(id) > 0; }

  void beginInstance(const std::string& id) override;
  void endInstance() override;
  // Takes recorded calls as they are (also into a definition being made), unless they define
  // an instance or end the one being defined (then they are replayed, so that the definition
  // moves into the library).
  bool appendCalls(std::span<const double> calls, std::span<const std::string> table,
                   std::span<const MeshRef> meshes) override;

 private:
  Scene* scene_;
  struct Definition {
    std::string id;
    RenderState saved;  // state at beginInstance, restored at endInstance
  };
  std::vector<Definition> defining_;  // instances being defined, innermost last
};

}  // namespace deco
