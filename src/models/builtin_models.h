// The models compiled into deco (Photoshop CC's Tree and Flame). They are created through the
// same ModelEntry as a library's (include/deco/model.h); the loader (models/model_loader.h)
// looks here before it searches for a library of the name.
#pragma once

#include <span>

#include "deco/model.h"

namespace deco {

std::span<const ModelEntry> builtinModels();

}  // namespace deco
