#include "env/builtin_environments.h"

#include <vector>

namespace deco {

std::span<const EnvironmentEntry> builtinEnvironments() {
  // One row per built-in: {kEnvironmentAbiVersion, "Name", &makeEnvironment<Class>}.
  static const std::vector<EnvironmentEntry> entries = {
  };
  return entries;
}

}  // namespace deco
