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
// - Randomness comes from `context.random()` (or generators seeded from its draws and the
//   parameters): the same seed, parameters and paths give the same drawing (deterministic
//   output is a property every host relies on).
// - The drawing must be finite and balance its pushMatrix/popMatrix; images, instances and
//   loadIdentity are not for models (ModelAPI.run reports them as the model's error).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/shortest_number.h"
#include "core/variant.h"
#include "core/vector.h"
#include "render/render_api.h"

namespace deco {

inline constexpr int kModelAbiVersion = 1;

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the value of a parameter is, for messages: "a string", "a frame", …
inline std::string describeKind(const Variant& value) {
  static const char* const kinds[] = {"nothing",   "a number", "a boolean", "a string",   "a vector",
                                      "a frame",   "a module", "an object", "a geometry", "an array"};
  return kinds[value.value.index()];
}
// A number as a message shows it: 0.25, 200, 1e+300.
inline std::string shortest(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15) return std::to_string(static_cast<long long>(value));
  std::string text;
  appendShortest(text, value);
  return text;
}

// The panel's values by field name (see Conventions).
using ModelParameters = std::map<std::string, Variant>;

// Where and how a model runs.
struct ModelContext {
  // The user's selected paths (kpsSelectedPaths) flattened to polylines in scene coordinates,
  // one a subpath (a closed one ends at its first point), in drawing order; empty when none is
  // selected (a model then grows from the bottom centre of the area, or along its bottom edge).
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

// Reading `parameters` by the Conventions above. Each returns `fallback` when the parameter is
// missing and throws ModelError naming it (and the range) when it is of the wrong kind or out of
// range: "leavesSize: expected a number from 0 to 200, got 250".
//
// A number in [min, max] (a bool counts as 0/1).
inline double numberParameter(const ModelParameters& parameters, const std::string& name, double fallback, double min,
                              double max) {
  auto found = parameters.find(name);
  if (found == parameters.end() || found->second.isNull()) return fallback;
  auto range = [&] { return "expected a number from " + shortest(min) + " to " + shortest(max); };
  double value;
  if (const double* number = found->second.get<double>()) value = *number;
  else if (const bool* flag = found->second.get<bool>()) value = *flag ? 1 : 0;
  else throw ModelError(name + ": " + range() + ", got " + describeKind(found->second));
  if (!(value >= min && value <= max)) throw ModelError(name + ": " + range() + ", got " + shortest(value));
  return value;
}
// A whole number in [min, max].
inline int integerParameter(const ModelParameters& parameters, const std::string& name, int fallback, int min,
                            int max) {
  double value = numberParameter(parameters, name, fallback, min, max);
  if (value != std::floor(value))
    throw ModelError(name + ": expected a whole number from " + std::to_string(min) + " to " + std::to_string(max) +
                     ", got " + shortest(value));
  return static_cast<int>(value);
}
// A checkbox: true/false or 0/1.
inline bool flagParameter(const ModelParameters& parameters, const std::string& name, bool fallback) {
  auto found = parameters.find(name);
  if (found == parameters.end() || found->second.isNull()) return fallback;
  if (const bool* flag = found->second.get<bool>()) return *flag;
  const double* number = found->second.get<double>();
  if (number && (*number == 0 || *number == 1)) return *number == 1;
  throw ModelError(name + ": expected true, false, 0 or 1, got " +
                   (number ? shortest(*number) : describeKind(found->second)));
}
// A colour: a vector of 3 or 4 components in 0…1, or in 0…255 when a component is above 1.
inline Color colorParameter(const ModelParameters& parameters, const std::string& name, Color fallback) {
  auto found = parameters.find(name);
  if (found == parameters.end() || found->second.isNull()) return fallback;
  const VectorValue* vector = found->second.get<VectorValue>();
  if (!vector || vector->size < 3)
    throw ModelError(name + ": expected a colour (r, g, b in 0…1 or 0…255), got " + describeKind(found->second));
  Vector4 c = vector->v;
  double alpha = vector->size == 4 ? c.w : 1;
  for (double component : {c.x, c.y, c.z, alpha})
    if (!(component >= 0 && component <= 255))
      throw ModelError(name + ": expected a colour (r, g, b in 0…1 or 0…255), got the component " +
                       shortest(component));
  double unit = std::max({c.x, c.y, c.z}) > 1 ? 255 : 1;
  return {c.x / unit, c.y / unit, c.z / unit, alpha > 1 ? alpha / 255 : alpha};
}
// The first of `names` (a parameter and its aliases, as Photoshop's panels spell it) that is
// present, else the first: colorParameter(p, spelling(p, {"leavesColor", "leafColor"}), …).
inline std::string spelling(const ModelParameters& parameters, std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (parameters.count(name)) return name;
  return *names.begin();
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
