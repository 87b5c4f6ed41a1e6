// Tests of the pattern renderer (image/layer_compositor.h, mip_pyramid.h, tint.h): a 1-pixel
// marker lands where translate, rotate 90°, scale 2 and scale 1/4 (through the mipmaps) put it;
// bilinear values at half-pixel offsets; area is conserved under minification; every tint
// mode on a known pixel, tint alpha 0, 1/2 and 1; every pattern blend mode against blendPixel;
// source alpha 0 and 1; the selection's coverage; determinism (Dissolve included).
#include "image/layer_compositor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/prng.h"
#include "../support/touched_pixels.h"

namespace deco {
namespace {

using test::touched;

constexpr Rgba kRed{1, 0, 0, 1};

// A transparent w × h image with one pixel set.
Image marker(int w, int h, int x, int y, Rgba value = kRed) {
  Image image(w, h);
  image.at(x, y) = value;
  return image;
}

Image opaque(int w, int h, Rgba value) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.at(x, y) = value;
  return image;
}

double alphaSum(const Image& image) {
  double sum = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) sum += image.at(x, y).a;
  return sum;
}

void place(Image& layer, const Image& image, Affine2 m, Tint tint = {}, BlendMode mode = BlendMode::kNormal,
           const std::vector<float>* coverage = nullptr) {
  MipPyramid pyramid(image);
  LayerCompositor(layer, coverage).placeImage(pyramid, {m, tint, mode});
}

void expectPixel(Rgba p, float r, float g, float b, float a, float eps = 1e-6f) {
  EXPECT_NEAR(p.r, r, eps);
  EXPECT_NEAR(p.g, g, eps);
  EXPECT_NEAR(p.b, b, eps);
  EXPECT_NEAR(p.a, a, eps);
}

// What placeImage cuts each row's span to: per level, the box of texels whose alpha is not 0.
TEST(MipPyramid, VisibleTexelsBoundWhatIsNotTransparent) {
  Image image(8, 6);
  image.at(2, 1) = {0.1f, 0, 0, 0.1f};
  image.at(5, 4) = {0, 0.2f, 0, 0.2f};
  image.at(7, 5) = {0.5f, 0.5f, 0.5f, 0};  // colour without alpha: not visible
  MipPyramid pyramid(image);
  auto expectBox = [](const TexelBox& box, int x0, int y0, int x1, int y1) {
    EXPECT_EQ(box.x0, x0);
    EXPECT_EQ(box.y0, y0);
    EXPECT_EQ(box.x1, x1);
    EXPECT_EQ(box.y1, y1);
  };
  expectBox(pyramid.visibleTexels(0), 2, 1, 5, 4);
  expectBox(pyramid.visibleTexels(1), 1, 0, 2, 2);  // level 1 is 4 × 3
  expectBox(pyramid.visibleTexels(pyramid.levelCount() - 1), 0, 0, 0, 0);
  Image clear(4, 4);
  MipPyramid transparent(clear);
  EXPECT_TRUE(transparent.visibleTexels(0).empty());
  Image odd(3, 3);
  odd.at(1, 2).a = NAN;  // not zero: counted, so a renderer never leaves it out
  EXPECT_FALSE(MipPyramid(odd).visibleTexels(0).empty());
}

// A transparent image draws nothing, and the margin of a mostly transparent one changes no
// pixel: the marker's footprint under a turn and a scale is all that is drawn.
std::vector<std::pair<int, int>> changed(const Image& before, const Image& after) {
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < after.height(); ++y)
    for (int x = 0; x < after.width(); ++x)
      if (!(before.at(x, y) == after.at(x, y))) out.emplace_back(x, y);
  return out;
}

TEST(LayerCompositor, TransparentTexelsChangeNoPixel) {
  Image layer = opaque(40, 40, {0.1f, 0.2f, 0.3f, 0.5f});
  Image before = layer;
  place(layer, Image(16, 16), {2, 1, -1, 2, 20, 5});
  EXPECT_TRUE(changed(before, layer).empty());
  place(layer, marker(16, 16, 8, 8), {2, 1, -1, 2, 20, 5});
  for (auto [x, y] : changed(before, layer)) {
    // Each changed pixel's centre maps to within the bilinear reach of texel (8, 8) (centre 8.5).
    double u = 0.4 * (x + 0.5 - 20) + 0.2 * (y + 0.5 - 5), v = -0.2 * (x + 0.5 - 20) + 0.4 * (y + 0.5 - 5);
    EXPECT_LE(std::abs(u - 8.5), 1.0 + 1e-6) << x << "," << y;  // at 1, a weight of 0 give or take rounding
    EXPECT_LE(std::abs(v - 8.5), 1.0 + 1e-6) << x << "," << y;
  }
  EXPECT_GT(changed(before, layer).size(), 4u);
}

