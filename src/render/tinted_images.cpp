#include "render/tinted_images.h"

#include <algorithm>

namespace deco {

Tint tintOf(const Style& style, const ImageBlending& blending) {
  auto unit = [](double v) { return static_cast<float>(!(v > 0) ? 0.0 : std::min(v, 1.0)); };  // NaN → 0
  const Color& c = style.fill;
  return {{unit(c.r), unit(c.g), unit(c.b)}, unit(c.a), blending.color};
}

TintedImages::Entry TintedImages::get(uint32_t id, const Image& image, const Tint& tint) {
  bool identity = tint.isIdentity();
  Key key = identity ? Key{id, 1, 1, 1, 0, -1}
                     : Key{id, tint.color.r, tint.color.g, tint.color.b, tint.alpha, static_cast<int>(tint.mode)};
  auto [it, isNew] = indices_.try_emplace(key, images_.size());
  if (isNew) {
    tinted_.push_back(identity ? nullptr : std::make_unique<Image>(tintImage(image, tint)));
    images_.push_back(identity ? &image : tinted_.back().get());
  }
  return {images_[it->second], it->second, isNew};
}

}  // namespace deco
