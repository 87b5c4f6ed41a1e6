// Finding models by name (ModelAPI.chooseModel("Name"), include/deco/model.h): first among the
// built-ins, then as the shared library `libdeco-model-<Name>.so` in the folders environments
// come from, under the same rules (env/environment_loader.h: --env-path, DECO_ENV_PATH, the
// install folder; never the scriptal's folder; a library others could replace is refused).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "deco/model.h"

namespace deco {

struct LoadedModel {
  std::shared_ptr<void> library;  // the dlopen handle (null for a built-in); outlives `model`
  std::unique_ptr<Model> model;
  std::string name;
  std::string origin;  // "built-in" or the library's path, for messages
};

// The library file name for a model name: libdeco-model-<Name>.so.
std::string modelLibraryName(const std::string& name);

// The model called `name`, or nullopt when no built-in has that name and no folder of
// `searchPath` holds its library (a name that is not letters, digits and _ names no model).
// Throws ModelError naming the model and the library when one is found but refused: others
// could replace it, it cannot be loaded, it has no DECO_MODEL_ENTRY, another ABI or name, or its
// factory fails.
std::optional<LoadedModel> loadModel(const std::string& name, std::span<const std::filesystem::path> searchPath,
                                     std::span<const ModelEntry> builtins);

}  // namespace deco
