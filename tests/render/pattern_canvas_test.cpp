// Tests of the pattern-fill target (render/pattern_canvas.h) and of RenderAPI::image in the
// other targets: a marker placed through the RenderAPI's transforms (translate, rotate 90°,
// scale 2) lands on the expected layer pixel; the fill colour tints by kpsColorBlendMode and
// kpsPatternBlendMode composites; vector primitives are drawn and the selection limits them;
// an image inside an instance; an unknown id is a clear error; the SVG target writes <use> of
// an <image> whose data: URI is the image's PNG; the PNG target draws it; bounds include it.
#include "render/pattern_canvas.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "../support/touched_pixels.h"
#include "core/constants.h"
#include "render/bounds.h"
#include "render/cairo_target.h"
#include "render/svg_target.h"

namespace deco {
namespace {

using test::touched;

struct Fixture {
  Scene scene;
  uint32_t marker = 0;  // 8 × 8, one red pixel at (2, 3)
  uint32_t grey = 0;    // 4 × 4 opaque grey 0.5
  Fixture() {
    scene.images = std::make_shared<ImageLibrary>();
    auto m = std::make_shared<Image>(8, 8);
    m->at(2, 3) = {1, 0, 0, 1};
    marker = scene.images->add(m);
    auto g = std::make_shared<Image>(4, 4);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) g->at(x, y) = {0.5f, 0.5f, 0.5f, 1};
    grey = scene.images->add(g);
  }
};

TEST(PatternCanvas, TransformsOfTheRenderApiPlaceTheMarker) {
  Fixture f;
  {
    SceneRecorder r(f.scene);
    r.translate({10, 20, 0});
    r.image(f.marker);
  }
  Image layer(64, 64);
  renderPatternFill(f.scene, layer);
  EXPECT_EQ(touched(layer), (std::vector<std::pair<int, int>>{{12, 23}}));

  Fixture g;
  {
    SceneRecorder r(g.scene);
    r.translate({30, 10, 0});
    r.multMatrix(Frame::rotation(90, {0, 0, 1}));  // local x → +y, local y → -x
    r.image(g.marker);
  }
  Image rotated(64, 64);
  renderPatternFill(g.scene, rotated);
  EXPECT_EQ(touched(rotated), (std::vector<std::pair<int, int>>{{26, 12}}));

  Fixture h;
  {
    SceneRecorder r(h.scene);
    r.multMatrix(Frame::scaling({2, 2, 1}));
    r.image(h.marker);
  }
  Image scaled(64, 64);
  renderPatternFill(h.scene, scaled);
  EXPECT_NEAR(scaled.at(4, 6).a, 0.5625, 1e-6);
  EXPECT_NEAR(scaled.at(5, 7).a, 0.5625, 1e-6);
  EXPECT_EQ(scaled.at(4, 6).r, scaled.at(4, 6).a);  // red, premultiplied
}

TEST(PatternCanvas, FillColourTintsAndPatternModeComposites) {
  Fixture f;
  {
    SceneRecorder r(f.scene);
    r.color(ColorKind::Fill, {0.5, 1, 0, 1});
    r.image(f.grey);  // default kpsColorBlendMode: Multiply
    r.translate({4, 0, 0});
    r.setParameter(k::psColorBlendMode, k::psBlendScreen);
    r.image(f.grey);
    r.translate({4, 0, 0});
    r.color(ColorKind::Fill, {1, 1, 1, 0});  // alpha 0: no tint
    r.setParameter(k::psPatternBlendMode, k::psBlendMultiply);
    r.image(f.grey);
  }
  Image layer(12, 4);
  for (int x = 8; x < 12; ++x) layer.at(x, 1) = {0.2f, 0.4f, 0.6f, 1};
  renderPatternFill(f.scene, layer);
  EXPECT_EQ(layer.at(1, 1), (Rgba{0.25f, 0.5f, 0, 1}));    // grey × (0.5, 1, 0)
  EXPECT_EQ(layer.at(5, 1), (Rgba{0.75f, 1, 0.5f, 1}));    // screen(grey, (0.5, 1, 0))
  EXPECT_EQ(layer.at(9, 1), (Rgba{0.1f, 0.2f, 0.3f, 1}));  // multiplied onto the layer
  EXPECT_EQ(layer.at(9, 0), (Rgba{0.5f, 0.5f, 0.5f, 1}));  // onto nothing: the grey itself
}

TEST(PatternCanvas, BadBlendModeValueNamesTheParameter) {
  Fixture f;
  {
    SceneRecorder r(f.scene);
    r.setParameter(k::psColorBlendMode, 3);
  }
  Image layer(4, 4);
  EXPECT_THROW(renderPatternFill(f.scene, layer), std::invalid_argument);
}

TEST(PatternCanvas, VectorPrimitivesAreDrawnAndTheSelectionLimitsThem) {
  Fixture f;
  {
    SceneRecorder r(f.scene);
    r.color(ColorKind::Stroke, {0, 0, 0, 0});
    r.color(ColorKind::Fill, {0, 0, 1, 1});
    const Vector3 square[] = {{2, 2, 0}, {14, 2, 0}, {14, 14, 0}, {2, 14, 0}};
    r.polygon(square);
    r.color(ColorKind::Stroke, {1, 0, 0, 1});
    r.lineWidth(2);
    r.line({0, 20, 0}, {16, 20, 0});
  }
  Image layer(16, 24);
  std::vector<float> coverage(16 * 24, 1.0f);
  for (int y = 0; y < 24; ++y)
    for (int x = 8; x < 16; ++x) coverage[static_cast<size_t>(y * 16 + x)] = 0;  // the right half unselected
  PatternCanvas canvas(layer, *f.scene.images, f.scene.instances, &coverage);
  replay(f.scene.frame, canvas);
  EXPECT_EQ(layer.at(5, 5), (Rgba{0, 0, 1, 1}));
  EXPECT_EQ(layer.at(5, 20), (Rgba{1, 0, 0, 1}));
  EXPECT_EQ(layer.at(1, 1), (Rgba{}));
  EXPECT_EQ(layer.at(12, 5), (Rgba{}));
  EXPECT_EQ(layer.at(12, 20), (Rgba{}));
}

TEST(PatternCanvas, ImagesInsideInstancesAndUnknownIds) {
  Fixture f;
  {
    SceneRecorder r(f.scene);
    r.beginInstance("tile");
    r.image(f.marker);
    r.endInstance();
    r.translate({20, 0, 0});
    r.drawInstance("tile");
  }
  Image layer(32, 8);
  renderPatternFill(f.scene, layer);
  EXPECT_EQ(touched(layer), (std::vector<std::pair<int, int>>{{2, 3}, {22, 3}}));

  Scene bad;
  bad.images = f.scene.images;
  SceneRecorder(bad).image(9);
  EXPECT_THROW(renderPatternFill(bad, layer), std::out_of_range);
}

TEST(PatternCanvas, SelectionCoverageIsPremultipliedLuminance) {
  Image mask(3, 1);
  mask.at(0, 0) = {1, 1, 1, 1};
  mask.at(1, 0) = {0.5f, 0.5f, 0.5f, 0.5f};
  mask.at(2, 0) = {0, 0, 0, 1};
  std::vector<float> c = selectionCoverage(mask);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_NEAR(c[0], 1, 1e-6);
  EXPECT_NEAR(c[1], 0.5, 1e-6);
  EXPECT_EQ(c[2], 0);
}

// The 16 × 16 output of the window (0, 0)–(16, 16), y down, with the marker at (4, 6).
Scene markerScene(Fixture& f) {
  f.scene.sceneBBox = SceneBBox{{0, 0, 0}, {16, 16, 0}};
  SceneRecorder r(f.scene);
  r.translate({4, 6, 0});
  r.image(f.marker);
  return f.scene;
}
const OutputOptions kSixteen{.width = 16, .height = 16, .yUp = false};

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= uint8_t(bytes[i + 2]);
    out += digits[v >> 18 & 63];
    out += digits[v >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

TEST(ImageTargets, SvgUsesAnImageWhosePngIsTheImage) {
  Fixture f;
  Scene scene = markerScene(f);
  std::string svg = renderSvg(scene, kSixteen);
  EXPECT_NE(svg.find("<use href=\"#image-1\" transform=\"matrix(1 0 0 1 4 6)\"/>"), std::string::npos) << svg;
  std::string png = scene.images->get(f.marker).encode(ImageFileFormat::kPng);
  EXPECT_NE(svg.find("<image id=\"image-1\" width=\"8\" height=\"8\" href=\"data:image/png;base64," + base64(png) + "\"/>"),
            std::string::npos) << svg;
  EXPECT_EQ(renderSvg(scene, kSixteen), svg);
  // A tint makes a second image; a CSS blend mode shows as mix-blend-mode (the recorder
  // carries on from the frame's state, translated by (4, 6)).
  {
    SceneRecorder r(scene);
    r.color(ColorKind::Fill, {0, 1, 0, 1});
    r.setParameter(k::psPatternBlendMode, k::psBlendColorDodge);
    r.image(f.marker);
  }
  std::string tinted = renderSvg(scene, kSixteen);
  EXPECT_NE(tinted.find("<use href=\"#image-2\" transform=\"matrix(1 0 0 1 4 6)\" style=\"mix-blend-mode:color-dodge\"/>"),
            std::string::npos) << tinted;
}

TEST(ImageTargets, PngDrawsTheMarkerAndBoundsIncludeTheImage) {
  Fixture f;
  Scene scene = markerScene(f);
  std::string png = renderPng(scene, kSixteen);
  auto path = std::filesystem::temp_directory_path() / ("deco-image-target-" + std::to_string(getpid()) + ".png");
  std::ofstream(path, std::ios::binary) << png;
  Image out = Image::load(path);
  std::filesystem::remove(path);
  EXPECT_EQ(touched(out), (std::vector<std::pair<int, int>>{{6, 9}}));
  EXPECT_EQ(out.at(6, 9), (Rgba{1, 0, 0, 1}));
  Bounds2 box = geometryBounds(scene);
  EXPECT_EQ(box.min, (Vector2{4, 6}));
  EXPECT_EQ(box.max, (Vector2{12, 14}));
}

}  // namespace
}  // namespace deco
