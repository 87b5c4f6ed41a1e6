#include "image/mip_pyramid.h"

#include <algorithm>

namespace deco {
namespace {

Image reduce(const Image& in) {
  Image out((in.width() + 1) / 2, (in.height() + 1) / 2);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      Rgba sum;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          int sx = 2 * x + dx, sy = 2 * y + dy;
          if (sx >= in.width() || sy >= in.height()) continue;
          const Rgba& p = in.at(sx, sy);
          sum = {sum.r + p.r, sum.g + p.g, sum.b + p.b, sum.a + p.a};
        }
      out.at(x, y) = {sum.r / 4, sum.g / 4, sum.b / 4, sum.a / 4};
    }
  return out;
}

}  // namespace

int MipPyramid::levelCount() const {
  int count = 1;
  for (int side = std::max(base_->width(), base_->height()); side > 1; side = (side + 1) / 2) ++count;
  return count;
}

const Image& MipPyramid::level(int k) {
  while (static_cast<int>(reduced_.size()) < k)
    reduced_.push_back(std::make_unique<Image>(reduce(reduced_.empty() ? *base_ : *reduced_.back())));
  return k == 0 ? *base_ : *reduced_[static_cast<size_t>(k - 1)];
}

}  // namespace deco
