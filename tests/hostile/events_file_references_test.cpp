// Issue 12: an events file is input from anywhere, like a scriptal. The files its "shapes" and
// "symbol" events name are read from the events file's own folder and never from outside it: an
// absolute path, `../` or a link that leads out is refused with a message naming the field and
// the path, exit code 2, and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/deco_cli.h"
#include "../support/test_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

constexpr const char* kShape = R"(<svg xmlns="http://www.w3.org/2000/svg"><rect width="10" height="10"/></svg>)";

class EventsFileReferences : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::makeTestFolder();
    fs::create_directories(work());
    fs::create_directories(root_ / "secret");
    std::ofstream(root_ / "secret" / "outside.svg") << kShape;
    std::ofstream(work() / "inside.svg") << kShape;
    fs::create_symlink(root_ / "secret" / "outside.svg", work() / "link.svg");
    std::ofstream(work() / "tool.js") << "Engine.setSceneBBox(0, 10, 0, 10);\nRenderAPI.Line();\n";
  }
  fs::path work() const { return root_ / "work"; }
  test::CliRun replay(const std::string& file) {
    std::ofstream(work() / "events.json")
        << R"({"deco-events": 1, "seed": 1, "events": [{"type": "shapes", "file": ")" << file << R"("}]})";
    return test::runDeco(work(), "run tool.js --events events.json -o out.svg -q", root_, 60);
  }
  fs::path root_;
};

TEST_F(EventsFileReferences, AFileBesideTheEventsFileIsRead) {
  test::CliRun r = replay("inside.svg");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(work() / "out.svg"));
}

TEST_F(EventsFileReferences, AFileOutsideItsFolderIsRefused) {
  for (std::string file : {std::string("../secret/outside.svg"), (root_ / "secret" / "outside.svg").string(),
                           std::string("link.svg")}) {
    test::CliRun r = replay(file);
    EXPECT_EQ(r.exitCode, 2) << file << "\n" << r.err;
    EXPECT_NE(r.err.find("\"file\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("outside.svg"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work() / "out.svg")) << file;
  }
}

}  // namespace
}  // namespace deco
