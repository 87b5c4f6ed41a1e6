// `deco run --window X0,Y0,X1,Y1`: exactly that part of a 2D scene fills the picture, whatever
// the scriptal's setSceneBBox says (the Inkscape extension draws a fill over its shape with it).
#include <gtest/gtest.h>

#include "../support/cli_folder.h"

namespace deco::test {
namespace {

class Window : public CliFolder {};

constexpr const char* kLine = R"(function L() {}
L.prototype.produce = function () { return kDontCallAgain };
L.prototype.render = function (api) { api.Line(new Vector2(1, 1), new Vector2(3, 1)) };
Engine.addModule(new L())
Engine.setSceneBBox(-10, 10, -10, 10)
)";

TEST_F(Window, ThePartGivenFillsThePicture) {
  write("line.js", kLine);
  CliRun up = deco("run line.js -q --window 0,0,4,4 --size 100x100 -o up.svg");
  ASSERT_EQ(up.exitCode, 0) << up.err;
  EXPECT_NE(readFile(work() / "up.svg").find(R"(d="M25 75L75 75")"), std::string::npos) << readFile(work() / "up.svg");
  ASSERT_EQ(deco("run line.js -q --y-down --window 0,0,4,4 --size 100x100 -o down.svg").exitCode, 0);
  EXPECT_NE(readFile(work() / "down.svg").find(R"(d="M25 25L75 25")"), std::string::npos) << readFile(work() / "down.svg");
  // Without it, the scriptal's window.
  ASSERT_EQ(deco("run line.js -q --size 100x100 -o own.svg").exitCode, 0);
  EXPECT_NE(readFile(work() / "own.svg").find(R"(d="M55 45L65 45")"), std::string::npos) << readFile(work() / "own.svg");
}

TEST_F(Window, ABadWindowIsNamedBeforeTheRun) {
  write("line.js", kLine);
  for (const char* bad : {"1,2,3", "0,0,0,1", "0,5,1,4", "a,0,1,1", "0,0,1,1,2", "0,0,nan,1"}) {
    CliRun r = deco(std::string("run line.js -q --window '") + bad + "' -o x.svg");
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_NE(r.err.find(std::string("deco: --window ") + bad + ": expected X0,Y0,X1,Y1"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(work() / "x.svg")) << bad;
  }
}

}  // namespace
}  // namespace deco::test
