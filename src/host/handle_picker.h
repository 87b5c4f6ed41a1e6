// Handle picking: which interactive handle of a rendered frame lies under the pointer. A handle
// is geometry a module drew under setParameter(kDecoHandleFlag, 1) (docs/scriptal-api.md "RenderAPI
// additions"); geometry under kDecoInactiveHandle 1 is shown as a handle but cannot be picked.
// The flags and kGeometryID hold from where they are set to the end of the module's drawing
// (each module starts with both unset).
//
// A point hits a circle or polygon handle inside it or within `radius` of its outline, a line,
// Bézier or point handle within `radius` of it (all in scene units, after the transforms). The
// last handle drawn that is hit wins (it is on top). Instances are not looked into.
#pragma once

#include <optional>

#include "core/vector.h"
#include "render/scene.h"

namespace deco {

struct PickedHandle {
  ModuleId module = 0;  // the module that drew it (0: top-level code)
  int geometryId = 0;   // the kGeometryID it was drawn under, 0 if none
  // What the Brush reports as `handle`: the kGeometryID, else the module id.
  double id() const { return geometryId != 0 ? geometryId : static_cast<double>(module); }
};

std::optional<PickedHandle> pickHandle(const Scene& scene, Vector2 point, double radius);

}  // namespace deco
