// `deco fill` (apps/deco/fill_command.cpp) as a user meets it: the built binary run in a fresh
// temporary folder. Bad input — a missing or corrupt pattern, a zero or enormous --size, a mask
// or --into image of another size, an unknown blend mode, a bad option — is a clear error naming
// the option and the file, exit code 2 (1 for a scriptal error), and leaves no output file. Then
// what a fill draws, read back from its PNG: a 1-pixel marker placed where translate, rotate and
// scale put it, the fill colour's tint, the mask, --into and --mode, --origin, 16-bit PNG and
// TGA pattern input, TGA output, and determinism (same scriptal and seed: the same bytes; another seed: other bytes).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "image/image.h"
#include "../support/cli_folder.h"
#include "../support/read_file.h"

namespace {

namespace fs = std::filesystem;
using deco::Image;
using deco::Rgba;

const fs::path kSource = DECO_SOURCE_DIR;

// Places the pattern centred at (cx, cy) after the transform given in `transform`.
std::string placeAt(const std::string& transform) {
  return "var pattern = RenderAPI.getParameter(kpsPattern)\n" + transform + "\npattern.render(RenderAPI)\n";
}

class Fill : public deco::test::CliFolder {
 protected:
  void SetUp() override {
    CliFolder::SetUp();
    // 1x1 and 2x2 opaque white patterns (markers) and a solid blue 8x8 background.
    solid("white.png", 1, 1, {1, 1, 1, 1});
    solid("white2.png", 2, 2, {1, 1, 1, 1});
    solid("blue.png", 8, 8, {0, 0, 1, 1});
  }
  void solid(const std::string& name, int w, int h, Rgba c) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) image.at(x, y) = c;
    image.save(work() / name);
  }
  Image read(const std::string& name) const { return Image::load(work() / name); }
  std::string bytes(const std::string& name) const { return deco::test::readFile(work() / name); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(work())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  using Run = deco::test::CliRun;
  // A failed fill: exit code `code`, stderr naming every one of `parts`, no file but the inputs.
  void expectFailure(const std::string& args, int code, std::initializer_list<std::string> parts) {
    std::vector<std::string> before = files();
    Run r = deco(args);
    EXPECT_EQ(r.exitCode, code) << args << "\n" << r.err;
    for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << "stderr lacks '" << p << "':\n" << r.err;
    EXPECT_EQ(files(), before) << args;
  }
};

// The brightest pixel and where it is.
struct Peak {
  int x = -1, y = -1;
  float value = 0;
};
Peak brightest(const Image& image) {
  Peak p;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.at(x, y).a > p.value) p = {x, y, image.at(x, y).a};
  return p;
}

