// MipPyramid: an image and its box-filtered reductions, for drawing it scaled down (the pattern
// renderer, layer_compositor.h). Level 0 is the image itself; level k + 1 has ceil(w / 2) ×
// ceil(h / 2) pixels, each the mean of the 2 × 2 block of level k it covers, pixels beyond level
// k's edge counting as transparent (so a level's pixel k covers image pixels [2^k i, 2^k (i + 1))
// and the image's edge stays where it was). The last level is 1 × 1. Levels are built on first
// use; the image must outlive the pyramid. visibleTexels(k) bounds level k's texels whose alpha is
// not zero, so a renderer can leave out what samples only transparent texels.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "image/image.h"

namespace deco {

// Texels x0…x1 × y0…y1 (inclusive); empty when x0 > x1.
struct TexelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1; }
};

class MipPyramid {
 public:
  explicit MipPyramid(const Image& image) : base_(&image) {}

  // The number of levels, 1 + ceil(log2(max(width, height))).
  int levelCount() const;
  // 0 <= k < levelCount().
  const Image& level(int k);
  // The texels of level(k) whose alpha is not zero (NaN counts as not zero); built on first use.
  const TexelBox& visibleTexels(int k);

 private:
  const Image* base_;
  std::vector<std::unique_ptr<Image>> reduced_;  // levels 1, 2, …, built so far
  std::vector<std::optional<TexelBox>> visible_;  // by level, found so far
};

}  // namespace deco
