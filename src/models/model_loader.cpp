#include "models/model_loader.h"

#include <dlfcn.h>

#include "env/environment_loader.h"

namespace deco {
namespace {

std::unique_ptr<Model> create(const ModelEntry& entry, const std::string& origin) {
  std::unique_ptr<Model> model;
  try {
    model = entry.create();
  } catch (const std::exception& e) {
    throw ModelError("model " + std::string(entry.name) + " (" + origin + "): creating it failed: " + e.what());
  }
  if (!model) throw ModelError("model " + std::string(entry.name) + " (" + origin + "): its factory returned no model");
  return model;
}

}  // namespace

std::string modelLibraryName(const std::string& name) { return "libdeco-model-" + name + ".so"; }

std::optional<LoadedModel> loadModel(const std::string& name, std::span<const std::filesystem::path> searchPath,
                                     std::span<const ModelEntry> builtins) {
  if (!isLibraryName(name)) return std::nullopt;
  for (const ModelEntry& entry : builtins)
    if (name == entry.name) return LoadedModel{nullptr, create(entry, "built-in"), name, "built-in"};

  std::string what = "model " + name, tried;
  std::optional<TrustedLibrary> found;
  try {
    found = openTrustedLibrary(what, modelLibraryName(name), searchPath, tried);
  } catch (const EnvironmentError& e) {
    throw ModelError(e.what());
  }
  if (!found) return std::nullopt;
  const std::string& origin = found->path;
  using EntryFunction = const ModelEntry* (*)();
  auto function = reinterpret_cast<EntryFunction>(dlsym(found->handle.get(), kModelEntrySymbol));
  if (!function)
    throw ModelError(what + ": " + origin + " has no " + kModelEntrySymbol + " function (define it with DECO_MODEL_ENTRY)");
  const ModelEntry* entry = function();
  if (!entry) throw ModelError(what + ": " + origin + " returned no entry");
  if (entry->abiVersion != kModelAbiVersion)
    throw ModelError(what + ": " + origin + " was built for model ABI " + std::to_string(entry->abiVersion) +
                     ", this deco has ABI " + std::to_string(kModelAbiVersion) + ": rebuild it against this deco's SDK");
  if (!entry->name || name != entry->name)
    throw ModelError(what + ": " + origin + " provides the model " + (entry->name ? entry->name : "(unnamed)") +
                     ", not " + name);
  if (!entry->create) throw ModelError(what + ": " + origin + " has no factory");
  auto model = create(*entry, origin);
  return LoadedModel{std::move(found->handle), std::move(model), name, origin};
}

}  // namespace deco
