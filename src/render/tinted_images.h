// TintedImages: the vector and PNG targets' cache of images as RenderAPI::image draws them
// tinted (image/tint.h) — each distinct (image id, tint) pair tinted once and numbered in order
// of first use, so a target can define it once and refer to it by number. The tint is the
// current fill colour (its alpha the strength; clamped to [0, 1]) under kpsColorBlendMode;
// Dissolve tints draw from Prng(1), so output is deterministic.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "image/tint.h"
#include "render/image_blending.h"
#include "render/render_state.h"

namespace deco {

Tint tintOf(const Style& style, const ImageBlending& blending);

class TintedImages {
 public:
  struct Entry {
    const Image* image;  // the library's own image when the tint changes nothing
    size_t index;        // 0, 1, … in order of first use
    bool isNew;          // first use of this pair
  };
  // `image` is library image `id`; it must outlive the cache.
  Entry get(uint32_t id, const Image& image, const Tint& tint);

 private:
  using Key = std::tuple<uint32_t, float, float, float, float, int>;  // id, r g b a, mode (or -1)
  std::map<Key, size_t> indices_;
  std::vector<std::unique_ptr<Image>> tinted_;  // by index; null where the tint is the identity
  std::vector<const Image*> images_;             // by index
};

}  // namespace deco