TEST(LayerCompositor, TranslationPutsTheMarkerOnItsPixel) {
  Image layer(64, 64);
  place(layer, marker(8, 8, 2, 3), {1, 0, 0, 1, 10, 20});
  EXPECT_EQ(touched(layer), (std::vector<std::pair<int, int>>{{12, 23}}));
  expectPixel(layer.at(12, 23), 1, 0, 0, 1);
}

TEST(LayerCompositor, Rotation90TurnsColumnsIntoRows) {
  // Image x → layer +y, image y → layer -x (a quarter turn in the y-down layer), then (30, 10).
  Image layer(64, 64);
  place(layer, marker(8, 8, 2, 3), {0, 1, -1, 0, 30, 10});
  // Texel centre (2.5, 3.5) → (30 - 3.5, 10 + 2.5) = (26.5, 12.5).
  EXPECT_EQ(touched(layer), (std::vector<std::pair<int, int>>{{26, 12}}));
  expectPixel(layer.at(26, 12), 1, 0, 0, 1);
}

TEST(LayerCompositor, ScaleTwoSpreadsTheMarkerOverItsTwoByTwoBlock) {
  Image layer(32, 32);
  place(layer, marker(8, 8, 2, 3), {2, 0, 0, 2, 1, 1});
  // The texel covers layer [5, 7) × [7, 9); its four pixels sample it at 3/4 × 3/4.
  for (int y = 7; y < 9; ++y)
    for (int x = 5; x < 7; ++x) EXPECT_NEAR(layer.at(x, y).a, 0.5625, 1e-6) << x << "," << y;
  EXPECT_NEAR(layer.at(4, 7).a, 0.1875, 1e-6);  // 1/4 × 3/4
  EXPECT_NEAR(alphaSum(layer), 4, 1e-5);       // bilinear keeps the area, 2 × 2
}

TEST(LayerCompositor, QuarterScaleSamplesTheMipmapAndKeepsTheArea) {
  // 4 × 4 texels per layer pixel: mipmap level 1 (each level serves down to 2×), whose pixel
  // (8, 16) holds the marker texel (17, 33) at a quarter of its alpha; sampled between its
  // texels it contributes 1/16 to layer pixel (4, 8), the marker's share of that pixel.
  Image layer(32, 32);
  place(layer, marker(64, 64, 17, 33), {0.25, 0, 0, 0.25, 0, 0});
  EXPECT_EQ(touched(layer), (std::vector<std::pair<int, int>>{{4, 8}}));
  EXPECT_NEAR(layer.at(4, 8).a, 1.0 / 16, 1e-7);
  EXPECT_NEAR(layer.at(4, 8).r, 1.0 / 16, 1e-7);
}

TEST(LayerCompositor, MinifiedOpaqueImageCoversItsScaledArea) {
  Image image = opaque(64, 64, {0.2f, 0.4f, 0.6f, 1});
  for (double s : {0.75, 0.5, 0.3, 0.25, 0.2, 0.125, 0.05}) {
    Image layer(64, 64);
    place(layer, image, {s, 0, 0, s, 8, 8});
    double area = 64 * s * 64 * s, perimeter = 4 * 64 * s;
    // Sampling every other texel of a level, the edges gain or lose with the phase.
    EXPECT_NEAR(alphaSum(layer), area, 0.1 * perimeter) << "scale " << s;
    // The middle of the placement is the image's colour, fully covered.
    expectPixel(layer.at(8 + static_cast<int>(32 * s), 8 + static_cast<int>(32 * s)), 0.2f, 0.4f, 0.6f, 1, 1e-5f);
  }
}

TEST(LayerCompositor, BilinearInterpolatesBetweenTexelCentres) {
  Image image(2, 1);
  image.at(0, 0) = {0, 0, 0, 1};
  image.at(1, 0) = {1, 1, 1, 1};
  Image layer(4, 1);
  place(layer, image, {1, 0, 0, 1, 0.5, 0});
  expectPixel(layer.at(0, 0), 0, 0, 0, 0.5f);        // half black, half beyond the edge
  expectPixel(layer.at(1, 0), 0.5f, 0.5f, 0.5f, 1);  // halfway between black and white
  expectPixel(layer.at(2, 0), 0.5f, 0.5f, 0.5f, 0.5f);
  expectPixel(layer.at(3, 0), 0, 0, 0, 0);
}

