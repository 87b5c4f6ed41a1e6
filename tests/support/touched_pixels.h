// The pixels of an image that anything was drawn on (alpha above 0), as (x, y) pairs in row
// order: how the pattern renderer's tests find where a one-pixel marker landed.
#pragma once

#include <utility>
#include <vector>

#include "image/image.h"

namespace deco::test {

inline std::vector<std::pair<int, int>> touched(const Image& image) {
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.at(x, y).a > 0) out.emplace_back(x, y);
  return out;
}

}  // namespace deco::test
