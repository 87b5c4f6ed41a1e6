#include "render/stored_mesh.h"

#include <atomic>
#include <mutex>
#include <vector>

namespace deco {
namespace {

size_t capacityBytes(const StoredMesh& m) {
  return (m.positions.capacity() + m.normals.capacity()) * sizeof(Vector3) + m.triangles.capacity() * sizeof(uint32_t);
}

// Released meshes whose storage newStoredMesh hands out again, most recently released first.
class Recycled {
 public:
  std::unique_ptr<StoredMesh> take() {
    std::lock_guard lock(mutex_);
    if (free_.empty()) return std::make_unique<StoredMesh>();
    std::unique_ptr<StoredMesh> m = std::move(free_.back());
    free_.pop_back();
    bytes_ -= capacityBytes(*m);
    return m;
  }
  void give(StoredMesh* released) {
    std::unique_ptr<StoredMesh> m(released);
    size_t bytes = capacityBytes(*m);
    std::lock_guard lock(mutex_);
    if (bytes_ + bytes > kRecycledMeshBytes) return;  // freed
    m->positions.clear(), m->normals.clear(), m->triangles.clear();
    bytes_ += bytes;
    free_.push_back(std::move(m));
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<StoredMesh>> free_;
  size_t bytes_ = 0;
};

// Never destroyed: meshes may be released while static objects are torn down.
Recycled& recycled() {
  static Recycled* r = new Recycled;
  return *r;
}

std::atomic<uint64_t> lastSerial{0};

}  // namespace

std::shared_ptr<StoredMesh> newStoredMesh() {
  std::unique_ptr<StoredMesh> m = recycled().take();
  m->strips = m->stripTriangles = 0;
  m->serial = ++lastSerial;
  return std::shared_ptr<StoredMesh>(m.release(), [](StoredMesh* released) { recycled().give(released); });
}

}  // namespace deco
