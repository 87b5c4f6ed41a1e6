// LayerCompositor: the pattern renderer (paper Section 4.3: "the rendering is done by placing
// scaled and rotated patterns (images) into a scratch buffer, which is then blended with the
// current layer"). It owns nothing but a scratch row and the Dissolve generator; it draws into
// a layer (pixels y-down, origin top-left, premultiplied, image/image.h) through an optional
// selection mask: a whole layer Image, or a band of its rows (LayerRows) so that a fill can be
// drawn band by band into a buffer of a band's size (render/pattern_bands.h).
//
// placeImage draws an image under an affine map (image pixel space → layer pixel space, both
// with pixel (i, j) covering [i, i + 1) × [j, j + 1)):
// - each layer pixel whose centre maps into the image's reach is sampled at that centre,
//   bilinearly (texel centres at i + 0.5; beyond the image's edge counts as transparent, so edges
//   are antialiased over about one pixel);
// - scaled down by more than 2× (ρ, the longer of the layer-pixel steps in image pixels, > 2),
//   it samples the MipPyramid trilinearly: level L = log2(ρ / 2), so each level serves down to 2×
//   minification, mixing levels floor(L) and floor(L) + 1 — chosen over the nearest level
//   because it has no visible seam when a placement's scale crosses a power of two; an image
//   so small that even the last (1 × 1) level is finer than that is drawn as that level's texel
//   grown about its centre to one layer pixel, its alpha scaled down by the area it grew by (a
//   soft dot carrying exactly the image's coverage, rather than an aliased hit or miss);
// - each sample is tinted (image/tint.h), written to the scratch row, and the row is then
//   composited onto the layer with the placement's blend mode (image/blend.h blendPixel), its
//   alpha first multiplied by the selection's coverage at that pixel.
// Only pixels in the transformed image's bounding box (clipped to the layer) are read or
// written; within it, each row only over the span the image reaches, and of that only where its
// visible texels (alpha not zero, MipPyramid::visibleTexels) reach: a pixel that would sample
// only transparent texels would change nothing, so it is not sampled at all. A map that is singular or
// not finite draws nothing. Each layer row is drawn on its own, from coordinates that depend on
// the row and the placement only: drawing into a band of rows gives those rows the pixels
// drawing into the whole layer gives them. Output is deterministic: Dissolve (as a blend mode or a tint) draws
// from the compositor's Prng, one draw per composited (or tinted) pixel in drawing order.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/prng.h"
#include "image/affine2.h"
#include "image/blend.h"
#include "image/image.h"
#include "image/mip_pyramid.h"
#include "image/tint.h"

namespace deco {

struct Placement {
  Affine2 imageToLayer;
  Tint tint;
  BlendMode mode = BlendMode::kNormal;
};

// Rows top … top + count - 1 of a width × height layer, row-major without padding: `pixels`
// is pixel (0, top).
struct LayerRows {
  Rgba* pixels;
  int width, height, top, count;
};

// The layer rows first … last - 1 that placeImage(image, placement) writes in a width × height
// layer (first == last when it writes none).
struct RowRange {
  int first = 0, last = 0;
};
RowRange rowsPlaced(MipPyramid& image, const Placement& placement, int width, int height);

class LayerCompositor {
 public:
  // `coverage`, if given, holds layer.width() × layer.height() values in [0, 1], row-major;
  // both must outlive the compositor. Throws std::invalid_argument for a mask of another size.
  LayerCompositor(Image& layer, const std::vector<float>* coverage = nullptr, uint32_t seed = 1);
  // Draws only into `rows` (their pixels must outlive the compositor), as into those rows of the
  // whole layer.
  LayerCompositor(LayerRows rows, const std::vector<float>* coverage = nullptr, uint32_t seed = 1);

  // The layer's size.
  int width() const { return rows_.width; }
  int height() const { return rows_.height; }

  // Draws the placement's pixels in the compositor's rows.
  void placeImage(MipPyramid& image, const Placement& placement);
  // Composites `source` (premultiplied) onto the layer pixels (x, y) … (x + n - 1, y), which
  // must lie inside the layer and in the compositor's rows, with `mode` and the selection's
  // coverage.
  void compositeSpan(int x, int y, std::span<const Rgba> source, BlendMode mode);

 private:
  LayerRows rows_;
  const std::vector<float>* coverage_;
  Prng prng_;
  std::vector<Rgba> scratch_;
};

}  // namespace deco
