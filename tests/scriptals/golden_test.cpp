// Golden tests of the scriptal library (scriptals/): each case of tests/golden/cases.txt is run
// with the real `deco run` and its SVG compared byte for byte with tests/golden/NAME.svg. When
// an output changes on purpose (a scriptal was edited, the SVG writer changed), regenerate the
// goldens with scripts/update-goldens and review the diff.
//
// Also the property the paper claims in Section 9.1.1: the L-system scriptal (Listing 2,
// scriptals/paper/lsystem.js) draws the same tree as Listing 1 without its collision test
// (scriptals/paper/tree-unpruned.js) — at the same number of steps, the two SVGs contain the
// same line segments.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/read_file.h"

namespace {

namespace fs = std::filesystem;
using deco::test::readFile;

const fs::path kSource = DECO_SOURCE_DIR;
const fs::path kCasesFile = kSource / "tests" / "golden" / "cases.txt";

struct GoldenCase {
  std::string name;                  // tests/golden/NAME.svg, or NAME itself when it ends in .obj or .gltf
  std::string scriptal;              // relative to the repository root
  std::vector<std::string> options;  // passed before --quiet -o OUT
};

// For gtest's messages: the case as its line in the table.
void PrintTo(const GoldenCase& c, std::ostream* os) {
  *os << c.name << " " << c.scriptal;
  for (const auto& o : c.options) *os << " " << o;
}

// Reads tests/golden/cases.txt (format documented at its top). A missing table gives no cases;
// the test TableIsReadable reports it.
std::vector<GoldenCase> loadCases() {
  std::vector<GoldenCase> cases;
  std::ifstream in(kCasesFile);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    GoldenCase c;
    if (!(words >> c.name) || c.name[0] == '#') continue;
    words >> c.scriptal;
    for (std::string option; words >> option;) c.options.push_back(option);
    cases.push_back(c);
  }
  return cases;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A fresh directory for one test's outputs; removed by the test when it passes.
fs::path makeTempDir() {
  std::string pattern = (fs::temp_directory_path() / "deco-golden-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

struct RunResult {
  int exitCode = -1;
  std::string stderrText;
};

// deco run SCRIPTAL OPTIONS... --quiet -o OUTPUT, from the repository root, as
// scripts/update-goldens runs it.
RunResult runDeco(const std::string& scriptal, const std::vector<std::string>& options, const fs::path& output) {
  fs::path errors = output;
  errors += ".stderr";
  // Environment scriptals find the example library (examples/environments) through DECO_ENV_PATH.
  std::string command = "cd " + shellQuote(kSource.string()) + " && DECO_ENV_PATH=" +
                        shellQuote(DECO_EXAMPLE_ENV_DIR) + " " + shellQuote(DECO_BINARY) + " run " + shellQuote(scriptal);
  for (const auto& o : options) command += " " + shellQuote(o);
  command += " --quiet -o " + shellQuote(output.string()) + " 2>" + shellQuote(errors.string());
  int status = std::system(command.c_str());
  RunResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.stderrText = readFile(errors);
  return r;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A unified-diff-like excerpt: the block between the common prefix and the common suffix of
// the two texts' lines, with three lines of context, each side cut to `limit` lines.
std::string diffExcerpt(const std::string& expected, const std::string& actual, const std::string& expectedName,
                        const std::string& actualName, size_t limit = 12) {
  auto a = splitLines(expected), b = splitLines(actual);
  size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
  size_t suffix = 0;
  while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
         a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix])
    ++suffix;
  size_t context = 3, from = prefix > context ? prefix - context : 0;
  std::ostringstream out;
  out << "--- " << expectedName << " (" << a.size() << " lines)\n+++ " << actualName << " (" << b.size()
      << " lines)\n";
  out << "@@ -" << prefix + 1 << "," << a.size() - prefix - suffix << " +" << prefix + 1 << ","
      << b.size() - prefix - suffix << " @@\n";
  auto cut = [](const std::string& line) { return line.size() > 200 ? line.substr(0, 200) + "…" : line; };
  for (size_t i = from; i < prefix; ++i) out << " " << cut(a[i]) << "\n";
  auto side = [&](const std::vector<std::string>& lines, char mark) {
    size_t end = lines.size() - suffix, shown = 0;
    for (size_t i = prefix; i < end && shown < limit; ++i, ++shown) out << mark << cut(lines[i]) << "\n";
    if (end - prefix > limit) out << mark << " … (" << end - prefix - limit << " more lines)\n";
  };
  side(a, '-');
  side(b, '+');
  for (size_t i = 0; i < std::min(context, suffix); ++i) out << " " << cut(a[a.size() - suffix + i]) << "\n";
  return out.str();
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

// The golden's file name: NAME.svg, or NAME when it names a 3D format (the output's format too).
std::string goldenFile(const GoldenCase& c) {
  std::string ext = fs::path(c.name).extension().string();
  return ext == ".obj" || ext == ".gltf" ? c.name : c.name + ".svg";
}

TEST_P(Golden, MatchesGoldenSvg) {
  const GoldenCase& c = GetParam();
  fs::path golden = kSource / "tests" / "golden" / goldenFile(c);
  ASSERT_TRUE(fs::exists(kSource / c.scriptal)) << c.scriptal << " is listed in " << kCasesFile << " but missing";
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; create it with: scripts/update-goldens build/deco "
                                  << c.name;
  fs::path dir = makeTempDir(), output = dir / goldenFile(c);
  RunResult r = runDeco(c.scriptal, c.options, output);
  ASSERT_EQ(r.exitCode, 0) << "deco run " << c.scriptal << " failed:\n" << r.stderrText;
  std::string expected = readFile(golden), actual = readFile(output);
  if (expected == actual) {
    fs::remove_all(dir);
    return;
  }
  ADD_FAILURE() << "deco run " << c.scriptal << " no longer gives " << golden.lexically_relative(kSource).string()
                << "\n"
                << diffExcerpt(expected, actual, "tests/golden/" + goldenFile(c), output.string())
                << "The new output is kept in " << output.string()
                << ".\nIf the change is intended (the scriptal or the SVG writer changed), regenerate the goldens"
                << " and review the diff:\n  scripts/update-goldens build/deco " << c.name
                << "    # this case\n  scripts/update-goldens build/deco    # all cases";
}

std::string caseName(const ::testing::TestParamInfo<GoldenCase>& info) {
  std::string name = info.param.name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scriptals, Golden, ::testing::ValuesIn(loadCases()), caseName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Golden);

TEST(GoldenTable, TableIsReadable) {
  auto cases = loadCases();
  ASSERT_FALSE(cases.empty()) << kCasesFile << " is missing or lists no cases";
  std::set<std::string> names;
  for (const auto& c : cases) {
    EXPECT_FALSE(c.scriptal.empty()) << "case " << c.name << " names no scriptal";
    EXPECT_TRUE(names.insert(c.name).second) << "case " << c.name << " is listed twice";
  }
}

// Every scriptal of the library (scriptals/paper, api, 3d and tools *.js; not the helper files
// in lib/) has a golden case.
TEST(GoldenTable, EveryScriptalHasACase) {
  std::set<std::string> listed;
  for (const auto& c : loadCases()) listed.insert(c.scriptal);
  for (const char* folder : {"scriptals/paper", "scriptals/api", "scriptals/3d", "scriptals/tools"}) {
    ASSERT_TRUE(fs::is_directory(kSource / folder)) << folder;
    for (const auto& entry : fs::directory_iterator(kSource / folder)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".js") continue;
      std::string relative = entry.path().lexically_relative(kSource).string();
      EXPECT_TRUE(listed.count(relative)) << relative << " has no golden case in " << kCasesFile;
    }
  }
}

// --- Listing 2 draws the same tree as Listing 1 ---------------------------------------------

struct Segment {
  double x0, y0, x1, y1;
};

// The straight segments of an SVG's <path> elements (M, L and Z commands, absolute, as the SVG
// target writes them); any other element or command that draws is reported as an error.
std::vector<Segment> lineSegments(const std::string& svg, std::string& error) {
  std::vector<Segment> segments;
  if (svg.find("<circle") != std::string::npos || svg.find("<use") != std::string::npos)
    error = "the SVG has circles or instances, not only lines";
  static const std::regex path(R"(<path d="([^"]*)\")");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator(); ++it) {
    std::string d = (*it)[1];
    double startX = 0, startY = 0, x = 0, y = 0;
    char command = 0;
    size_t i = 0;
    while (i < d.size()) {
      char ch = d[i];
      if (ch == ' ' || ch == ',') {
        ++i;
        continue;
      }
      if (std::isalpha(static_cast<unsigned char>(ch))) {
        command = ch;
        ++i;
        if (command == 'Z') {
          segments.push_back({x, y, startX, startY});
          x = startX, y = startY;
        } else if (command != 'M' && command != 'L') {
          error = std::string("unexpected path command ") + command;
          return segments;
        }
        continue;
      }
      size_t used = 0;
      double px = std::stod(d.substr(i), &used);
      i += used;
      while (i < d.size() && (d[i] == ' ' || d[i] == ',')) ++i;
      double py = std::stod(d.substr(i), &used);
      i += used;
      if (command == 'M') {
        startX = x = px, startY = y = py;
        command = 'L';  // further pairs after M are line-tos
      } else {
        segments.push_back({x, y, px, py});
        x = px, y = py;
      }
    }
  }
  return segments;
}

bool near(const Segment& a, const Segment& b, double tolerance) {
  auto same = [&](double p, double q) { return std::abs(p - q) <= tolerance; };
  bool forward = same(a.x0, b.x0) && same(a.y0, b.y0) && same(a.x1, b.x1) && same(a.y1, b.y1);
  bool backward = same(a.x0, b.x1) && same(a.y0, b.y1) && same(a.x1, b.x0) && same(a.y1, b.y0);
  return forward || backward;
}

std::string describe(const Segment& s) {
  std::ostringstream out;
  out << "(" << s.x0 << ", " << s.y0 << ")–(" << s.x1 << ", " << s.y1 << ")";
  return out.str();
}

// The <svg ...> start tag: size and viewBox, i.e. the map from the scene to output pixels.
std::string svgHeader(const std::string& svg) {
  size_t start = svg.find("<svg"), end = svg.find('>', start);
  return start == std::string::npos ? "" : svg.substr(start, end - start);
}

class LsystemEqualsTree : public ::testing::TestWithParam<int> {};

// Both scriptals set the same scene window (setSceneBBox(-8, 8, -3, 9)) and run at the same
// size, so output pixels are the same affine image of world coordinates in both: comparing
// pixels compares world coordinates. The tolerance covers the writer's rounding (3 decimals).
TEST_P(LsystemEqualsTree, SameLineSegments) {
  int steps = GetParam();
  fs::path dir = makeTempDir();
  std::vector<std::string> options = {"--steps", std::to_string(steps)};
  RunResult tree = runDeco("scriptals/paper/tree-unpruned.js", options, dir / "tree.svg");
  ASSERT_EQ(tree.exitCode, 0) << tree.stderrText;
  RunResult lsystem = runDeco("scriptals/paper/lsystem.js", options, dir / "lsystem.svg");
  ASSERT_EQ(lsystem.exitCode, 0) << lsystem.stderrText;
  std::string treeSvg = readFile(dir / "tree.svg"), lsystemSvg = readFile(dir / "lsystem.svg");
  ASSERT_EQ(svgHeader(treeSvg), svgHeader(lsystemSvg)) << "the two outputs map the scene differently";

  std::string treeError, lsystemError;
  auto a = lineSegments(treeSvg, treeError), b = lineSegments(lsystemSvg, lsystemError);
  ASSERT_EQ(treeError, "") << "tree.js";
  ASSERT_EQ(lsystemError, "") << "lsystem.js";
  // Listing 1 after N steps: a trunk and N generations of forks, 2^(N+1) - 1 lines.
  EXPECT_EQ(a.size(), (size_t{2} << steps) - 1) << "tree.js";
  ASSERT_EQ(a.size(), b.size()) << "tree.js and lsystem.js draw different numbers of lines";

  // Multiset equality: every tree segment matches a distinct L-system segment.
  const double tolerance = 0.01;  // output pixels
  std::vector<bool> used(b.size(), false);
  int unmatched = 0;
  for (const Segment& s : a) {
    size_t j = 0;
    while (j < b.size() && (used[j] || !near(s, b[j], tolerance))) ++j;
    if (j < b.size()) {
      used[j] = true;
    } else if (++unmatched <= 5) {
      ADD_FAILURE() << "tree.js segment " << describe(s) << " is not drawn by lsystem.js";
    }
  }
  EXPECT_EQ(unmatched, 0) << "segments of tree.js missing from lsystem.js at --steps " << steps;
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(PaperListings, LsystemEqualsTree, ::testing::Values(0, 1, 2, 5, 8),
                         [](const ::testing::TestParamInfo<int>& info) { return "steps" + std::to_string(info.param); });

// --- Section 6.2: delayed queries resolve colliding siblings fairly ----------------------------

// How many of an SVG's segments have no mirror image about the vertical centre line.
int unmirrored(const std::vector<Segment>& segments, double width) {
  int missing = 0;
  for (const Segment& s : segments) {
    Segment m{width - s.x0, s.y0, width - s.x1, s.y1};
    if (std::none_of(segments.begin(), segments.end(), [&](const Segment& t) { return near(m, t, 0.01); })) ++missing;
  }
  return missing;
}

// scriptals/env/delayed-collision.js grows two mirror-image trees that ask by delayedQuery:
// every line is judged on the same state, so the picture stays a mirror image. The same
// scriptal asking with collides() one module after another favours the tree asked first.
TEST(DelayedCollision, DelayedQueriesAreFairPlainQueriesFavourTheFirst) {
  fs::path dir = makeTempDir();
  RunResult delayed = runDeco("scriptals/env/delayed-collision.js", {}, dir / "delayed.svg");
  ASSERT_EQ(delayed.exitCode, 0) << delayed.stderrText;
  std::ofstream(dir / "plain.js") << "Engine.evalFile(" << std::quoted((kSource / "scriptals/env/delayed-collision.js").string()) << ")\n"
      "ModuleLine.prototype.environmentCollision = function (engine, environment) {\n"
      "  this.render(environment)\n"
      "  if (environment.collides()) engine.removeModule(this)\n"
      "  return kDontCallAgain\n"
      "}\n"
      "EnvironmentCollision.commonQuery = function (module, engine) {\n"
      "  module.render(this, 1)\n"
      "  if (this.collides(module)) engine.removeModule(module)\n"
      "  return kDontCallAgain\n"
      "}\n"
      "Engine.clearModules()\n"
      "Engine.addModule(new ModuleLine(left, [-25, 35]))\n"
      "Engine.addModule(new MirrorLine(right, [25, -35]))\n";
  RunResult plain = runDeco((dir / "plain.js").string(), {}, dir / "plain.svg");
  ASSERT_EQ(plain.exitCode, 0) << plain.stderrText;
  std::string error;
  auto fair = lineSegments(readFile(dir / "delayed.svg"), error);
  ASSERT_EQ(error, "");
  auto first = lineSegments(readFile(dir / "plain.svg"), error);
  ASSERT_EQ(error, "");
  ASSERT_GT(fair.size(), 100u);
  EXPECT_EQ(unmirrored(fair, 800), 0);
  EXPECT_GT(unmirrored(first, 800), 10);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
