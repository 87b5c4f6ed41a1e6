// SceneDiff: the studio's scene updates (docs/studio-protocol.md, "scene updates"): it remembers
// what the page holds — each module's ops hash, renderId and flags, the draw order, the scene box
// and orientation — and encodes a frame as the binary message that brings the page up to date:
// changed and added modules in full, removed ids, the order only when the page cannot work it
// out. A frame that changes nothing encodes as nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/scene.h"
#include "studio/scene_flattener.h"

namespace deco {

inline constexpr uint32_t kSceneUpdateMagic = 0x31465344;  // "DSF1"
inline constexpr uint32_t kSceneUpdateFull = 1;            // header flags bit0
inline constexpr uint32_t kSceneUpdate3D = 2;              // bit1: 3D ops, the header's z range follows
inline constexpr size_t kSceneUpdateHeaderBytes = 44;      // + 8 (minz maxz) with kSceneUpdate3D

struct SceneUpdateStats {
  size_t changed = 0, removed = 0, order = 0, bytes = 0;
};

class SceneDiff {
 public:
  // The update for this frame against what was sent before; empty when nothing changed. After
  // forgetAll() (and at first) the update is full: flags bit0, every module. `threeD`: the ops
  // are 3D ops (SceneFlattener::is3D); a change between 2D and 3D sends a full update.
  std::string encode(const std::vector<ModuleOps>& modules, uint32_t frame, const std::optional<SceneBBox>& box,
                     bool yDown, bool threeD = false);
  void forgetAll();
  const SceneUpdateStats& lastStats() const { return stats_; }

 private:
  struct Known {
    uint64_t hash;
    uint32_t renderId, flags;
  };
  std::unordered_map<uint32_t, Known> known_;
  std::vector<uint32_t> order_;
  bool full_ = true;
  std::optional<SceneBBox> box_;
  bool yDown_ = false;
  bool threeD_ = false;
  SceneUpdateStats stats_;
};

// A module's content hash (ops, renderId, flags); never 0.
uint64_t hashModule(const ModuleOps& m);

}  // namespace deco