TEST(LayerCompositor, SingularOrNonFiniteMapsDrawNothing) {
  Image layer(8, 8);
  place(layer, opaque(4, 4, kRed), {0, 0, 0, 1, 2, 2});
  place(layer, opaque(4, 4, kRed), {1, 0, 0, 1, std::nan(""), 2});
  place(layer, opaque(4, 4, kRed), {INFINITY, 0, 0, 1, 2, 2});
  EXPECT_TRUE(touched(layer).empty());
}

TEST(LayerCompositor, ExtremeScalesStayFiniteAndInside) {
  Image image = opaque(64, 64, {0.2f, 0.4f, 0.6f, 1});
  Image tiny(16, 16);
  place(tiny, image, {1e-3, 0, 0, 1e-3, 5.5, 5.5});  // the whole image a 0.064-pixel square
  // Beyond the pyramid: a soft dot whose alpha adds up to the image's area in layer pixels.
  EXPECT_NEAR(alphaSum(tiny), 0.064 * 0.064, 1e-6);
  EXPECT_LE(touched(tiny).size(), 4u);
  Image vanishing(16, 16);
  place(vanishing, image, {1e-9, 0, 0, 1e-9, 5.5, 5.5});
  EXPECT_LT(alphaSum(vanishing), 1e-12);
  Image huge(16, 16);
  place(huge, image, {1e6, 0, 0, 1e6, -3e7, -3e7});  // one texel covers the layer
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) expectPixel(huge.at(x, y), 0.2f, 0.4f, 0.6f, 1, 1e-5f);
}

TEST(LayerCompositor, ColourTintFollowsEveryModesFormula) {
  const Rgba pixel{0.5f, 0.25f, 1.0f, 1};
  const Rgb t{0.2f, 0.6f, 0.4f};
  for (int i = 0; i < kBlendModeCount; ++i) {
    auto mode = static_cast<BlendMode>(i);
    if (mode == BlendMode::kDissolve) continue;
    SCOPED_TRACE(std::string(blendModeName(mode)));
    Rgb expected = blendColor(mode, {0.5f, 0.25f, 1.0f}, t);
    Image layer(1, 1);
    place(layer, marker(1, 1, 0, 0, pixel), {}, {t, 1, mode});
    expectPixel(layer.at(0, 0), expected.r, expected.g, expected.b, 1, 1e-5f);
    // At half strength the pixel goes halfway; alpha 0 leaves it.
    Image half(1, 1);
    place(half, marker(1, 1, 0, 0, pixel), {}, {t, 0.5f, mode});
    expectPixel(half.at(0, 0), (0.5f + expected.r) / 2, (0.25f + expected.g) / 2, (1 + expected.b) / 2, 1, 1e-5f);
    Image none(1, 1);
    place(none, marker(1, 1, 0, 0, pixel), {}, {t, 0, mode});
    expectPixel(none.at(0, 0), 0.5f, 0.25f, 1, 1);
  }
}

TEST(LayerCompositor, MultiplyTintByDefaultAndWhiteChangesNothing) {
  Tint tint;
  EXPECT_EQ(tint.mode, BlendMode::kMultiply);
  const Rgba pixel{0.3f, 0.2f, 0.1f, 0.5f};  // premultiplied: colour (0.6, 0.4, 0.2)
  Image layer(1, 1);
  place(layer, marker(1, 1, 0, 0, pixel), {}, {{1, 1, 1}, 1, BlendMode::kMultiply});
  expectPixel(layer.at(0, 0), 0.3f, 0.2f, 0.1f, 0.5f);
  Image jittered(1, 1);
  place(jittered, marker(1, 1, 0, 0, pixel), {}, {{0.5f, 1, 0}, 1, BlendMode::kMultiply});
  expectPixel(jittered.at(0, 0), 0.15f, 0.2f, 0, 0.5f);  // the brick's colour times the pattern's
}

TEST(LayerCompositor, DissolveTintReplacesTheColourWherever) {
  Image layer(1, 1);
  place(layer, marker(1, 1, 0, 0, {0.5f, 0.5f, 0.5f, 1}), {}, {{0, 1, 0}, 1, BlendMode::kDissolve});
  expectPixel(layer.at(0, 0), 0, 1, 0, 1);
}

