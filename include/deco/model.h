// The native-model SDK (Photoshop CC's ModelAPI): a model grows a whole structure in C++ from the
// values of a scriptal's panel and draws it through a RenderAPI. The scriptal picks one with
// `ModelAPI.chooseModel(name)` (false when no model has that name) and runs it with
// `ModelAPI.run(api, parameters, scale, isPreview)`; Photoshop's Tree and Flame scripts are
// nothing but a `decoMenu` panel and those two calls.
//
// A model is registered like an environment (include/deco/environment.h): built in, or a shared
// library from a trusted environment folder that exports one C function, DECO_MODEL_ENTRY (the
// macro at the end), returning its ModelEntry; the loader refuses an entry whose abiVersion
// differs from kModelAbiVersion.
//
// Conventions:
// - `parameters` are the panel's values by field name, as the scriptal passed them: numbers
//   (booleans and checkboxes as 0/1 or bool), strings, colours as VectorValue (r, g, b in 0…1
//   or 0…255: the model accepts both, a component above 1 meaning the 0…255 scale). A value that
//   is missing takes the model's documented default; a value of the wrong kind or outside its
//   range throws ModelError naming the parameter and its range.
// - Geometry goes to `api` in scene coordinates of the pattern-fill area (pixels, origin at
//   the area's top-left, y pointing down, as the document), through the RenderAPI's primitives,
//   colours and lineWidth only, so every target (SVG, PNG, the studio) draws it alike.
// - Randomness comes from `context.random()` only: the same seed, parameters and paths give
//   the same drawing (deterministic output is a property every host relies on).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/variant.h"
#include "core/vector.h"
#include "render/render_api.h"

namespace deco {

inline constexpr int kModelAbiVersion = 1;

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The panel's values by field name (see Conventions).
using ModelParameters = std::map<std::string, Variant>;

// Where and how a model runs.
struct ModelContext {
  // The user's selected paths (kpsSelectedPaths), each flattened to a polyline in scene
  // coordinates, in drawing order; empty when none is selected (a model then grows from the
  // bottom centre of the area, or along its bottom edge).
  std::vector<std::vector<Vector3>> paths;
  // The pattern-fill area (kpsOrigin, kpsSize): scene units, y down.
  Vector3 origin, size;
  // ModelAPI.run's `scale`: scene units per unit of the panel's sizes (1 at 100 %).
  double scale = 1;
  // A preview run (the panel is being dragged): draw faster and coarser, same layout.
  bool isPreview = false;
  // The run's seeded generator, in [0, 1).
  std::function<double()> random;
};

class Model {
 public:
  virtual ~Model() = default;
  // Grows the model from `parameters` and draws it into `api`. Throws ModelError on a bad
  // parameter (nothing drawn then).
  virtual void run(const ModelParameters& parameters, const ModelContext& context, RenderAPI& api) = 0;
};

// What a library (or a built-in) provides: its name, as chooseModel spells it, and a factory.
struct ModelEntry {
  int abiVersion;
  const char* name;
  std::unique_ptr<Model> (*create)();
};

template <class Class>
std::unique_ptr<Model> makeModel() {
  return std::make_unique<Class>();
}

// The name of the C function a model library exports (DECO_MODEL_ENTRY).
inline constexpr const char* kModelEntrySymbol = "deco_model_entry";

}  // namespace deco

// Defines the exported entry point of a model library:
//   DECO_MODEL_ENTRY(MyModel, "My")   // chosen by ModelAPI.chooseModel("My")
#define DECO_MODEL_ENTRY(Class, Name)                                                                  \
  extern "C" __attribute__((visibility("default"))) const deco::ModelEntry* deco_model_entry() {     \
    static const deco::ModelEntry entry{deco::kModelAbiVersion, Name, &deco::makeModel<Class>};        \
    return &entry;                                                                                     \
  }
