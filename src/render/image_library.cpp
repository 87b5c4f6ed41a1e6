#include "render/image_library.h"

#include <stdexcept>
#include <string>

namespace deco {

uint32_t ImageLibrary::add(std::shared_ptr<const Image> image) {
  if (!image) throw std::invalid_argument("ImageLibrary::add: no image");
  if (images_.size() >= UINT32_MAX) throw std::length_error("ImageLibrary::add: too many images");
  images_.push_back(std::move(image));
  return static_cast<uint32_t>(images_.size() - 1);
}

const Image& ImageLibrary::get(uint32_t id) const {
  if (id >= images_.size())
    throw std::out_of_range("no image with id " + std::to_string(id) + " (the library holds " +
                            std::to_string(images_.size()) + ")");
  return *images_[id];
}

}  // namespace deco