TEST_F(Fill, BadInputIsAClearErrorAndWritesNothing) {
  write("one.js", placeAt("RenderAPI.translate(1, 1)"));
  write("corrupt.png", "\x89PNG\r\n\x1a\n garbage");
  write("empty.png", "");
  solid("mask-small.png", 4, 4, {1, 1, 1, 1});
  expectFailure("fill one.js --pattern missing.png --size 8x8 -o out.png", 2, {"--pattern", "missing.png"});
  expectFailure("fill one.js --pattern corrupt.png --size 8x8 -o out.png", 2, {"--pattern", "corrupt.png"});
  expectFailure("fill one.js --pattern empty.png --size 8x8 -o out.png", 2, {"--pattern", "empty.png", "empty"});
  expectFailure("fill one.js --pattern white.png --size 0x8 -o out.png", 2, {"--size", "0x8"});
  expectFailure("fill one.js --pattern white.png --size 100000x100000 -o out.png", 2, {"--size", "too large"});
  expectFailure("fill one.js --pattern white.png --size 99999999999x2 -o out.png", 2, {"--size"});
  expectFailure("fill one.js --pattern white.png --size 8by8 -o out.png", 2, {"--size", "WIDTHxHEIGHT"});
  expectFailure("fill one.js --pattern white.png --size 8x8 --mask mask-small.png -o out.png", 2,
                {"--mask", "mask-small.png", "4x4", "8x8"});
  expectFailure("fill one.js --pattern white.png --size 8x8 --into mask-small.png -o out.png", 2,
                {"--into", "mask-small.png", "4x4"});
  expectFailure("fill one.js --pattern white.png --size 8x8 --mask nomask.png -o out.png", 2, {"--mask", "nomask.png"});
  expectFailure("fill one.js --pattern white.png --size 8x8 --mode glow -o out.png", 2, {"--mode", "glow"});
  expectFailure("fill one.js --pattern white.png --size 8x8 --opacity 150 -o out.png", 2, {"--opacity"});
  expectFailure("fill one.js --pattern white.png --size 8x8 --origin 3 -o out.png", 2, {"--origin", "X,Y"});
  expectFailure("fill one.js --pattern white.png --size 8x8 -o out.svg", 2, {"out.svg", ".png"});
  expectFailure("fill one.js --pattern white.png --size 8x8 -o nodir/out.png", 2, {"nodir"});
  expectFailure("fill nosuch.js --pattern white.png --size 8x8 -o out.png", 2, {"nosuch.js"});
  expectFailure("fill one.js --pattern white.png --size 8x8 --set novalue -o out.png", 2, {"--set", "novalue"});
  expectFailure("fill one.js --size 8x8 -o out.png", 2, {"--pattern"});
}

TEST_F(Fill, ScriptalErrorsNameTheirPlaceAndWriteNothing) {
  write("bad.js", "var pattern = RenderAPI.getParameter(kpsPattern)\npattern.setParameter(kpsColorBlendMode, 7)\n");
  expectFailure("fill bad.js --pattern white.png --size 8x8 -o out.png", 1, {"bad.js:2:", "not a blend mode"});
  write("throws.js", placeAt("RenderAPI.translate(1, 1)") + "null.x\n");
  expectFailure("fill throws.js --pattern white.png --size 8x8 -o out.png", 1, {"throws.js:4:"});
}

// The pattern is centred on the origin: a 1x1 pattern translated to (x + ½, y + ½) covers pixel
// (x, y) exactly.
TEST_F(Fill, TranslatePlacesAMarkerOnItsPixel) {
  write("marker.js", placeAt("RenderAPI.translate(5.5, 2.5)"));
  ASSERT_EQ(deco("fill marker.js --pattern white.png --size 9x7 -o out.png").exitCode, 0);
  Image out = read("out.png");
  ASSERT_EQ(out.width(), 9);
  ASSERT_EQ(out.height(), 7);
  Peak p = brightest(out);
  EXPECT_EQ(p.x, 5);
  EXPECT_EQ(p.y, 2);
  EXPECT_NEAR(p.value, 1, 1.0 / 255);
  double total = 0;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) total += out.at(x, y).a;
  EXPECT_NEAR(total, 1, 2.0 / 255) << "the marker spreads beyond its pixel";
}

// The scene is y-down: rotate(90) turns +x towards -y (Deco's sign, clockwise with y up), that is
// up on screen; scale multiplies the offset.
TEST_F(Fill, RotateAndScaleMoveTheMarkerAsInAYDownScene) {
  write("rot.js", placeAt("RenderAPI.translate(10.5, 10.5); RenderAPI.rotate(90); RenderAPI.translateRel(6, 0)"));
  ASSERT_EQ(deco("fill rot.js --pattern white.png --size 21x21 -o out.png").exitCode, 0);
  Peak p = brightest(read("out.png"));
  EXPECT_EQ(p.x, 10);
  EXPECT_EQ(p.y, 4);
  write("scale.js", placeAt("RenderAPI.translate(2, 3); RenderAPI.scale(2); RenderAPI.translateRel(3, 4)"));
  ASSERT_EQ(deco("fill scale.js --pattern white2.png --size 21x21 -o out.png").exitCode, 0);
  Image out = read("out.png");
  // The 2x2 pattern twice as large, centred on (8, 11): 6…10 × 9…13. Its inside is covered, the
  // pixels one beyond its edges are empty (the edge pixels themselves depend on the filter).
  for (int y = 7; y <= 14; ++y)
    for (int x = 4; x <= 11; ++x) {
      bool inside = x >= 7 && x <= 8 && y >= 10 && y <= 11;
      bool outside = x < 5 || x > 10 || y < 8 || y > 13;
      if (inside) EXPECT_NEAR(out.at(x, y).a, 1, 2.0 / 255) << x << "," << y;
      if (outside) EXPECT_NEAR(out.at(x, y).a, 0, 2.0 / 255) << x << "," << y;
    }
}

