// The studio's pattern-fill mode runs scriptals/patterns/flame.js (ModelAPI and the built-in
// Flame model): the fill is deco fill's PNG byte for byte, with no selected path the flames rise
// from along the bottom of the area, and the panel is flame.js's decoMenu (six flame types).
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

TEST(StudioFlameFill, FlameJsFillsAsDecoFillDoesWithFlamesRisingFromTheBottom) {
  const fs::path scriptals = fs::path(DECO_SOURCE_DIR) / "scriptals";
  LibraryRoots roots({scriptals});
  StudioFillContext fill;
  fill.roots = &roots;
  fill.model.files.allowReadingFolder(scriptals);
  fill.model.stepTimeLimitSeconds = 20;
  msg::Fill request{"patterns/flame.js", 0, "patterns/tile.png", 300, 200,
                    {msg::Menu{"modelParameters", "style", Variant(2.0)}}, 5};  // 1-based: Violent
  StudioFillResult result = runStudioFill(request, fill);

  fs::path folder = test::makeTestFolder(), expected = folder / "expected.png";
  std::string command = std::string(DECO_BINARY) + " fill -q " + (scriptals / "patterns/flame.js").string() +
                        " --pattern " + (scriptals / "patterns/tile.png").string() +
                        " --size 300x200 --seed 5 --set style=Violent -o " + expected.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(result.png, test::readFile(expected)) << "the studio's fill is deco fill's";
  fs::remove_all(folder);

  // Fire along the bottom (a tenth of the height above the edge), rising: bright near the base,
  // licks above, nothing in the bottom strip below the bases.
  Image image = Image::decode(result.png, "fill");
  auto painted = [&](int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < image.width(); ++x) n += image.at(x, y).a > 0.5f;
    return n;
  };
  EXPECT_GT(painted(150, 178), 300 * 28 / 2) << "a band of fire just above the base line";
  EXPECT_GT(painted(60, 120), 300) << "tongues rising above it";
  EXPECT_EQ(painted(186, 200), 0) << "nothing below the base line";

  bool found = false;
  for (const MenuPanel& panel : result.menus)
    for (const MenuItem& item : panel.items)
      if (item.name == "mFlameType") {
        found = true;
        EXPECT_EQ(item.choices.size(), 6u);
      }
  EXPECT_TRUE(found) << "flame.js's panel";
}

}  // namespace
}  // namespace deco
