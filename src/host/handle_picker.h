// Handle picking: which interactive handle of a rendered frame lies under the pointer. A handle
// is geometry a module drew under setParameter(kDecoHandleFlag, 1) (docs/scriptal-api.md "RenderAPI
// additions"); geometry under kDecoInactiveHandle 1 is shown as a handle but cannot be picked.
// The flags and kGeometryID are the display list's (render/display_list.h): they hold from where
// they are set to the end of the module's drawing (each module starts with both unset).
//
// The one pick rule, tested on the geometry as the outputs draw it (in scene units, after the
// transforms, in the display list's draw order): a point hits a closed shape (circle, polygon,
// closed path) inside it (even-odd) or within `radius` of its outline, an open one (line, point,
// arc, Bézier between its mint and maxt) within `radius` of it. The last handle drawn that is hit
// wins (it is on top). Instances are drawn in place and picked like the rest.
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
