// The brush tools of the tool library (scriptals/tools: symmetry-brush.js, flower-brush.js,
// decorated-brush.js, building-brush.js): what their menus, handles and replaceable symbols do
// to the picture. Each case replays a small hand-made events file with `deco run … -o out.svg`
// and counts or measures the SVG's elements.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../support/deco_cli.h"
#include "../support/occurrences.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

// A stroke through `points` (scene units), as events.
std::string stroke(const std::vector<std::pair<double, double>>& points) {
  std::ostringstream out;
  for (size_t i = 0; i < points.size(); ++i)
    out << (i ? ", " : "") << R"({"type": ")" << (i == 0 ? "pointerdown" : i + 1 == points.size() ? "pointerup" : "pointermove")
        << R"(", "x": )" << points[i].first << R"(, "y": )" << points[i].second << "}";
  return out.str();
}

// A square symbol filled with pure green (#00ff00), as a `symbol` event for exposed symbol `index`.
std::string greenSquare(int index) {
  return R"({"type": "symbol", "index": )" + std::to_string(index) +
         R"(, "svg": "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'><rect width='10' height='10' fill='#00ff00'/></svg>"})";
}

class BrushTools : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = makeTestFolder(); }
  void TearDown() override { fs::remove_all(dir_); }

  // The SVG of scriptals/tools/TOOL replaying `events` (comma-separated event objects).
  std::string run(const std::string& tool, const std::string& events, const std::string& options = "") {
    std::ofstream(dir_ / "events.json") << R"({"deco-events": 1, "events": [)" << events << "]}";
    CliRun r = runDeco(dir_, "run '" + std::string(DECO_SOURCE_DIR) + "/scriptals/tools/" + tool + "' --events events.json " +
                                 options + " --quiet -o out.svg",
                       dir_);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir_ / "out.svg");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  fs::path dir_;
};

// ---- symmetry brush ----

// A stroke away from the handles (centre (0, 0), axis handle (0, 3)): its stamps are one
// instance, drawn once per element of the symmetry the menu chose (a grid's rows are nested in
// the instance, its columns are the uses). The paths drawn: uses × the instance's paths.
const std::string kSymmetryStroke = stroke({{0.5, -1}, {1.5, -1.5}, {2.5, -2}, {3.5, -2.5}});
size_t drawnPaths(const std::string& svg) { return occurrences(svg, "<use ") * occurrences(svg, "<path "); }

TEST_F(BrushTools, TheSymmetryMenuSetsTheCopies) {
  std::string three = run("symmetry-brush.js", kSymmetryStroke, "--set iCopies=3");
  EXPECT_EQ(occurrences(three, "<use "), 3u);
  EXPECT_EQ(occurrences(run("symmetry-brush.js", kSymmetryStroke, "--set iCopies=7"), "<use "), 7u);
  EXPECT_EQ(occurrences(run("symmetry-brush.js", kSymmetryStroke, "--set iType=Reflect\\ across\\ line"), "<use "), 2u);
  EXPECT_EQ(occurrences(run("symmetry-brush.js", kSymmetryStroke, "--set iType=Reflect\\ across\\ point"), "<use "), 2u);
  std::string grid = run("symmetry-brush.js", kSymmetryStroke, "--set iType=Grid\\ translation --set iCopies=3");
  ASSERT_GT(drawnPaths(three), 0u);
  EXPECT_EQ(drawnPaths(grid), 3 * drawnPaths(three));  // 3 × 3 copies
}

// The copies handle of Rotate around sits on the first copy's axis, 360°/6 round from the axis
// (heading -60°, 2.1 from the centre): turned to -45° it makes 8 copies; undone, 6 again.
TEST_F(BrushTools, DraggingTheCopiesHandleSetsTheCopies) {
  const std::string drag = stroke({{-1.8187, 1.05}, {-1.7, 1.2}, {-1.6, 1.35}, {-1.4849, 1.4849}});
  EXPECT_EQ(occurrences(run("symmetry-brush.js", drag + ", " + kSymmetryStroke), "<use "), 8u);
  EXPECT_EQ(occurrences(run("symmetry-brush.js", drag + R"(, {"type": "undo"}, )" + kSymmetryStroke), "<use "), 6u);
}

TEST_F(BrushTools, AReplacedSymmetrySymbolIsStamped) {
  EXPECT_EQ(occurrences(run("symmetry-brush.js", kSymmetryStroke), "#00ff00"), 0u);
  EXPECT_GT(occurrences(run("symmetry-brush.js", greenSquare(0) + ", " + kSymmetryStroke), "#00ff00"), 0u);
}

// ---- flower brush ----

const std::string kBranch = stroke({{2, 7}, {4, 7.5}, {6, 7}, {8, 7.5}, {10, 7}, {12, 7.5}});

TEST_F(BrushTools, LeafDensityAndTheBranchCheckboxChangeTheFlowerBrush) {
  const std::string colours = "--set vLeafColor=0,1,0 --set vBranchColor=1,0,1 ";
  EXPECT_EQ(occurrences(run("flower-brush.js", kBranch, colours + "--set iLeafDensity=0"), "#00ff00"), 0u);
  size_t leaves = occurrences(run("flower-brush.js", kBranch, colours + "--set iLeafDensity=100"), "#00ff00");
  EXPECT_GE(leaves, 30u);  // a leaf at each of the ~33 pieces, more on the shoots
  EXPECT_GT(occurrences(run("flower-brush.js", kBranch, colours), "#ff00ff"), 0u);
  EXPECT_EQ(occurrences(run("flower-brush.js", kBranch, colours + "--set iBranch=0"), "#ff00ff"), 0u);
}

