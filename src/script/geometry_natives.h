// The natives behind the Geometry object (src/script/js/geometry.js), installed on `__native`
// by installNatives:
// - loadGeometry(name): the file (resolved against the scriptal, ScriptRuntime::resolve) as
//   recorded calls, a Float64Array in the CommandList encoding (env/geometry_file.h);
// - geometryOutline(calls[, tolerance]): the calls (a Float64Array) flattened
//   (env/geometry_outline.h; without a tolerance, measuringTolerance), as a Float64Array
//   [piece count, then per piece: closed (0 or 1), kGeometryID, exact circle (0 or 1), its
//   centre x, y and radius (0 unless a circle), point count n, n × (x, y)].
#pragma once

#include <JavaScriptCore/JavaScript.h>

#include <span>
#include <vector>

namespace deco {

void installGeometryNatives(JSContextRef ctx, JSObjectRef natives);

// For other natives given a Geometry's calls (the Float64Array of __decoGeometryCalls, see
// env/geometry_outline.h): the array's doubles, valid while the array lives (the native's
// call). Throws std::invalid_argument naming `what` for anything that is not a Float64Array.
std::span<const double> geometryCallsArgument(JSContextRef ctx, JSValueRef value, const char* what);

// The inverse, for natives that answer recorded calls: a new Float64Array holding `values`.
JSValueRef float64Array(JSContextRef ctx, std::span<const double> values);

}  // namespace deco
