// The Wong ornament (scriptals/paper/wong.js, paper Section 9.1.3) run with the real `deco run`:
// from the `wong element KIND x y radius` lines it logs, every element lies in the scene, no two
// elements overlap, each is smaller than or as large as the one before (the largest empty circle
// only shrinks), and all four kinds of element appear. Its SVG is a golden case besides.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Element {
  std::string kind;
  double x, y, r;
};

TEST(WongOrnament, ElementsAreDisjointAndShrink) {
  fs::path dir = fs::temp_directory_path() / ("deco-wong-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path err = dir / "stderr", svg = dir / "wong.svg";
  std::string command = "'" DECO_BINARY "' run '" DECO_SOURCE_DIR "/scriptals/paper/wong.js' --set logElements=true -o '" + svg.string() +
                        "' 2>'" + err.string() + "' </dev/null";
  int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text.str();
  EXPECT_TRUE(fs::exists(svg));

  std::vector<Element> elements;
  std::string line;
  while (std::getline(text, line)) {
    size_t at = line.find("wong element ");
    if (at == std::string::npos) continue;
    std::istringstream words(line.substr(at + 13));
    Element e;
    ASSERT_TRUE(words >> e.kind >> e.x >> e.y >> e.r) << line;
    elements.push_back(e);
  }
  fs::remove_all(dir);

  ASSERT_GT(elements.size(), 30u);
  const double width = 800, height = 600, eps = 1e-5;  // the log's 6 decimals, and the search's precision
  std::set<std::string> kinds;
  for (size_t i = 0; i < elements.size(); ++i) {
    const Element& e = elements[i];
    kinds.insert(e.kind);
    EXPECT_GE(e.x - e.r, -eps) << i;
    EXPECT_GE(e.y - e.r, -eps) << i;
    EXPECT_LE(e.x + e.r, width + eps) << i;
    EXPECT_LE(e.y + e.r, height + eps) << i;
    if (i > 0) {
      EXPECT_LE(e.r, elements[i - 1].r + eps) << i;
    }
    for (size_t j = 0; j < i; ++j) {
      const Element& f = elements[j];
      EXPECT_GE(std::hypot(e.x - f.x, e.y - f.y), e.r + f.r - eps) << i << " overlaps " << j;
    }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"berry", "flower", "leaf", "tendril"}));
}

}  // namespace
