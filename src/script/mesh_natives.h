// The native behind RenderAPI.genCylinder (src/script/js/generalized_cylinder.js), installed on
// `__native` by installNatives: genCylinder(description) reads both control points from the
// Float64Array the prelude wrote (per point its frame's 12 numbers, then 1 and its contour or 0;
// then P1's profiles: count, per profile its distance and its curve; a curve is its total (0: the
// default), its primitive count, per primitive the kind, its own count (0: none) and the
// operands), tessellates them (geometry/generalized_cylinder.h) and records the Mesh after the
// calls already in the command buffer, to the same sink. Errors name RenderAPI.genCylinder.
#pragma once

#include <JavaScriptCore/JavaScript.h>

namespace deco {

void installMeshNatives(JSContextRef ctx, JSObjectRef natives);

}  // namespace deco
