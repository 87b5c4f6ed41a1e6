#include "env/builtin_environments.h"

#include <vector>

#include "env/brush_environment.h"
#include "env/collision_environment.h"
#include "env/biggest_circle_environment.h"
#include "env/point_grid_environment.h"
#include "env/stroke_environment.h"

namespace deco {

std::span<const EnvironmentEntry> builtinEnvironments() {
  // One row per built-in: {kEnvironmentAbiVersion, "Name", &makeEnvironment<Class>}.
  static const std::vector<EnvironmentEntry> entries = {
      {kEnvironmentAbiVersion, "Collision", &makeEnvironment<CollisionEnvironment>},
      {kEnvironmentAbiVersion, "BiggestCircle", &makeEnvironment<BiggestCircleEnvironment>},
      {kEnvironmentAbiVersion, "Brush", &makeEnvironment<BrushEnvironment>},
      {kEnvironmentAbiVersion, "Stroke", &makeEnvironment<StrokeEnvironment>},
      {kEnvironmentAbiVersion, "PointGrid", &makeEnvironment<PointGridEnvironment>},
  };
  return entries;
}

}  // namespace deco
