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
inline constexpr size_t kSceneUpdateHeaderBytes = 44;

struct SceneUpdateStats {
  size_t changed = 0, removed = 0, order = 0, bytes = 0;
};

class SceneDiff {
 public:
  // The update for this frame against what was sent before; empty when nothing changed. After
  // forgetAll() (and at first) the update is full: flags bit0, every module.
  std::string encode(const std::vector<ModuleOps>& modules, uint32_t frame, const std::optional<SceneBBox>& box,
                     bool yDown);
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
  SceneUpdateStats stats_;
};

// A module's content hash (ops, renderId, flags); never 0.
uint64_t hashModule(const ModuleOps& m);

}  // namespace deco
