// ImageLibrary: the images a run draws with RenderAPI::image(id) (the paper's Image object,
// Appendix F, and the pattern of a pattern fill), by integer id. Ids are handed out in order of
// add, from 0, and never reused, so a recorded stream names the same image in every target of
// the run. One library per ScriptRuntime/run; a Scene shares it (Scene::images) so that its
// writers can resolve the ids it records. Images are immutable once added.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "image/image.h"

namespace deco {

class ImageLibrary {
 public:
  // Returns the new image's id. Throws std::invalid_argument for a null image.
  uint32_t add(std::shared_ptr<const Image> image);
  // Throws std::out_of_range "no image with id N (the library holds M)" for an unknown id.
  const Image& get(uint32_t id) const;
  size_t size() const { return images_.size(); }

 private:
  std::vector<std::shared_ptr<const Image>> images_;
};

}  // namespace deco
