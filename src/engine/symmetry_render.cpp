#include "engine/symmetry_render.h"

#include <string>

#include "engine/engine_internal.h"

namespace deco {

void Engine::renderSymmetryMembers(SymmetryPass& pass) {
  CommandList discarded;
  Recorder nowhere(discarded);  // members draw into their saved calls only
  for (size_t i = 0; i < order_.size() && !stopPass_;) {
    Entry* e = order_[i];
    if (e->removed || !symmetryOf(*e) || !e->module->hasRender() || !wantsRenderCall(*e)) {
      ++i;
    } else if (ModuleBatcher* batcher = e->module->batcher()) {
      i = renderRun(i, *batcher, nowhere, true);
    } else {
      renderModule(*e, nowhere);
      ++i;
    }
    if (discarded.data.size() > (1u << 16)) {  // keep the recorder's state, drop the calls
      nowhere.state();
      discarded.clear();
      nowhere.retarget(discarded);
    }
  }
  for (Entry* e : order_)
    if (e->inDocument() && symmetryOf(*e)) pass.members[memberOf(*e)].push_back(e);
}

// The copies' matrices, and the box around the members' drawing (needed by tilings only, so
// it is measured only for them and for the symmetries inside them).
const std::vector<Frame>& Engine::symmetryMatrices(const Entry& s, SymmetryPass& pass) {
  SymmetryCopies& copies = pass.copies[s.id];
  if (copies.matrices) return *copies.matrices;
  const Symmetry& group = *groupOf(s);
  if (!group.isTiling()) return copies.matrices.emplace(group.matrices());
  if (!sceneBBox_)
    throw EngineError(group.typeName() + " (module " + std::to_string(s.id) +
                      ") clips its copies to the scene's window: call Engine.setSceneBBox first");
  Bounds2 window;
  window.add(sceneBBox_->min.xy());
  window.add(sceneBBox_->max.xy());
  Bounds2 motif = symmetryMotif(s, pass);
  try {
    return pass.copies[s.id].matrices.emplace(group.matrices(motif, window));
  } catch (const SymmetryError& e) {
    throw EngineError(std::string(e.what()) + " (module " + std::to_string(s.id) + ")");
  }
}

Bounds2 Engine::symmetryMotif(const Entry& s, SymmetryPass& pass) {
  if (const auto& known = pass.copies[s.id].motif) return *known;
  Bounds2 motif;
  auto add = [&motif](const Bounds2& b) {
    if (!b.empty()) motif.add(b.min), motif.add(b.max);
  };
  for (Entry* m : pass.members[s.id]) {
    keepSaved(*m);
    bool symmetry = groupOf(*m) != nullptr;
    if (m->hasSaved && m->shown && !symmetry) add(geometryBounds(savedCallsOf(*m), savedStringsOf(*m), savedMeshesOf(*m), images_.get()));
    if (!symmetry) continue;
    Bounds2 inner = symmetryMotif(*m, pass);
    if (inner.empty()) continue;
    for (const Frame& f : symmetryMatrices(*m, pass))
      for (Vector2 c : {inner.min, inner.max, Vector2{inner.min.x, inner.max.y}, Vector2{inner.max.x, inner.min.y}})
        motif.add(f.applyToPoint({c.x, c.y, 0}).xy());
  }
  return *(pass.copies[s.id].motif = motif);
}

void Engine::drawSymmetry(const Entry& s, SymmetryPass& pass, RenderAPI& api) {
  const std::vector<Entry*>& members = pass.members[s.id];
  if (members.empty()) return;
  const std::vector<Frame>& matrices = symmetryMatrices(s, pass);
  std::string id = "deco-symmetry-" + std::to_string(s.id);
  for (size_t k = 0; k < matrices.size(); ++k) {
    api.pushMatrix();
    api.multMatrix(matrices[k]);
    if (k > 0) {
      api.drawInstance(id);
    } else {
      api.beginInstance(id);
      for (Entry* m : members) {
        if (groupOf(*m)) drawSymmetry(*m, pass, api);
        else drawSaved(*m, api);
      }
      api.endInstance();
    }
    api.popMatrix();
  }
}

}  // namespace deco
