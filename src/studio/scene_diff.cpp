#include "studio/scene_diff.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <bit>

namespace deco {

static_assert(std::endian::native == std::endian::little, "scene updates copy floats as they are in memory");

uint64_t hashModule(const ModuleOps& m) {
  // 64-bit multiply-xorshift over the words of the ops (FNV-1a is byte by byte and four times
  // slower on 100k primitives).
  uint64_t h = 0x9e3779b97f4a7c15ull ^ (uint64_t{m.renderId} << 32 | m.flags);
  auto mix = [&h](uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
  };
  const float* p = m.ops.data();
  size_t n = m.ops.size(), i = 0;
  for (; i + 2 <= n; i += 2) {
    uint64_t v;
    std::memcpy(&v, p + i, 8);
    mix(v);
  }
  if (i < n) {
    uint32_t v;
    std::memcpy(&v, p + i, 4);
    mix(v);
  }
  mix(n);
  return h ? h : 1;
}

namespace {

void putU32(std::string& out, uint32_t v) {
  char b[4] = {static_cast<char>(v), static_cast<char>(v >> 8), static_cast<char>(v >> 16), static_cast<char>(v >> 24)};
  out.append(b, 4);
}
void putF32(std::string& out, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  putU32(out, v);
}

bool sameBox(const std::optional<SceneBBox>& a, const std::optional<SceneBBox>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->min == b->min && a->max == b->max);
}

}  // namespace

void SceneDiff::forgetAll() {
  known_.clear();
  order_.clear();
  full_ = true;
}

std::string SceneDiff::encode(const std::vector<ModuleOps>& modules, uint32_t frame,
                              const std::optional<SceneBBox>& box, bool yDown, bool threeD) {
  bool full = full_ || threeD != threeD_;
  std::unordered_map<uint32_t, Known> now;
  now.reserve(modules.size());
  std::vector<const ModuleOps*> changed;
  for (const ModuleOps& m : modules) {
    Known k{m.hash ? m.hash : hashModule(m), m.renderId, m.flags};
    now.emplace(m.id, k);
    auto it = known_.find(m.id);
    if (full || it == known_.end() || it->second.hash != k.hash) changed.push_back(&m);
  }
  std::vector<uint32_t> removed;
  if (!full)
    for (uint32_t id : order_)
      if (!now.count(id)) removed.push_back(id);

  // The order the page works out by itself: the old one less the removed, then the new ids.
  std::vector<uint32_t> order = drawOrder(modules);
  std::vector<uint32_t> predicted;
  predicted.reserve(order.size());
  if (!full)
    for (uint32_t id : order_)
      if (now.count(id)) predicted.push_back(id);
  for (const ModuleOps* m : changed)
    if (full || !known_.count(m->id)) predicted.push_back(m->id);
  bool sendOrder = predicted != order;
  if (full && sendOrder) {
    // A full update lists the modules in draw order, so the order never needs sending.
    std::unordered_map<uint32_t, const ModuleOps*> byId;
    for (const ModuleOps* m : changed) byId.emplace(m->id, m);
    changed.clear();
    for (uint32_t id : order) changed.push_back(byId.at(id));
    sendOrder = false;
  }

  bool headerChanged = full || !sameBox(box, box_) || yDown != yDown_;
  bool zRange = box && box->min.z < box->max.z;
  stats_ = {};
  known_ = std::move(now);
  order_ = order;
  full_ = false;
  box_ = box;
  yDown_ = yDown;
  threeD_ = threeD;
  if (changed.empty() && removed.empty() && !sendOrder && !headerChanged) return {};

  std::string out;
  size_t floats = 0;
  for (const ModuleOps* m : changed) floats += m->ops.size();
  out.reserve(kSceneUpdateHeaderBytes + 8 + 4 * (removed.size() + (sendOrder ? order.size() : 0) + 4 * changed.size() + floats));
  putU32(out, kSceneUpdateMagic);
  putU32(out, frame);
  putU32(out, (full ? kSceneUpdateFull : 0) | (threeD ? kSceneUpdate3D : 0));
  putU32(out, static_cast<uint32_t>(changed.size()));
  putU32(out, static_cast<uint32_t>(removed.size()));
  putU32(out, sendOrder ? static_cast<uint32_t>(order.size()) : 0);
  float nan = std::numeric_limits<float>::quiet_NaN();
  putF32(out, box ? static_cast<float>(box->min.x) : nan);
  putF32(out, box ? static_cast<float>(box->min.y) : nan);
  putF32(out, box ? static_cast<float>(box->max.x) : nan);
  putF32(out, box ? static_cast<float>(box->max.y) : nan);
  putU32(out, yDown ? 1 : 0);
  if (threeD) {
    putF32(out, zRange ? static_cast<float>(box->min.z) : nan);
    putF32(out, zRange ? static_cast<float>(box->max.z) : nan);
  }
  for (uint32_t id : removed) putU32(out, id);
  if (sendOrder)
    for (uint32_t id : order) putU32(out, id);
  for (const ModuleOps* m : changed) {
    putU32(out, m->id);
    putU32(out, m->renderId);
    putU32(out, m->flags);
    putU32(out, static_cast<uint32_t>(m->ops.size()));
    size_t at = out.size();
    out.resize(at + 4 * m->ops.size());
    std::memcpy(out.data() + at, m->ops.data(), 4 * m->ops.size());  // little-endian host (x86, arm64)
  }
  stats_ = {changed.size(), removed.size(), sendOrder ? order.size() : 0, out.size()};
  return out;
}

}  // namespace deco
