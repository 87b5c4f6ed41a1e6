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

const TexelBox& MipPyramid::visibleTexels(int k) {
  if (visible_.size() <= static_cast<size_t>(k)) visible_.resize(static_cast<size_t>(k) + 1);
  std::optional<TexelBox>& box = visible_[static_cast<size_t>(k)];
  if (!box) {
    const Image& image = level(k);
    box = TexelBox{image.width(), image.height(), -1, -1};
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (!(image.at(x, y).a == 0))
          box->x0 = std::min(box->x0, x), box->x1 = std::max(box->x1, x), box->y0 = std::min(box->y0, y),
          box->y1 = std::max(box->y1, y);
  }
  return *box;
}

}  // namespace deco
