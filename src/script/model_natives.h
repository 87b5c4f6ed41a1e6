// The natives behind the scriptal's ModelAPI (src/script/js/model_api.js; include/deco/model.h,
// models/model_loader.h), installed on `__native` by installNatives:
// - chooseModel(name) → a handle of the model (an object owning it), or null when no model has
//   that name; a model library that is found but refused is an error naming it.
// - runModel(handle, paths, area, scale, isPreview, names, values) → what the model drew, an
//   array of Float64Arrays of whole commands in the CommandList encoding (render/command_list.h),
//   8192 numbers at most each, that model_api.js hands to the RenderAPI the scriptal passed. The
//   drawing is finite and balanced in pushMatrix/popMatrix (what the model left pushed is
//   popped); a model that draws anything else (an image, an instance, loadIdentity, NaN) fails
//   with a ModelError naming the call. `paths` is an array of Geometry calls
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