TEST(LayerCompositor, EveryPatternBlendModeCompositesAsBlendPixel) {
  const Rgba backdrop{0.2f, 0.4f, 0.3f, 0.5f}, source{0.25f, 0.1f, 0.4f, 0.5f};
  for (int i = 0; i < kBlendModeCount; ++i) {
    auto mode = static_cast<BlendMode>(i);
    if (mode == BlendMode::kDissolve) continue;
    SCOPED_TRACE(std::string(blendModeName(mode)));
    Image layer(1, 1);
    layer.at(0, 0) = backdrop;
    place(layer, marker(1, 1, 0, 0, source), {}, {}, mode);
    Rgba expected = blendPixel(mode, backdrop, source);
    expectPixel(layer.at(0, 0), expected.r, expected.g, expected.b, expected.a, 1e-6f);
  }
  Image layer(1, 1);
  layer.at(0, 0) = {0.2f, 0.4f, 0.6f, 1};
  place(layer, marker(1, 1, 0, 0, {0.5f, 0.5f, 0.5f, 1}), {}, {}, BlendMode::kMultiply);
  expectPixel(layer.at(0, 0), 0.1f, 0.2f, 0.3f, 1);
}

TEST(LayerCompositor, SourceAlphaZeroKeepsAndOneReplaces) {
  Image layer(2, 1);
  layer.at(0, 0) = layer.at(1, 0) = {0.1f, 0.2f, 0.3f, 1};
  Image image(2, 1);
  image.at(0, 0) = {0, 0, 0, 0};
  image.at(1, 0) = {0, 0.5f, 1, 1};
  for (auto mode : {BlendMode::kNormal, BlendMode::kScreen, BlendMode::kDissolve}) {
    Image copy = layer;
    place(copy, image, {}, {}, mode);
    expectPixel(copy.at(0, 0), 0.1f, 0.2f, 0.3f, 1);
    if (mode != BlendMode::kScreen) expectPixel(copy.at(1, 0), 0, 0.5f, 1, 1);
  }
}

TEST(LayerCompositor, SelectionCoverageScalesWhatLands) {
  Image layer(3, 1);
  std::vector<float> coverage{0, 0.5f, 1};
  place(layer, opaque(3, 1, kRed), {}, {}, BlendMode::kNormal, &coverage);
  expectPixel(layer.at(0, 0), 0, 0, 0, 0);
  expectPixel(layer.at(1, 0), 0.5f, 0, 0, 0.5f);
  expectPixel(layer.at(2, 0), 1, 0, 0, 1);
  std::vector<float> wrong(2);
  EXPECT_THROW(LayerCompositor(layer, &wrong), std::invalid_argument);
}

// 300 seeded placements, rotated and scaled, some Dissolve, into a 128 × 128 layer.
Image randomFill(uint32_t seed) {
  Image pattern(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) pattern.at(x, y) = {x / 16.0f * 0.8f, y / 16.0f * 0.8f, 0.4f * 0.8f, 0.8f};
  MipPyramid pyramid(pattern);
  Image layer(128, 128);
  LayerCompositor compositor(layer, nullptr, seed);
  Prng prng(seed);
  for (int i = 0; i < 300; ++i) {
    double angle = prng.nextDouble() * 6.283, s = 0.1 + 2 * prng.nextDouble();
    double c = std::cos(angle) * s, sn = std::sin(angle) * s;
    BlendMode mode = i % 3 == 0 ? BlendMode::kDissolve : BlendMode::kNormal;
    compositor.placeImage(pyramid, {{c, sn, -sn, c, 128 * prng.nextDouble(), 128 * prng.nextDouble()},
                                    {{1, 0.5f, 0.5f}, 1, BlendMode::kMultiply}, mode});
  }
  return layer;
}

TEST(LayerCompositor, SameSeedSameBytes) {
  Image a = randomFill(7), b = randomFill(7), c = randomFill(8);
  EXPECT_EQ(a.encode(ImageFileFormat::kPng), b.encode(ImageFileFormat::kPng));
  EXPECT_NE(a.encode(ImageFileFormat::kPng), c.encode(ImageFileFormat::kPng));
}

TEST(MipPyramid, LevelsAreBoxFilteredWithTransparentBeyondTheEdge) {
  Image image(3, 2);
  image.at(0, 0) = {1, 1, 1, 1};
  image.at(1, 1) = {1, 0, 0, 1};
  image.at(2, 0) = {0, 0, 1, 1};
  MipPyramid pyramid(image);
  EXPECT_EQ(pyramid.levelCount(), 3);
  const Image& one = pyramid.level(1);
  ASSERT_EQ(one.width(), 2);
  ASSERT_EQ(one.height(), 1);
  expectPixel(one.at(0, 0), 0.5f, 0.25f, 0.25f, 0.5f);
  expectPixel(one.at(1, 0), 0, 0, 0.25f, 0.25f);
  const Image& two = pyramid.level(2);
  ASSERT_EQ(two.width(), 1);
  expectPixel(two.at(0, 0), 0.125f, 0.0625f, 0.125f, 0.1875f);
  EXPECT_EQ(&pyramid.level(0), &image);
}

}  // namespace
}  // namespace deco
