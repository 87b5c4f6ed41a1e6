// Golden tests of the pattern scriptals (scriptals/patterns/): each case of
// tests/golden/patterns/cases.txt is filled with the real `deco fill` and compared with
// tests/golden/patterns/NAME.png by PSNR over the 8-bit RGBA samples, which must be at least
// 40 dB (identical images: infinite). Each case is also filled twice to check that the bytes
// repeat. When a picture changes on purpose, regenerate with scripts/update-pattern-goldens and
// look at the result.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../support/read_file.h"
#include "image/image.h"

namespace {

namespace fs = std::filesystem;
using deco::Image;
using deco::test::readFile;

const fs::path kSource = DECO_SOURCE_DIR;
const fs::path kCasesFile = kSource / "tests" / "golden" / "patterns" / "cases.txt";

struct PatternCase {
  std::string name, scriptal, pattern, size;
  std::vector<std::string> options;
};
void PrintTo(const PatternCase& c, std::ostream* os) { *os << c.name << " " << c.scriptal; }

std::vector<PatternCase> loadCases() {
  std::vector<PatternCase> cases;
  std::ifstream in(kCasesFile);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    PatternCase c;
    if (!(words >> c.name) || c.name[0] == '#') continue;
    words >> c.scriptal >> c.pattern >> c.size;
    for (std::string option; words >> option;) c.options.push_back(option);
    cases.push_back(c);
  }
  return cases;
}

// Peak signal-to-noise ratio in dB of two images of the same size, over their 8-bit straight
// RGBA samples (as the PNGs store them); infinity when they are equal.
double psnr(const Image& a, const Image& b) {
  auto sample = [](const deco::Rgba& p, int c) {
    float v = c == 3 ? p.a : p.a > 0 ? (c == 0 ? p.r : c == 1 ? p.g : p.b) / p.a : 0.0f;
    return std::lround(v * 255.0f);
  };
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < 4; ++c) {
        double d = static_cast<double>(sample(a.at(x, y), c) - sample(b.at(x, y), c));
        sum += d * d;
      }
  double mse = sum / (4.0 * a.width() * a.height());
  return mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / mse);
}

TEST(PatternPsnr, MeasuresTheDifference) {
  Image a(4, 4), b(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) a.at(x, y) = b.at(x, y) = {0.5f, 0.5f, 0.5f, 1};
  EXPECT_TRUE(std::isinf(psnr(a, b)));
  b.at(0, 0) = {1, 1, 1, 1};  // three samples off by 127 or 128 out of 64
  double expected = 10 * std::log10(255.0 * 255.0 / ((127.0 * 127 + 2 * 127.0 * 127) / 64));
  EXPECT_NEAR(psnr(a, b), expected, 0.1);
  EXPECT_LT(psnr(a, b), 40);
}

class PatternGolden : public ::testing::TestWithParam<PatternCase> {
 protected:
  fs::path fill(const std::string& tag) {
    const PatternCase& c = GetParam();
    fs::path out = fs::temp_directory_path() / ("deco-pattern-" + c.name + "-" + tag + "-" + std::to_string(::getpid()) + ".png");
    std::string command = "cd '" + kSource.string() + "' && '" DECO_BINARY "' fill " + c.scriptal + " --pattern " +
                          c.pattern + " --size " + c.size;
    for (const auto& o : c.options) command += " '" + o + "'";
    command += " --quiet -o '" + out.string() + "'";
    int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
    outputs_.push_back(out);
    return out;
  }
  void TearDown() override {
    for (const auto& p : outputs_) fs::remove(p);
  }
  std::vector<fs::path> outputs_;
};

TEST_P(PatternGolden, MatchesWithinFortyDecibels) {
  fs::path golden = kSource / "tests" / "golden" / "patterns" / (GetParam().name + ".png");
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run scripts/update-pattern-goldens";
  fs::path out = fill("a");
  Image actual = Image::load(out), expected = Image::load(golden);
  ASSERT_EQ(actual.width(), expected.width());
  ASSERT_EQ(actual.height(), expected.height());
  EXPECT_GE(psnr(actual, expected), 40.0) << out;
  EXPECT_EQ(readFile(out), readFile(fill("b"))) << "the same fill twice gave other bytes";
  // Not blank: a broken placement could otherwise match a nearly empty golden.
  double coverage = 0;
  for (int y = 0; y < actual.height(); ++y)
    for (int x = 0; x < actual.width(); ++x) coverage += actual.at(x, y).a;
  EXPECT_GT(coverage / (actual.width() * actual.height()), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Cases, PatternGolden, ::testing::ValuesIn(loadCases()),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(PatternGoldenTable, ListsEveryPatternScriptal) {
  std::vector<PatternCase> cases = loadCases();
  ASSERT_FALSE(cases.empty()) << kCasesFile;
  for (const auto& entry : fs::directory_iterator(kSource / "scriptals" / "patterns")) {
    if (entry.path().extension() != ".js") continue;
    std::string rel = "scriptals/patterns/" + entry.path().filename().string();
    bool listed = false;
    for (const auto& c : cases) listed = listed || c.scriptal == rel;
    EXPECT_TRUE(listed) << rel << " has no golden case";
  }
}

}  // namespace
