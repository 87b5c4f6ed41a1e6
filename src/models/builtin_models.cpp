#include "models/builtin_models.h"

#include <vector>

#include "models/flame_model.h"
#include "models/tree_model.h"

namespace deco {

std::span<const ModelEntry> builtinModels() {
  // One row per built-in: {kModelAbiVersion, "Name", &makeModel<Class>}.
  static const std::vector<ModelEntry> entries = {
      {kModelAbiVersion, "Tree", &makeModel<TreeModel>},
      {kModelAbiVersion, "Flame", &makeModel<FlameModel>},
  };
  return entries;
}

}  // namespace deco
