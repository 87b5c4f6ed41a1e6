// The natives behind the scriptal's ModelAPI (src/script/js/model_api.js; include/deco/model.h,
// models/model_loader.h), installed on `__native` by installNatives:
// - chooseModel(name) → a handle of the model (an object owning it), or null when no model has
//   that name; a model library that is found but refused is an error naming it.
// - runModel(handle, modelName, paths, area, scale, isPreview, names, values) → what the model
//   drew, a Float64Array in the CommandList encoding (render/command_list.h) that model_api.js
//   replays into the RenderAPI the scriptal passed. `paths` is an array of Geometry calls
//   (Float64Arrays, __decoGeometryCalls), each piece of which (env/geometry_outline.h) becomes
//   one polyline of ModelContext::paths; `area` is [originX, originY, width, height]; `names`
//   and `values` are the parameters, values already normalised by model_api.js (colours as
//   vectors). Randomness is the engine's seeded generator. A ModelError is reported as
//   "ModelAPI.run (Name): <the model's message>".
#pragma once

#include <JavaScriptCore/JavaScript.h>

namespace deco {

void installModelNatives(JSContextRef ctx, JSObjectRef natives);

}  // namespace deco
