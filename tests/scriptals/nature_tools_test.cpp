// The tool library's tree, flame and lightning brushes (scriptals/tools/): what their menus and
// symbols promise, measured on the SVG of `deco run TOOL --events stroke.json` — the tree grows
// on after the stroke and then stops, each tree type grows a tree of its own, the menu's
// colours and a replaced leaf are drawn; the flame size sets the flames' height; the lightning's
// glow is layers under the beam, complexity adds forks, and the animation ends a timeline frame
// for each step that grows the strike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/deco_cli.h"
#include "../support/read_file.h"
#include "../support/occurrences.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

// The height (in SVG units) of everything the paths of an SVG reach.
double pathHeight(const std::string& svg) {
  double lo = 1e300, hi = -1e300;
  std::regex path(R"re(d="([^"]*)")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator(); ++it) {
    std::string d = (*it)[1];
    std::replace_if(d.begin(), d.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }, ' ');
    std::istringstream numbers(d);
    double x, y;
    while (numbers >> x >> y) lo = std::min(lo, y), hi = std::max(hi, y);
  }
  return hi - lo;
}

class NatureTools : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = makeTestFolder(); }
  void TearDown() override { fs::remove_all(dir_); }

  // `before` (events, each followed by a comma), then one stroke from (x0, y0) to (x1, y1) in
  // `moves` moves, `after` steps after the pointer-up; the tool's SVG.
  std::string stroke(const std::string& tool, const std::string& options, double x0, double y0, double x1, double y1,
                     int after, const std::string& before = "", int moves = 10) {
    std::ostringstream events;
    events << R"({"deco-events": 1, "events": [)" << before;
    for (int i = 0; i <= moves; ++i) {
      double t = double(i) / moves;
      events << (i ? ", " : "") << R"({"type": ")" << (i == 0 ? "pointerdown" : i == moves ? "pointerup" : "pointermove")
             << R"(", "x": )" << x0 + (x1 - x0) * t << R"(, "y": )" << y0 + (y1 - y0) * t;
      if (i == moves) events << R"(, "steps": )" << after;
      events << "}";
    }
    events << "]}";
    std::ofstream(dir_ / "stroke.json") << events.str();
    CliRun run = runDeco(dir_, "run '" + std::string(DECO_SOURCE_DIR) + "/scriptals/tools/" + tool +
                                   "' --events stroke.json " + options + " --quiet -o out.svg",
                         dir_);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    return readFile(dir_ / "out.svg");
  }
  std::string tree(const std::string& options, int after = 150, const std::string& before = "") {
    return stroke("tree-brush.js", options, 275, 20, 280, 220, after, before);
  }

  fs::path dir_;
};

// The stroke draws the trunk; the crown grows in the steps after it, and the tree is finished
// after a while: more steps draw nothing more.
TEST_F(NatureTools, TheTreeGrowsOnAfterTheStrokeUntilItIsFinished) {
  std::string trunk = tree("", 1), grown = tree("", 150), later = tree("", 250);
  EXPECT_GT(occurrences(trunk, "<path"), 0u);
  EXPECT_GT(occurrences(grown, "<path"), 10 * occurrences(trunk, "<path"));
  EXPECT_EQ(grown, later);
}

// Each of the eight tree types grows a tree of its own, with leaves.
TEST_F(NatureTools, EachTreeTypeGrowsATreeOfItsOwn) {
  std::set<std::string> trees;
  for (const char* type : {"Maple", "Oak", "Pine", "Palm", "Willow", "Birch", "Poplar", "Cherry"}) {
    std::string svg = tree(std::string("--set iTreeType=") + type);
    EXPECT_GT(occurrences(svg, "<g id=\"module-"), 100u) << type;
    trees.insert(svg);
  }
  EXPECT_EQ(trees.size(), 8u);
}

// With "Colours of the tree type" off the menu's branch and flower colours are drawn; with it
// on (the default) the type's own.
TEST_F(NatureTools, TheMenusColoursReplaceTheTypesWhenAsked) {
  std::string colours = "--set iTreeType=Cherry --set vBranchColor=1,0,0 --set vFlowerColor=0,0,1";
  std::string own = tree(colours), menu = tree(colours + " --set iTypeColours=0");
  EXPECT_EQ(occurrences(own, "#ff0000"), 0u);
  EXPECT_GT(occurrences(menu, "fill=\"#ff0000\""), 10u);
  EXPECT_GT(occurrences(menu, "#0000"), 10u);  // blue blossoms, shaded: #0000xx
}

