// The render pass's part for symmetries (paper Section 5.2; engine.h says how a symmetry is
// drawn): the members render into their saved calls first, then each outermost symmetry draws
// them once per copy as one instance. Internal to the engine (engine.cpp, symmetry_render.cpp).
#pragma once

#include <optional>
#include <unordered_map>
#include <vector>

#include "engine/engine.h"
#include "render/bounds.h"

namespace deco {

// What a render pass knows of its symmetries: their members in list order, and the copies of
// each, worked out once.
struct Engine::SymmetryCopies {
  std::optional<std::vector<Frame>> matrices;
  std::optional<Bounds2> motif;  // around the members' drawing, in the symmetry's parent's coordinates
};
struct Engine::SymmetryPass {
  std::unordered_map<ModuleId, std::vector<Entry*>> members;
  std::unordered_map<ModuleId, SymmetryCopies> copies;
};

}  // namespace deco
