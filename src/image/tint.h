// Tint: the fill colour applied to an image's pixels by a blend mode — kpsColorBlendMode of the
// paper's Image object (Appendix F; render/image_blending.h documents the parameter). The image
// pixel is the backdrop, the tint colour T the source; on unpremultiplied colour
//   C' = (1 - aT) * C + aT * B(C, T),    alpha unchanged,
// so aT (the fill colour's alpha) is the tint's strength and aT = 0 leaves the pixel as it is.
// Dissolve replaces C by T where a uniform draw u in [0, 1) is below aT. A transparent pixel
// stays transparent.
#pragma once

#include <cstdint>

#include "image/blend.h"
#include "image/image.h"

namespace deco {

struct Tint {
  Rgb color{1, 1, 1};  // unpremultiplied, each in [0, 1]
  float alpha = 0;     // in [0, 1]
  BlendMode mode = BlendMode::kMultiply;

  // Whether tinting leaves every pixel as it is: alpha 0, or white under Multiply.
  bool isIdentity() const {
    return alpha <= 0 || (mode == BlendMode::kMultiply && color == Rgb{1, 1, 1});
  }
};

// `draw` is the uniform draw in [0, 1) Dissolve uses; the other modes ignore it.
Rgba tintPixel(const Tint& tint, Rgba pixel, double draw = 0.0);
// Every pixel of `image` tinted; Dissolve draws one Prng(seed).nextDouble() per pixel in
// row-major order.
Image tintImage(const Image& image, const Tint& tint, uint32_t seed = 1);

}  // namespace deco
