// The environments compiled into deco. They are created through the same EnvironmentEntry as
// a library's (include/deco/environment.h); the loader looks here before it searches for a
// library of the name.
#pragma once

#include <span>

#include "deco/environment.h"

namespace deco {

std::span<const EnvironmentEntry> builtinEnvironments();

}  // namespace deco
