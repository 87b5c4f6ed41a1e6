#include "env/builtin_environments.h"

#include <vector>

#include "env/collision_environment.h"

namespace deco {

std::span<const EnvironmentEntry> builtinEnvironments() {
  // One row per built-in: {kEnvironmentAbiVersion, "Name", &makeEnvironment<Class>}.
  static const std::vector<EnvironmentEntry> entries = {
      {kEnvironmentAbiVersion, "Collision", &makeEnvironment<CollisionEnvironment>},
  };
  return entries;
}

}  // namespace deco
