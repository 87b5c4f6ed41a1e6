// The 3D view's lighting is the shaded PNG's (src/render/shading.h kLightingGlsl): the page's
// module apps/studio/web/lighting-glsl.js, embedded and served with the page, is generated from
// that text. DECO_UPDATE_GENERATED=1 rewrites the file instead of failing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "render/shading.h"
#include "studio/web_assets.h"

namespace deco {
namespace {

TEST(LightingGlsl, ThePagesModuleIsGeneratedFromTheShadedPngsEquation) {
  std::string expected =
      "// Generated from src/render/shading.h (kLightingGlsl); do not edit. The lighting equation of the\n"
      "// shaded PNG (render/shading.h), which the 3D view's fragment shader calls (deco-shading.js).\n"
      "export const LIGHTING_GLSL = " + nlohmann::json(kLightingGlsl).dump() + ";\n";
  if (std::getenv("DECO_UPDATE_GENERATED")) {
    std::ofstream(std::string(DECO_SOURCE_DIR) + "/apps/studio/web/lighting-glsl.js", std::ios::binary) << expected;
    GTEST_SKIP() << "rewrote apps/studio/web/lighting-glsl.js; rebuild to embed it";
  }
  auto assets = webAssets();
  auto file = std::find_if(assets.begin(), assets.end(), [](const WebAsset& a) { return a.path == "lighting-glsl.js"; });
  ASSERT_NE(file, assets.end()) << "the page lacks lighting-glsl.js";
  EXPECT_EQ(file->content, expected)
      << "apps/studio/web/lighting-glsl.js differs from src/render/shading.h's kLightingGlsl: run DECO_UPDATE_GENERATED=1 "
         "build/tests/deco_studio_tests --gtest_filter='LightingGlsl.*' and rebuild";
}

}  // namespace
}  // namespace deco