// A replaced leaf (the studio's Symbols → Replace…) is drawn in its own colours on every leaf;
// "Default" brings the type's leaf back.
TEST_F(NatureTools, AReplacedLeafIsDrawnAndTheDefaultComesBack) {
  std::string leaf = R"({"type": "symbol", "index": 0, "svg": "<svg xmlns='http://www.w3.org/2000/svg'><rect width='10' height='20' fill='#123456'/></svg>"}, )";
  std::string replaced = tree("", 150, leaf);
  std::string back = tree("", 150, leaf + R"({"type": "symbol", "index": 0}, )");
  EXPECT_GT(occurrences(replaced, "#123456"), 50u);
  EXPECT_EQ(occurrences(back, "#123456"), 0u);
  EXPECT_EQ(back, tree(""));
}

// The flames rise as high as the flame size: a flat stroke of flames three times the size is
// about three times as high.
TEST_F(NatureTools, TheFlameSizeSetsTheFlamesHeight) {
  std::string even = " --set iRandomness=0 --set fStrokeWidth=0";
  double small = pathHeight(stroke("flame-brush.js", "--set fFlameSize=20" + even, 100, 100, 400, 100, 3));
  double large = pathHeight(stroke("flame-brush.js", "--set fFlameSize=60" + even, 100, 100, 400, 100, 3));
  ASSERT_GT(small, 0);
  EXPECT_NEAR(large / small, 3.0, 0.3);
}

// The flame and core colours are the menu's, in transparent layers.
TEST_F(NatureTools, TheFlameIsTransparentLayersOfItsTwoColours) {
  std::string svg = stroke("flame-brush.js", "--set vFlameColor=0,0,1 --set vCoreColor=0,1,0", 100, 100, 400, 120, 3);
  EXPECT_GT(occurrences(svg, "fill=\"#0000ff\""), 10u);
  EXPECT_GT(occurrences(svg, "fill=\"#00ff00\""), 10u);
  EXPECT_EQ(occurrences(svg, "<path"), occurrences(svg, "fill-opacity="));
}

// The glow is kGlowLayers (6) bands under each bolt's beam and core: the same strike (the glow
// draws no random numbers) has four times the paths with glow as without.
TEST_F(NatureTools, TheLightningsGlowIsLayersUnderTheBeam) {
  std::string bare = stroke("lightning-brush.js", "--set iGlow=0", 200, 390, 260, 60, 40);
  std::string glowing = stroke("lightning-brush.js", "--set iGlow=60", 200, 390, 260, 60, 40);
  ASSERT_GT(occurrences(bare, "<path"), 0u);
  EXPECT_EQ(occurrences(glowing, "<path"), 4 * occurrences(bare, "<path"));
}

// More complexity, more forks (each fork is a module of its own).
TEST_F(NatureTools, ComplexityAddsForks) {
  size_t simple = occurrences(stroke("lightning-brush.js", "--set iComplexity=0", 200, 390, 260, 60, 40), "<g id=\"module-");
  size_t complex = occurrences(stroke("lightning-brush.js", "--set iComplexity=100", 200, 390, 260, 60, 40), "<g id=\"module-");
  EXPECT_GT(complex, 3 * simple);
}

// With Animation on, each step that grows the strike ends a timeline frame (a copy: the strike
// builds up frame by frame); without it there is no timeline, and --frames writes a frame a step.
TEST_F(NatureTools, TheLightningAnimationMakesATimelineFrameForEachStepThatGrows) {
  auto frames = [&](const std::string& animation) {
    fs::remove_all(dir_ / "frames");
    fs::create_directories(dir_ / "frames");
    stroke("lightning-brush.js", "--set iAnimation=" + animation + " --frames frames/f%03d.svg", 200, 390, 260, 60, 60);
    std::vector<std::string> out;
    for (int i = 1;; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "f%03d.svg", i);
      if (!fs::exists(dir_ / "frames" / name)) return out;
      out.push_back(readFile(dir_ / "frames" / name));
    }
  };
  std::vector<std::string> animated = frames("1"), perStep = frames("0");
  EXPECT_EQ(perStep.size(), 11u + 60u);  // 11 pointer events of one step each, 60 after
  ASSERT_GT(animated.size(), 8u);
  EXPECT_LT(animated.size(), perStep.size());
  for (size_t i = 1; i < animated.size(); ++i) {
    EXPECT_GT(occurrences(animated[i - 1], "<path"), 0u) << "frame " << i;
    EXPECT_GE(occurrences(animated[i], "<path"), occurrences(animated[i - 1], "<path")) << "frame " << i + 1;
  }
}

}  // namespace
}  // namespace deco::test
