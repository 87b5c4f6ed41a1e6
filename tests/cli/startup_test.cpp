// Issue 16, start-up: a run loads only the libraries its output needs. EGL and OpenGL ES are
// opened for a shaded PNG only (render/gl_functions.h), so a 2D run never maps them; the dynamic
// loader's own log (LD_DEBUG=files) says which libraries a process opened.
#include <gtest/gtest.h>

#include <string>

#include "../support/cli_folder.h"

namespace deco::test {
namespace {

constexpr const char* kLine = "function L() {}\nL.prototype.render = function (api) { api.Line(0, 0, 0, 1); };\n"
                              "Engine.addModule(new L());\n";
// A tetrahedron: 3D, so its .png is shaded through EGL.
constexpr const char* kTetrahedron = R"(function T() {}
T.prototype.render = function (api) {
  var a = new Vector3(1, 1, 1), b = new Vector3(-1, -1, 1), c = new Vector3(-1, 1, -1), d = new Vector3(1, -1, -1);
  api.Polygon([a, b, c]); api.Polygon([a, d, b]); api.Polygon([a, c, d]); api.Polygon([b, d, c]);
};
Engine.addModule(new T());
)";

class StartUp : public CliFolder {
 protected:
  // The libraries the run's dynamic loader opened (its LD_DEBUG=files log).
  CliRun tracedRun(const std::string& args) { return runDeco(work(), args, root_, 120, "LD_DEBUG=files"); }
  static bool opened(const CliRun& r, const std::string& library) {
    return r.err.find("file=" + library) != std::string::npos;
  }
};

TEST_F(StartUp, A2DRunOpensNeitherEglNorOpenGlEs) {
  write("line.js", kLine);
  CliRun svg = tracedRun("run line.js -q -o line.svg");
  ASSERT_EQ(svg.exitCode, 0) << svg.err;
  ASSERT_TRUE(opened(svg, "libjavascriptcoregtk-4.1.so.0")) << "LD_DEBUG=files logs every library: " << svg.err;
  EXPECT_FALSE(opened(svg, "libEGL.so.1"));
  EXPECT_FALSE(opened(svg, "libGLESv2.so.2"));
  CliRun png = tracedRun("run line.js -q -o line.png");
  ASSERT_EQ(png.exitCode, 0) << png.err;
  EXPECT_FALSE(opened(png, "libEGL.so.1")) << "a 2D PNG is drawn by Cairo";
}

TEST_F(StartUp, AShadedPngOpensThemWhenItDraws) {
  write("t.js", kTetrahedron);
  CliRun r = tracedRun("run t.js -q --size 64x64 -o t.png");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(opened(r, "libEGL.so.1"));
  EXPECT_TRUE(opened(r, "libGLESv2.so.2"));
  EXPECT_TRUE(std::filesystem::exists(work() / "t.png"));
}

}  // namespace
}  // namespace deco::test
