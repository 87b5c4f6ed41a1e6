// The animation tools of the tool library (scriptals/tools/fire.js, smoke.js, particles.js) and
// the 3D brush (3d-brush.js), run as a user runs them: `deco run … --events` with a hand-made
// events file, their timeline frames written with --frames, the SVGs read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "../support/deco_cli.h"
#include "../support/read_file.h"
#include "../support/test_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

const std::string kTools = std::string(DECO_SOURCE_DIR) + "/scriptals/tools/";

class AnimationTools : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = makeTestFolder(); }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `tool` with the events `events` (the JSON array's items) and `options`, the timeline
  // frames into frames/f%03d.svg; returns the frames' SVG texts in order.
  std::vector<std::string> frames(const std::string& tool, const std::string& events, const std::string& options = "") {
    std::ofstream(dir_ / "events.json") << R"({"deco-events": 1, "seed": 1, "events": [)" << events << "]}";
    fs::remove_all(dir_ / "frames");
    fs::create_directories(dir_ / "frames");
    CliRun run = runDeco(dir_, "run '" + kTools + tool + "' --events events.json " + options +
                                   " --quiet --frames frames/f%03d.svg -o last.svg", dir_);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir_ / "frames")) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<std::string> svgs;
    for (const fs::path& f : files) svgs.push_back(readFile(f));
    return svgs;
  }

  fs::path dir_;
};

// What a frame shows: its filled paths, circles and instances.
size_t drawn(const std::string& svg) {
  static const std::regex shape("<(path|circle|use) ");
  return std::distance(std::sregex_iterator(svg.begin(), svg.end(), shape), std::sregex_iterator());
}

// A click and enough steps for the whole animation; every frame of it shows the animation.
TEST_F(AnimationTools, EveryTimelineFrameIsNonEmpty) {
  for (const char* tool : {"fire.js", "smoke.js", "particles.js"}) {
    for (const char* ending : {"", "--set iEndAnimation=1"}) {
      std::string options = std::string(ending);
      if (std::string(tool) == "particles.js") options = ending[0] ? "--set iGeneration=5 --set iLifeSpan=8" : "";
      std::vector<std::string> svgs = frames(tool, R"({"type": "click", "x": 10, "y": 3, "steps": 90})", options);
      ASSERT_GT(svgs.size(), 4u) << tool << " " << options;
      for (size_t i = 0; i < svgs.size(); ++i) EXPECT_GT(drawn(svgs[i]), 0u) << tool << " " << options << ": frame " << i + 1;
    }
  }
}

// The fire burns for "Fire duration" frames, with or without its end animation, and a second
// fire lit while the first burns shares its frames.
TEST_F(AnimationTools, TheFireLastsTheMenusDuration) {
  const std::string click = R"({"type": "click", "x": 10, "y": 3, "steps": 80})";
  EXPECT_EQ(frames("fire.js", click, "--set iDuration=12").size(), 12u);
  EXPECT_EQ(frames("fire.js", click, "--set iDuration=25 --set iEndAnimation=1").size(), 25u);
  EXPECT_EQ(frames("fire.js", R"({"type": "click", "x": 5, "y": 3, "steps": 4}, )" + click, "--set iDuration=20").size(), 24u);
  std::vector<std::string> ending = frames("fire.js", click, "--set iDuration=30 --set iEndAnimation=1");
  ASSERT_EQ(ending.size(), 30u);
  EXPECT_LT(ending.back().size(), ending[14].size() * 3 / 4) << "the end animation burns the fire down";
}

// One object (Object 1 alone, no random scale): a stroke near the bottom, then one near the top.
// The far objects (the top stroke, drawn second) come first in the SVG and are smaller.
TEST_F(AnimationTools, The3DBrushDrawsFarSymbolsFirstAndSmaller) {
  std::string events = R"({"type": "enable", "index": 1, "enabled": false}, {"type": "enable", "index": 2, "enabled": false},
      {"type": "enable", "index": 3, "enabled": false})";
  for (double y : {2.0, 12.0}) {
    events += R"(, {"type": "pointerdown", "x": 3, "y": )" + std::to_string(y) + "}";
    for (int i = 1; i <= 10; ++i)
      events += R"(, {"type": "pointermove", "x": )" + std::to_string(3 + i) + R"(, "y": )" + std::to_string(y) + "}";
    events += R"(, {"type": "pointerup", "x": 13, "y": )" + std::to_string(y) + "}";
  }
  std::ofstream(dir_ / "events.json") << R"({"deco-events": 1, "seed": 1, "events": [)" << events << "]}";
  CliRun run = runDeco(dir_, "run '" + kTools + "3d-brush.js' --events events.json --set iRandomScale=0 --quiet -o brush.svg", dir_);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::string svg = readFile(dir_ / "brush.svg");
  static const std::regex use(R"re(<use href="#([^"]+)" transform="matrix\(([-0-9.e]+) [-0-9.e]+ [-0-9.e]+ [-0-9.e]+ [-0-9.e]+ ([-0-9.e]+)\)")re");
  std::vector<std::pair<double, double>> placed;  // (SVG y: larger is nearer, scale)
  std::set<std::string> symbols;
  for (auto m = std::sregex_iterator(svg.begin(), svg.end(), use); m != std::sregex_iterator(); ++m) {
    symbols.insert((*m)[1]);
    placed.push_back({std::stod((*m)[3]), std::stod((*m)[2])});
  }
  ASSERT_GT(placed.size(), 20u);
  EXPECT_EQ(symbols.size(), 1u) << "Object 1 alone";
  for (size_t i = 1; i < placed.size(); ++i) {
    EXPECT_GE(placed[i].first, placed[i - 1].first) << "object " << i << " is drawn after a nearer one";
    EXPECT_GE(placed[i].second, placed[i - 1].second - 1e-6) << "object " << i << " is smaller than a farther one";
  }
  EXPECT_GT(placed.back().second, 2 * placed.front().second) << "perspective: the near objects are much larger";
  run = runDeco(dir_, "run '" + kTools + "3d-brush.js' --events events.json --set iRandomScale=0 --set iPerspective=0 --quiet -o flat.svg", dir_);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::string flat = readFile(dir_ / "flat.svg");
  std::set<std::string> scales;
  for (auto m = std::sregex_iterator(flat.begin(), flat.end(), use); m != std::sregex_iterator(); ++m) scales.insert((*m)[2]);
  EXPECT_EQ(scales.size(), 1u) << "without perspective every object has one size";
}

// A replaced particle symbol is what the particles are drawn with.
TEST_F(AnimationTools, AReplacedParticleIsSprayed) {
  std::ofstream(dir_ / "square.svg") << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><rect width="10" height="10" fill="#123456"/></svg>)";
  std::vector<std::string> svgs = frames("particles.js", R"({"type": "symbol", "index": 0, "file": "square.svg"},
      {"type": "enable", "index": 1, "enabled": false}, {"type": "click", "x": 10, "y": 3, "steps": 10})");
  ASSERT_EQ(svgs.size(), 10u);
  EXPECT_NE(svgs.back().find("#123456"), std::string::npos);
  EXPECT_EQ(svgs.back().find("#f5b82e"), std::string::npos) << "the default star is gone";
}

}  // namespace
}  // namespace deco::test
