#include "render/in_place_instances.h"

namespace deco {

void InPlaceInstances::draw(const std::string& id, RenderState& state, RenderAPI& collector) {
  auto definition = instances_.find(id);
  if (definition == instances_.end() || drawing_.count(id)) return;
  RenderState saved = state;
  RenderState inner;
  inner.multMatrix(state.ctm());
  state = inner;
  drawing_.insert(id);
  try {
    replay(definition->second, collector);
  } catch (...) {
    drawing_.erase(id);
    state = saved;
    throw;
  }
  drawing_.erase(id);
  state = saved;
}

}  // namespace deco
