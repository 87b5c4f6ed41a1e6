// The studio's pattern-fill mode runs scriptals/patterns/tree.js (ModelAPI and the built-in Tree
// model): the fill is deco fill's PNG byte for byte, a tree standing at the bottom centre of the
// area and growing up, and the panel is tree.js's decoMenu (Base Tree Type with 34 species).
#include <gtest/gtest.h>

#include "library_fill.h"

namespace deco {
namespace {

TEST(StudioTreeFill, TreeJsFillsAsDecoFillDoesWithATreeGrowingUpFromTheBottom) {
  msg::Fill request{"patterns/tree.js", 0, "patterns/leaf.png", 240, 200,
                    {msg::Menu{"modelParameters", "mTreeType", Variant(20.0)}}, 3};  // 1-based: Palm Tree 1
  StudioFillResult result = test::fillFromLibrary(request);
  EXPECT_EQ(result.width, 240);
  EXPECT_EQ(result.height, 200);
  EXPECT_EQ(result.png, test::decoFillOf(request, "--set mTreeType=20")) << "the studio's fill is deco fill's";

  Image image = Image::decode(result.png, "fill");
  auto painted = [&](int x0, int y0, int x1, int y1) { return test::painted(image, x0, y0, x1, y1); };
  EXPECT_GT(painted(100, 190, 140, 200), 20) << "the trunk stands at the bottom centre";
  EXPECT_GT(painted(40, 20, 200, 100), 500) << "the crown is above it";
  EXPECT_EQ(painted(0, 150, 40, 200) + painted(200, 150, 240, 200), 0) << "nothing beside the trunk's foot";

  const MenuItem* type = test::panelItem(result, "mTreeType");
  ASSERT_NE(type, nullptr) << "tree.js's panel";
  EXPECT_EQ(type->choices.size(), 34u);
  EXPECT_EQ(type->value, Variant(20.0));
}

}  // namespace
}  // namespace deco