// Symbol 1 is the leaf: replaced, the user's square is drawn where the tinted leaves were.
TEST_F(BrushTools, AReplacedLeafIsDrawnInsteadOfTheDefault) {
  std::string plain = run("flower-brush.js", kBranch, "--set vLeafColor=0,0,1 --set iLeafDensity=100");
  std::string replaced = run("flower-brush.js", greenSquare(1) + ", " + kBranch, "--set vLeafColor=0,0,1 --set iLeafDensity=100");
  EXPECT_GT(occurrences(plain, "#0000ff"), 0u);
  EXPECT_EQ(occurrences(plain, "#00ff00"), 0u);
  EXPECT_EQ(occurrences(replaced, "#0000ff"), 0u);
  EXPECT_GT(occurrences(replaced, "#00ff00"), 0u);
}

TEST_F(BrushTools, EachFlowerTypeHasItsOwnDrawings) {
  std::vector<std::string> pictures;
  for (const char* type : {"Garden\\ flower", "Rose", "Poinsettia", "Berry"})
    pictures.push_back(run("flower-brush.js", kBranch, std::string("--set iType=") + type));
  for (size_t i = 0; i < pictures.size(); ++i)
    for (size_t j = i + 1; j < pictures.size(); ++j) EXPECT_NE(pictures[i], pictures[j]) << i << " " << j;
}

// ---- decorated brush ----

// A straight stroke 10 units long at y = 7.
const std::string kStraight = stroke({{2, 7}, {4.5, 7}, {7, 7}, {9.5, 7}, {12, 7}});

// One module (an SVG group) per repeat: the pattern size is the length of one.
TEST_F(BrushTools, PatternSizeIsTheLengthOfARepeat) {
  EXPECT_EQ(occurrences(run("decorated-brush.js", kStraight, "--set fSize=1"), "<g id=\"module-"), 10u);
  EXPECT_EQ(occurrences(run("decorated-brush.js", kStraight, "--set fSize=2"), "<g id=\"module-"), 5u);
}

// Every decoration is bent along the stroke within its width: the scene (0…20 × 0…15) is drawn at
// 40 px a unit, so y = 7 is pixel row 320 and a width of 0.5 units ±10 px (the outline adds ~1).
TEST_F(BrushTools, EveryDecorationStaysOnTheStrokeWithinItsWidth) {
  for (int decoration = 1; decoration <= 8; ++decoration) {
    std::string svg = run("decorated-brush.js", kStraight, "--set fWidth=0.5 --set iDecoration=" + std::to_string(decoration));
    double lo = 1e9, hi = -1e9, left = 1e9, right = -1e9;
    std::regex path(R"re(d="([^"]*)")re"), number(R"(-?[0-9.]+)");
    for (auto p = std::sregex_iterator(svg.begin(), svg.end(), path); p != std::sregex_iterator(); ++p) {
      std::string d = (*p)[1];
      std::vector<double> xy;
      for (auto n = std::sregex_iterator(d.begin(), d.end(), number); n != std::sregex_iterator(); ++n) xy.push_back(std::stod(n->str()));
      for (size_t i = 0; i + 1 < xy.size(); i += 2) {
        left = std::min(left, xy[i]), right = std::max(right, xy[i]);
        lo = std::min(lo, xy[i + 1]), hi = std::max(hi, xy[i + 1]);
      }
    }
    SCOPED_TRACE("decoration " + std::to_string(decoration));
    EXPECT_GE(lo, 320 - 11);
    EXPECT_LE(hi, 320 + 11);
    EXPECT_GT(hi - lo, 5);  // it has a width
    EXPECT_GE(left, 80 - 1);
    EXPECT_LE(right, 480 + 1);
    EXPECT_GT(right - left, 0.9 * 400);
  }
}

// ---- building brush ----

// Dragged up from y = 2 by `height`: an office block 4 units wide has floors of 0.6.
std::string drag(double height) { return stroke({{20, 2}, {20, 2 + height / 2}, {20, 2 + height}}); }

// A module per floor, then the roof: 16 floors fit in 10 units, 33 in 20.
TEST_F(BrushTools, TheDragHeightIsTheBuildingsHeight) {
  const std::string office = "--set iType=Office\\ block --set fSize=4";
  EXPECT_EQ(occurrences(run("building-brush.js", drag(10), office), "<g id=\"module-"), 16u + 1);
  EXPECT_EQ(occurrences(run("building-brush.js", drag(20), office), "<g id=\"module-"), 33u + 1);
}

// Every window lit (#ffdb73): a row of `iColumns` on each floor, less the entrance.
TEST_F(BrushTools, WindowsAcrossSetsTheWindowGrid) {
  const std::string office = "--set iType=Office\\ block --set fSize=4 --set iLights=100 ";
  EXPECT_EQ(occurrences(run("building-brush.js", drag(10), office + "--set iColumns=3"), "fill=\"#ffdb73\""), 3u * 16 - 1);
  EXPECT_EQ(occurrences(run("building-brush.js", drag(10), office + "--set iColumns=6"), "fill=\"#ffdb73\""), 6u * 16 - 1);
}

TEST_F(BrushTools, AReplacedWindowIsInEveryFrame) {
  std::string svg = run("building-brush.js", greenSquare(0) + ", " + drag(10), "--set iType=Office\\ block --set fSize=4 --set iColumns=3");
  EXPECT_EQ(occurrences(svg, "fill=\"#00ff00\""), 3u * 16 - 1);
}

}  // namespace
}  // namespace deco::test