// kpsColorBlendMode Multiply (the default): the fill colour multiplies the pattern's pixels;
// without a Color call the pattern keeps its own colours.
TEST_F(Fill, FillColourTintsThePattern) {
  solid("grey.png", 4, 4, {0.5, 0.5, 0.5, 1});
  write("tint.js", "var p = RenderAPI.getParameter(kpsPattern)\nRenderAPI.translate(2, 2)\np.render(RenderAPI)\n"
                   "RenderAPI.translate(4, 0)\nRenderAPI.Color(kFillColor, 1, 0.5, 0)\np.render(RenderAPI)\n");
  ASSERT_EQ(deco("fill tint.js --pattern grey.png --size 8x4 -o out.png").exitCode, 0);
  Image out = read("out.png");
  Rgba plain = out.at(1, 1), tinted = out.at(6, 2);
  EXPECT_NEAR(plain.r, 0.5, 1.0 / 255);
  EXPECT_NEAR(plain.g, 0.5, 1.0 / 255);
  EXPECT_NEAR(tinted.r, 0.5, 1.0 / 255);
  EXPECT_NEAR(tinted.g, 0.25, 1.0 / 255);
  EXPECT_NEAR(tinted.b, 0, 1.0 / 255);
  EXPECT_NEAR(tinted.a, 1, 1.0 / 255);
}

TEST_F(Fill, MaskLimitsTheFillAndIntoBlendsIntoAnImage) {
  solid("white8.png", 8, 8, {1, 1, 1, 1});
  write("cover.js", "var p = RenderAPI.getParameter(kpsPattern)\nRenderAPI.translate(4, 4)\np.render(RenderAPI)\n");
  Image mask(8, 8);  // left half selected, the rest not; one grey pixel
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) mask.at(x, y) = x < 4 ? Rgba{1, 1, 1, 1} : Rgba{0, 0, 0, 1};
  mask.at(6, 6) = {0.5, 0.5, 0.5, 1};
  mask.save(work() / "mask.png");
  ASSERT_EQ(deco("fill cover.js --pattern white8.png --size 8x8 --mask mask.png --into blue.png -o out.png").exitCode, 0);
  Image out = read("out.png");
  EXPECT_EQ(out.at(1, 1), (Rgba{1, 1, 1, 1}));
  EXPECT_EQ(out.at(6, 1), (Rgba{0, 0, 1, 1}));
  EXPECT_NEAR(out.at(6, 6).r, 0.5, 1.0 / 255);
  EXPECT_NEAR(out.at(6, 6).b, 1, 1.0 / 255);
  // --mode multiply: white times blue is blue; --opacity 50 halves the fill.
  ASSERT_EQ(deco("fill cover.js --pattern white8.png --size 8x8 --into blue.png --mode multiply -o m.png").exitCode, 0);
  EXPECT_EQ(read("m.png").at(3, 3), (Rgba{0, 0, 1, 1}));
  ASSERT_EQ(deco("fill cover.js --pattern white8.png --size 8x8 --into blue.png --opacity 50 -o h.png").exitCode, 0);
  EXPECT_NEAR(read("h.png").at(3, 3).r, 0.5, 1.0 / 255);
}

