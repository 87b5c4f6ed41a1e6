// --strict of deco run, deco check and deco fill (ModelOptions::strict): a NaN, infinite or
// missing coordinate ends the run with the scriptal's error at its line (exit 1, no output),
// as before issue 13; without it the primitive is dropped with one warning.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "image/image.h"
#include "../support/cli_folder.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

class Strict : public test::CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    // Drawn by the top level: deco check runs it too.
    write("nan.js", "RenderAPI.Circle(1);\nRenderAPI.Line(0, 0, undefined, 1);\n");
    write("fill.js", "RenderAPI.getParameter(kpsPattern).render(RenderAPI);\nRenderAPI.Line(0, 0, undefined, 1);\n");
    Image white(1, 1);
    white.at(0, 0) = {1, 1, 1, 1};
    white.save(work() / "white.png");
  }

  // Without --strict: success, one warning at file:2; with it: exit 1 naming file:2, no output.
  void expectStrictness(const std::string& args, const std::string& file, const std::string& output) {
    test::CliRun r = deco(args);
    EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("warning: " + file + ":2:"), std::string::npos) << args << "\n" << r.err;
    if (!output.empty()) EXPECT_TRUE(fs::exists(work() / output)) << args;
    if (!output.empty()) fs::remove(work() / output);
    r = deco(args + " --strict");
    EXPECT_EQ(r.exitCode, 1) << args << " --strict\n" << r.err;
    EXPECT_NE(r.err.find(file + ":2:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("TypeError: RenderAPI.Line: a coordinate is NaN, infinite or missing"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("warning: "), std::string::npos) << r.err;
    if (!output.empty()) EXPECT_FALSE(fs::exists(work() / output)) << args << " --strict";
  }
};

TEST_F(Strict, RunCheckAndFillKeepTheErrorForAuthorsWhoWantIt) {
  expectStrictness("run nan.js -q -o out.svg", "nan.js", "out.svg");
  expectStrictness("check nan.js", "nan.js", "");
  expectStrictness("fill fill.js -q --pattern white.png --size 4x4 -o out.png", "fill.js", "out.png");
}

}  // namespace
}  // namespace deco
