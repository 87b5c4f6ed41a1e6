// The studio's pattern-fill mode runs scriptals/patterns/tree.js (ModelAPI and the built-in Tree
// model): the fill is deco fill's PNG byte for byte, a tree standing at the bottom centre of the
// area and growing up, and the panel is tree.js's decoMenu (Base Tree Type with 34 species).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "image/image.h"
#include "studio/studio_fill.h"
#include "../support/read_file.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

TEST(StudioTreeFill, TreeJsFillsAsDecoFillDoesWithATreeGrowingUpFromTheBottom) {
  fs::path dir = test::makeTestFolder();
  const fs::path scriptals = fs::path(DECO_SOURCE_DIR) / "scriptals";
  LibraryRoots roots({scriptals});
  StudioFillContext context;
  context.roots = &roots;
  context.model.files.allowReadingFolder(scriptals);
  context.model.stepTimeLimitSeconds = 20;
  msg::Fill request{"patterns/tree.js", 0, "patterns/leaf.png", 240, 200,
                    {msg::Menu{"modelParameters", "mTreeType", Variant(20.0)}}, 3};  // 1-based: Palm Tree 1
  StudioFillResult result = runStudioFill(request, context);
  EXPECT_EQ(result.width, 240);
  EXPECT_EQ(result.height, 200);

  fs::path expected = dir / "expected.png";
  std::string command = std::string(DECO_BINARY) + " fill -q " + (scriptals / "patterns/tree.js").string() + " --pattern " +
                        (scriptals / "patterns/leaf.png").string() + " --size 240x200 --seed 3 --set mTreeType=20 -o " +
                        expected.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(result.png, test::readFile(expected)) << "the studio's fill is deco fill's";

  Image image = Image::decode(result.png, "fill");
  auto painted = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += image.at(x, y).a > 0.5f;
    return n;
  };
  EXPECT_GT(painted(100, 190, 140, 200), 20) << "the trunk stands at the bottom centre";
  EXPECT_GT(painted(40, 20, 200, 100), 500) << "the crown is above it";
  EXPECT_EQ(painted(0, 150, 40, 200) + painted(200, 150, 240, 200), 0) << "nothing beside the trunk's foot";

  bool found = false;
  for (const MenuPanel& panel : result.menus)
    for (const MenuItem& item : panel.items)
      if (item.name == "mTreeType") {
        found = true;
        EXPECT_EQ(item.choices.size(), 34u);
        EXPECT_EQ(item.value, Variant(20.0));
      }
  EXPECT_TRUE(found) << "tree.js's panel";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace deco
