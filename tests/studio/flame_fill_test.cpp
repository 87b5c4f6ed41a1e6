// The studio's pattern-fill mode runs scriptals/patterns/flame.js (ModelAPI and the built-in
// Flame model): the fill is deco fill's PNG byte for byte, with no selected path the flames rise
// from along the bottom of the area, and the panel is flame.js's decoMenu (six flame types).
#include <gtest/gtest.h>

#include "library_fill.h"

namespace deco {
namespace {

TEST(StudioFlameFill, FlameJsFillsAsDecoFillDoesWithFlamesRisingFromTheBottom) {
  msg::Fill request{"patterns/flame.js", 0, "patterns/tile.png", 300, 200,
                    {msg::Menu{"modelParameters", "style", Variant(2.0)}}, 5};  // 1-based: Violent
  StudioFillResult result = test::fillFromLibrary(request);
  EXPECT_EQ(result.png, test::decoFillOf(request, "--set style=Violent")) << "the studio's fill is deco fill's";

  // Fire along the bottom (a tenth of the height above the edge), rising: a band of fire just
  // above the base line, tongues above it, nothing in the strip below the bases.
  Image image = Image::decode(result.png, "fill");
  EXPECT_GT(test::painted(image, 0, 150, 300, 178), 300 * 28 / 2);
  EXPECT_GT(test::painted(image, 0, 60, 300, 120), 300);
  EXPECT_EQ(test::painted(image, 0, 186, 300, 200), 0);

  const MenuItem* type = test::panelItem(result, "mFlameType");
  ASSERT_NE(type, nullptr) << "flame.js's panel";
  EXPECT_EQ(type->choices.size(), 6u);
  EXPECT_EQ(test::panelItem(result, "style")->value, Variant(2.0));
}

}  // namespace
}  // namespace deco
