// The studio wire's opcodes have one table (src/studio/wire_ops.h): the page's module
// apps/studio/web/wire-ops.js, embedded and served with the page, is the text wireOpsModule()
// generates from it. DECO_UPDATE_GENERATED=1 rewrites the file instead of failing.
#include "studio/wire_ops.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "studio/web_assets.h"

namespace deco {
namespace {

TEST(WireOps, ThePagesModuleIsGeneratedFromTheTable) {
  std::string expected = wireOpsModule();
  if (std::getenv("DECO_UPDATE_GENERATED")) {
    std::ofstream(std::string(DECO_SOURCE_DIR) + "/apps/studio/web/wire-ops.js", std::ios::binary) << expected;
    GTEST_SKIP() << "rewrote apps/studio/web/wire-ops.js; rebuild to embed it";
  }
  auto assets = webAssets();
  auto file = std::find_if(assets.begin(), assets.end(), [](const WebAsset& a) { return a.path == "wire-ops.js"; });
  ASSERT_NE(file, assets.end()) << "the page lacks wire-ops.js";
  EXPECT_EQ(file->content, expected)
      << "apps/studio/web/wire-ops.js differs from src/studio/wire_ops.h: run DECO_UPDATE_GENERATED=1 "
         "build/tests/deco_studio_tests --gtest_filter='WireOps.*' and rebuild";
}

TEST(WireOps, TheModuleSpellsEachRowOfTheEnums) {
  std::string text = wireOpsModule();
  EXPECT_NE(text.find("style: " + std::to_string(int(WireOp::Style))), std::string::npos) << text;
  EXPECT_NE(text.find("image: " + std::to_string(int(WireOp::Image))), std::string::npos) << text;
  EXPECT_NE(text.find("cubic: " + std::to_string(int(WireSegment::Cubic))), std::string::npos) << text;
  EXPECT_NE(text.find("export const OP = Object.freeze({ style: 1, polyline: 2,"), std::string::npos) << text;
  EXPECT_NE(text.find("export const SEG = Object.freeze({ move: 0, line: 1, cubic: 2, close: 3 });"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace deco
