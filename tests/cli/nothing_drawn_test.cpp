// An output that would hold nothing (apps/deco/main.cpp checkSomethingDrawn): a Flash-style tool
// (an initial object) run without --events, and a mesh format for a scene of lines, are refused
// with the reason — exit 2, no file — instead of writing an empty file without a word.
#include <gtest/gtest.h>

#include <filesystem>

#include "../support/cli_folder.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

class NothingDrawn : public CliFolder {
 protected:
  std::string scriptal(const std::string& path) const { return "'" + std::string(DECO_SOURCE_DIR) + "/" + path + "'"; }
  bool exists(const std::string& name) const { return fs::exists(work() / name); }
  bool empty() const { return fs::is_empty(work()); }
};

TEST_F(NothingDrawn, AToolThatWaitsForInputAsksForEvents) {
  CliRun r = deco("run " + scriptal("scriptals/tools/flower-brush.js") + " -o brush.svg");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("deco: brush.svg: nothing was drawn"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("give --events"), std::string::npos) << r.err;
  EXPECT_TRUE(empty());
  // With its events it draws.
  r = deco("run " + scriptal("scriptals/tools/flower-brush.js") + " --events " +
           scriptal("scriptals/tools/events/flower-brush.json") + " -o brush.svg");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(exists("brush.svg"));
}

TEST_F(NothingDrawn, LinesAreNoMesh) {
  for (const char* output : {"tree.obj", "tree.gltf", "tree.glb"}) {
    CliRun r = deco("run " + scriptal("scriptals/paper/tree.js") + " -o " + output);
    EXPECT_EQ(r.exitCode, 2) << output << ": " << r.err;
    EXPECT_NE(r.err.find(std::string(output) + ": nothing to write"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("holds polygons and meshes, and the scriptal drew none"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(empty());
}

}  // namespace
}  // namespace deco::test
