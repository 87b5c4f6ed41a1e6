// ModuleId: the identity of a module as the engine assigns it, shared by the RenderAPI
// (beginModule), the environment SDK and the values that cross it (core/variant.h).
#pragma once

#include <cstdint>

namespace deco {

// Identity of a module as the engine assigns it: creation order, starting at 1; stable for a
// given scriptal, seed and input.
using ModuleId = uint64_t;

}  // namespace deco
