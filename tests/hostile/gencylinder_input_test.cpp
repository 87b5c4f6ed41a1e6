// Bad 3D input through `deco run` (issue 14): a light index beyond the last, profiles of
// different counts, a contour of zero length and a NaN frame end (or, for the NaN, pass) with a
// message naming the scriptal's line, the call and the rule — exit code 1 and no output file
// (neither the OBJ nor its MTL) for an error — and never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/cli_folder.h"
#include "../support/read_file.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

class GenCylinderInput : public test::CliFolder {
 protected:
  // A module whose render sets a material and runs `body` (api is its RenderAPI).
  test::CliRun run(const std::string& body, const std::string& output = "out.obj") {
    write("bad.js", "function M() {}\n"
                    "M.prototype.produce = function () { return kDontCallAgain }\n"
                    "M.prototype.render = function (api) {\n"
                    "  api.setMaterial(kFront, new Material())\n"
                    "  var p1 = new GenCylPoint(), f = new Frame3(); f.setPosition(0, 1, 0); var p2 = new GenCylPoint(f)\n" +
                        body + "\n}\nEngine.addModule(new M())\n");
    return deco("run bad.js -q -o " + output);
  }
  void expectFailure(const test::CliRun& r, const std::string& message) {
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("bad.js:6:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work() / "out.obj"));
    EXPECT_FALSE(fs::exists(work() / "out.mtl"));
  }
};

TEST_F(GenCylinderInput, ALightIndexBeyondTheLast) {
  expectFailure(run("  api.setLight(8, new Light())"), "RenderAPI.setLight: light index 8 is out of range (0 to 7)");
}

TEST_F(GenCylinderInput, ProfilesOfDifferentCounts) {
  expectFailure(run("  var a = new Curve(); a.addLine(new Vector2(1, 0), new Vector2(1, 1)); a.setNumSegments(3); "
                    "var b = new Curve(); b.addLine(new Vector2(1, 0), new Vector2(1, 1)); p1.addProfile(a, 0); "
                    "p1.addProfile(b, 1); api.genCylinder(p1, p2)"),
                "RenderAPI.genCylinder: the profiles have 3 and 16 segments");
}

TEST_F(GenCylinderInput, AContourOfZeroLength) {
  expectFailure(run("  var c = new Curve(); c.addLine(new Vector2(0, 0), new Vector2(0, 0)); p1.setContour(c); "
                    "api.genCylinder(p1, p2)"),
                "RenderAPI.genCylinder: the contour of the first control point has zero length");
}

TEST_F(GenCylinderInput, ANaNFrameIsDroppedAndTheRestWritten) {
  test::CliRun r = run("  f.setPosition(NaN, 0, 0); api.genCylinder(p1, new GenCylPoint(f)); api.genCylinder(p1, p2)");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("bad.js:6:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("RenderAPI.genCylinder: a coordinate is NaN, infinite or missing; dropped"), std::string::npos)
      << r.err;
  std::string obj = test::readFile(work() / "out.obj");
  EXPECT_EQ(obj.rfind("# OpenDeco OBJ export: 272 vertices, 512 faces\nmtllib out.mtl\n", 0), 0u) << obj.substr(0, 200);
  EXPECT_TRUE(fs::exists(work() / "out.mtl"));
  // With --strict the NaN is an error.
  r = deco("run bad.js -q --strict -o strict.obj");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_FALSE(fs::exists(work() / "strict.obj"));
}

}  // namespace
}  // namespace deco
