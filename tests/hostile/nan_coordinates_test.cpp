// NaN and missing assets in the shipped tools (issue 13, host semantics): Flash's tools draw
// with NaN or undefined coordinates and Flash drops those shapes, so `deco run` drops the
// primitive with one warning naming the scriptal's file:line, instead of ending the run, and
// no output (SVG, OBJ) holds a NaN; a tool's art file missing beside it is an error naming the
// call, the name and the path it resolved to, at the scriptal's line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/cli_folder.h"
#include "../support/read_file.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

// A module drawing a circle, a line from NaN, a circle at an undefined x, a point under a rotation by
// undefined, a second circle and a triangle (the OBJ's surface), every step for three steps.
constexpr const char* kNaNTool = R"(var n = 0;
function Tool() {}
Tool.prototype.produce = function () { return ++n < 3 ? kCallAgain : kDontCallAgain; };
Tool.prototype.render = function (api) {
  api.Circle(new Vector2(0, 0), 1);
  api.Line(NaN, 0, 1, 1);
  api.Circle(this.x, 0, 0, 1);
  api.pushMatrix(); api.rotate(undefined); api.Circle(5); api.popMatrix();
  api.Circle(new Vector2(3, 0), 1);
  api.Polygon([new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(0, 1, 0)]);
};
Engine.addModule(new Tool);
)";

class NaNCoordinates : public test::CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    fs::create_directories(work() / "tool");
    write("tool/nan.js", kNaNTool);
  }
  static size_t occurrences(const std::string& text, const std::string& part) {
    size_t n = 0;
    for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
  }
  static std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
  }
};

TEST_F(NaNCoordinates, RunDropsThePrimitivesWithOneWarningAndWritesNoNaN) {
  for (const char* output : {"out.svg", "out.obj"}) {
    test::CliRun r = deco(std::string("run tool/nan.js -q -o ") + output);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(occurrences(r.err, "warning: "), 1u) << r.err;
    EXPECT_NE(r.err.find("warning: tool/nan.js:6:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("RenderAPI.Line: a coordinate is NaN, infinite or missing; dropped"), std::string::npos) << r.err;
    std::string text = lower(test::readFile(work() / output));
    EXPECT_EQ(text.find("nan"), std::string::npos) << output;
    EXPECT_EQ(text.find("inf"), std::string::npos) << output;
  }
  // The two finite circles, and neither the undefined one nor the one under rotate(undefined).
  EXPECT_EQ(occurrences(test::readFile(work() / "out.svg"), "<circle"), 2u) << test::readFile(work() / "out.svg");
}

TEST_F(NaNCoordinates, MissingAssetBesideTheToolNamesTheResolvedPathAndTheLine) {
  write("tool/brush.js", "var art = System.loadGeometry(\"svg/curve1.svg\");\n");
  test::CliRun r = deco("run tool/brush.js -q -o out.svg");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("tool/brush.js:1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Geometry.load(\"svg/curve1.svg\"): tool/svg/curve1.svg does not exist (a relative name is "
                       "resolved against the scriptal's folder)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(work() / "out.svg"));
  // With the art beside the tool, it loads.
  fs::create_directories(work() / "tool/svg");
  write("tool/svg/curve1.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 L10 10"/></svg>)");
  r = deco("run tool/brush.js -q -o out.svg");
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

}  // namespace
}  // namespace deco
