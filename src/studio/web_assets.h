// The page's files (apps/studio/web/), embedded into the binary at build time by
// src/studio/CMakeLists.txt so that `deco studio` is self-contained. Paths are relative to
// apps/studio/web/ with / separators, sorted, then three.js (node_modules/three) as vendor/three/….
#pragma once

#include <span>
#include <string_view>

namespace deco {

struct WebAsset {
  std::string_view path;
  std::string_view content;
};

std::span<const WebAsset> webAssets();

}  // namespace deco
