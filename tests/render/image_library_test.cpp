// Tests of ImageLibrary (render/image_library.h) and of the image blend parameters
// (render/image_blending.h): ids in order of add, clear errors for unknown ids and null images,
// the kpsBlend encoding of every mode, its defaults, and the errors for a bad mode value.
#include "render/image_library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/constants.h"
#include "render/image_blending.h"

namespace deco {
namespace {

TEST(ImageLibrary, HandsOutIdsInOrderAndReturnsTheImage) {
  ImageLibrary library;
  auto a = std::make_shared<Image>(2, 3);
  auto b = std::make_shared<Image>(5, 1);
  EXPECT_EQ(library.add(a), 0u);
  EXPECT_EQ(library.add(b), 1u);
  EXPECT_EQ(library.size(), 2u);
  EXPECT_EQ(&library.get(0), a.get());
  EXPECT_EQ(library.get(1).width(), 5);
}

TEST(ImageLibrary, UnknownIdAndNullImageAreClearErrors) {
  ImageLibrary library;
  library.add(std::make_shared<Image>(1, 1));
  try {
    library.get(1);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "no image with id 1 (the library holds 1)");
  }
  EXPECT_THROW(library.add(nullptr), std::invalid_argument);
}

TEST(ImageBlending, EveryModeHasItsConstantAndBack) {
  for (int i = 0; i < kBlendModeCount; ++i) {
    auto mode = static_cast<BlendMode>(i);
    EXPECT_EQ(blendModeFromConstant(blendModeConstant(mode)), mode);
    // The scriptal constant of the same name has the same value.
    EXPECT_EQ(constantFromName(blendModeConstantName(mode)), blendModeConstant(mode)) << blendModeConstantName(mode);
  }
  for (double bad : {1049.0, 1077.0, 1050.5, std::nan(""), 0.0}) EXPECT_FALSE(blendModeFromConstant(bad)) << bad;
}

TEST(ImageBlending, DefaultsAreMultiplyTintAndNormalCompositing) {
  ImageBlending blending;
  EXPECT_EQ(blending.color, BlendMode::kMultiply);
  EXPECT_EQ(blending.pattern, BlendMode::kNormal);
  EXPECT_TRUE(blending.setParameter(k::psColorBlendMode, k::psBlendScreen));
  EXPECT_TRUE(blending.setParameter(k::psPatternBlendMode, k::psBlendDifference));
  EXPECT_EQ(blending.color, BlendMode::kScreen);
  EXPECT_EQ(blending.pattern, BlendMode::kDifference);
  EXPECT_FALSE(blending.setParameter(k::RenderID, k::psBlendScreen));
}

TEST(ImageBlending, AValueThatIsNoModeNamesTheParameter) {
  ImageBlending blending;
  try {
    blending.setParameter(k::psPatternBlendMode, 7);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kpsPatternBlendMode"), std::string::npos) << e.what();
  }
  EXPECT_EQ(blending.pattern, BlendMode::kNormal);
}

}  // namespace
}  // namespace deco
