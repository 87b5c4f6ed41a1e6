#include "env/builtin_environments.h"

#include <vector>

#include "env/biggest_circle_environment.h"

namespace deco {

std::span<const EnvironmentEntry> builtinEnvironments() {
  // One row per built-in: {kEnvironmentAbiVersion, "Name", &makeEnvironment<Class>}.
  static const std::vector<EnvironmentEntry> entries = {
      {kEnvironmentAbiVersion, "BiggestCircle", &makeEnvironment<BiggestCircleEnvironment>},
  };
  return entries;
}

}  // namespace deco
