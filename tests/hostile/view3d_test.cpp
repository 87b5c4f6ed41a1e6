// Hostile 3D views (render/camera.h, render/scene3d.h): NaN corners, an eye inside the model and
// a view straight down or up, where the line of sight is the up direction. Each is documented
// behaviour — the corner's polygon is left out, what is behind the eye is clipped, the picture's
// right is the azimuth's — and never a crash.
#include <gtest/gtest.h>

#include "../support/cli_folder.h"
#include "image/image.h"
#include "../support/read_file.h"

namespace deco::test {
namespace {

constexpr const char* kHostileCube = R"(function C() {}
C.prototype.produce = function () { return kDontCallAgain; };
C.prototype.render = function (api) {
  var s = [[-1, -1], [1, -1], [1, 1], [-1, 1]];
  for (var z = -1; z <= 1; z += 2) {
    var face = [];
    for (var i = 0; i < 4; i++) face.push(new Vector3(s[i][0], z, s[i][1]));
    api.Polygon(face);
  }
  api.Polygon([new Vector3(0, 0, 0), new Vector3(NaN, 0, 5), new Vector3(1, Infinity, 0)]);
  api.Line(new Vector3(0, 0, 0), new Vector3(NaN, 1, 1));
};
Engine.addModule(new C());
Engine.setSceneBBox(-1, 1, -1, 1, -1, 1);
)";

class HostileView3D : public CliFolder {};

TEST_F(HostileView3D, NanCornersAreLeftOut) {
  write("c.js", kHostileCube);
  for (const char* out : {"c.png", "c.svg", "c.pdf"}) {
    CliRun r = deco(std::string("run c.js -q --size 100x100 -o ") + out);
    EXPECT_EQ(r.exitCode, 0) << out << r.err;
  }
  std::string svg = readFile(work() / "c.svg");
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  Image png = Image::decode(readFile(work() / "c.png"), "c.png");
  int drawn = 0;
  for (int y = 0; y < png.height(); ++y)
    for (int x = 0; x < png.width(); ++x) drawn += png.at(x, y).a == 1;
  EXPECT_GT(drawn, 1000);  // the two finite faces
}

TEST_F(HostileView3D, AnEyeInsideTheModelOrStraightDownDrawsWithoutACrash) {
  write("c.js", kHostileCube);
  for (const char* view : {"0,0,0.5", "10,20,0.0001", "0,90", "45,-90", "0,90,3"}) {
    for (const char* out : {"v.png", "v.svg"}) {
      CliRun r = deco(std::string("run c.js -q --size 80x80 --view ") + view + " -o " + out);
      EXPECT_EQ(r.exitCode, 0) << view << " " << out << ": " << r.err;
    }
  }
  // Straight down on the cube: its top face fills the middle.
  ASSERT_EQ(deco("run c.js -q --size 80x80 --view 0,90 -o top.png").exitCode, 0);
  EXPECT_EQ(Image::decode(readFile(work() / "top.png"), "top.png").at(40, 40).a, 1);
}

}  // namespace
}  // namespace deco::test
