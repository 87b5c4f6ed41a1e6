// InPlaceInstances: drawInstance for the geometry collectors built on StateTrackingAPI (the OBJ
// target, render/scene3d.h) as the 2D targets draw it: the definition is replayed through the
// collector from the caller's transform and the default style, and the caller's transform and
// style are restored afterwards; an instance drawn from inside itself, or one not in the library,
// draws nothing.
#pragma once

#include <map>
#include <set>
#include <string>

#include "render/command_list.h"
#include "render/render_state.h"

namespace deco {

class InPlaceInstances {
 public:
  // `instances` must outlive this object.
  explicit InPlaceInstances(const std::map<std::string, CommandList>& instances) : instances_(instances) {}

  // Replays instance `id` into `collector`, whose calls act on `state`. Throws CommandStreamError.
  void draw(const std::string& id, RenderState& state, RenderAPI& collector);

 private:
  const std::map<std::string, CommandList>& instances_;
  std::set<std::string> drawing_;  // instances being replayed, to stop recursion
};

}  // namespace deco