TEST_F(Fill, OriginAndForegroundReachTheScriptal) {
  write("where.js", "var p = RenderAPI.getParameter(kpsPattern), o = RenderAPI.getParameter(kpsOrigin)\n"
                    "var c = RenderAPI.getParameter(kpsForegroundColor)\n"
                    "RenderAPI.translate(o.x % 10 + 0.5, o.y % 10 + 0.5)\nRenderAPI.Color(kFillColor, c.r, c.g, c.b)\n"
                    "p.render(RenderAPI)\n");
  ASSERT_EQ(deco("fill where.js --pattern white.png --size 10x10 --origin 123,47 --foreground '#ff8000' -o out.png").exitCode, 0);
  Image out = read("out.png");
  Peak p = brightest(out);
  EXPECT_EQ(p.x, 3);
  EXPECT_EQ(p.y, 7);
  EXPECT_NEAR(out.at(3, 7).g, 128 / 255.0, 1.0 / 255);
}

TEST_F(Fill, SixteenBitPngAndTgaPatternsLoad) {
  fs::copy_file(kSource / "tests" / "fixtures" / "patterns" / "tile16.png", work() / "tile16.png");
  fs::copy_file(kSource / "scriptals" / "patterns" / "tile.png", work() / "tile8.png");
  Image::load(work() / "tile8.png").save(work() / "tile.tga");
  write("one.js", placeAt("RenderAPI.translate(16, 16)"));
  ASSERT_EQ(deco("fill one.js --pattern tile16.png --size 32x32 -o a.png").exitCode, 0);
  ASSERT_EQ(deco("fill one.js --pattern tile8.png --size 32x32 -o b.png").exitCode, 0);
  ASSERT_EQ(deco("fill one.js --pattern tile.tga --size 32x32 -o c.png").exitCode, 0);
  EXPECT_EQ(bytes("a.png"), bytes("b.png")) << "the 16-bit and 8-bit tiles are the same picture";
  EXPECT_EQ(bytes("c.png"), bytes("b.png")) << "the TGA and PNG tiles are the same picture";
  // TGA output too.
  ASSERT_EQ(deco("fill one.js --pattern tile8.png --size 32x32 -o d.tga").exitCode, 0);
  EXPECT_EQ(read("d.tga").at(5, 5), read("b.png").at(5, 5));
}

TEST_F(Fill, SameSeedSameBytesOtherSeedOtherBytes) {
  fs::path scriptal = kSource / "scriptals" / "patterns" / "random-fill.js";
  fs::path pattern = kSource / "scriptals" / "patterns" / "flower.png";
  std::string base = "fill '" + scriptal.string() + "' --pattern '" + pattern.string() + "' --size 160x120 ";
  ASSERT_EQ(deco(base + "--seed 4 -o a.png").exitCode, 0);
  ASSERT_EQ(deco(base + "--seed 4 -o b.png").exitCode, 0);
  ASSERT_EQ(deco(base + "--seed 5 -o c.png").exitCode, 0);
  EXPECT_EQ(bytes("a.png"), bytes("b.png"));
  EXPECT_NE(bytes("a.png"), bytes("c.png"));
}

// Each --set and --path takes exactly one value: the word after it is the scriptal; and
// --max-memory reads as on `deco run` (core/option_range.h).
TEST_F(Fill, EachRepeatableOptionTakesOneValueAndMaxMemoryReadsAsOnRun) {
  write("one.js", "var n = 0;\nfunction variableUpdated(name) { Engine.message(name + ' ' + n); }\n" +
                      placeAt("RenderAPI.translate(1, 1)"));
  write("p.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 L4 0 L4 4 Z"/></svg>)");
  Run r = deco("fill --set n=7 one.js --pattern white.png --size 3x3 -o a.png");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("n 7"), std::string::npos) << r.err;
  r = deco("fill --path p.svg one.js --pattern white.png --size 3x3 -o b.png");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  expectFailure("fill one.js --pattern white.png --size 3x3 --max-memory 2T -o c.png", 2,
                {"--max-memory: 2T must be between 64M and 1T"});
  EXPECT_EQ(deco("fill one.js --pattern white.png --size 3x3 --max-memory 1.5G -o d.png").exitCode, 0);
}

}  // namespace
