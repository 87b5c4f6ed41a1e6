// `deco run --view` and the outputs of a 3D scene as a user meets them: the view changes the
// shaded PNG, a bad view is named before anything runs, plan draws the 2D picture, and a machine
// without EGL gets a clear error and no file while SVG still works.
#include <gtest/gtest.h>

#include <filesystem>

#include "../support/cli_folder.h"
#include "image/image.h"
#include "../support/read_file.h"

namespace deco::test {
namespace {

// A tetrahedron, each face coloured.
constexpr const char* kTetrahedron = R"(function T() {}
T.prototype.produce = function () { return kDontCallAgain; };
T.prototype.render = function (api) {
  var a = new Vector3(1, 1, 1), b = new Vector3(-1, -1, 1), c = new Vector3(-1, 1, -1), d = new Vector3(1, -1, -1);
  api.Color(kFillColor, 0.9, 0.3, 0.2); api.Polygon([a, b, c]);
  api.Color(kFillColor, 0.2, 0.8, 0.3); api.Polygon([a, d, b]);
  api.Color(kFillColor, 0.2, 0.4, 0.9); api.Polygon([a, c, d]);
  api.Color(kFillColor, 0.9, 0.9, 0.2); api.Polygon([b, d, c]);
};
Engine.addModule(new T());
)";

class View3D : public CliFolder {};

TEST_F(View3D, TheViewChangesTheShadedPicture) {
  write("t.js", kTetrahedron);
  ASSERT_EQ(deco("run t.js -q --size 160x160 -o a.png").exitCode, 0);
  CliRun other = deco("run t.js -q --size 160x160 --view 200,-20 -o b.png");
  ASSERT_EQ(other.exitCode, 0) << other.err;
  std::string a = readFile(work() / "a.png"), b = readFile(work() / "b.png");
  EXPECT_NE(a, b);
  Image image = Image::decode(a, "a.png");
  EXPECT_EQ(image.width(), 160);
  EXPECT_EQ(image.at(80, 80).a, 1);  // the tetrahedron, in the middle
  EXPECT_EQ(image.at(0, 0).a, 0);
}

TEST_F(View3D, ABadViewIsNamedAndNothingRuns) {
  write("t.js", kTetrahedron);
  for (const char* bad : {"30,95", "north", "0,0,-1"}) {
    CliRun r = deco(std::string("run t.js -q --view ") + bad + " -o a.png");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(std::string("--view ") + bad + ":"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(work() / "a.png"));
  }
}

TEST_F(View3D, PlanDrawsThe2DPicture) {
  write("t.js", kTetrahedron);
  ASSERT_EQ(deco("run t.js -q --view plan -o plan.svg").exitCode, 0);
  ASSERT_EQ(deco("run t.js -q -o shaded.svg").exitCode, 0);
  std::string plan = readFile(work() / "plan.svg"), shaded = readFile(work() / "shaded.svg");
  EXPECT_NE(plan.find("#e64d33"), std::string::npos) << plan;   // the first fill colour as given
  EXPECT_EQ(shaded.find("#e64d33"), std::string::npos) << shaded;  // shaded by the light
}

// With both sides of --size the framebuffers are made on GlStart's thread while the scene is
// collected: its failure is the drawing's, as without it (exit 2, the message, no file).
TEST_F(View3D, WithoutEglThePngFailsClearlyAndSvgStillWorks) {
  write("t.js", kTetrahedron);
  const std::string noEgl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl-vendor.json";
  for (std::string size : {"", "--size 320x200 "}) {
    CliRun r = runDeco(work(), "run t.js -q " + size + "-o a.png", root_, 60, noEgl);
    EXPECT_EQ(r.exitCode, 2) << size;
    EXPECT_NE(r.err.find("shaded PNG output needs OpenGL ES 3 through EGL"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(".svg or .pdf"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(work() / "a.png"));
  }
  EXPECT_EQ(runDeco(work(), "run t.js -q -o a.svg", root_, 60, noEgl).exitCode, 0);
  EXPECT_EQ(runDeco(work(), "run t.js -q --view plan -o plan.png", root_, 60, noEgl).exitCode, 0);
}

// A size the early start cannot make is refused by the drawing, as before; one it can is drawn.
TEST_F(View3D, ASizedPngIsDrawnAtItsSizeOrRefusedWhenTooBig) {
  write("t.js", kTetrahedron);
  CliRun big = runDeco(work(), "run t.js -q --size 40000x40000 -o big.png", root_, 60);
  EXPECT_EQ(big.exitCode, 2) << big.err;  // too big, said as before, not made on the thread
  EXPECT_FALSE(std::filesystem::exists(work() / "big.png"));
  ASSERT_EQ(runDeco(work(), "run t.js -q --size 320x200 -o ok.png", root_, 60).exitCode, 0);
  Image ok = Image::decode(readFile(work() / "ok.png"), "ok.png");
  EXPECT_EQ(ok.width(), 320);
  EXPECT_EQ(ok.height(), 200);
}

}  // namespace
}  // namespace deco::test
