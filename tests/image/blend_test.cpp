// Tests of the blend modes (src/image/blend.h): each mode's B(Cb, Cs) per channel on known values
// worked out by hand from the W3C / Photoshop definitions, compositing with alpha 0, 1 and partial
// alpha, blendImage's offset, clipping and opacity, dissolve's determinism, the name table.
#include "image/blend.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <set>
#include <string>

namespace deco {
namespace {

constexpr float kTolerance = 1e-5f;

void expectRgb(Rgb actual, Rgb expected, const std::string& what) {
  EXPECT_NEAR(actual.r, expected.r, kTolerance) << what << " (red)";
  EXPECT_NEAR(actual.g, expected.g, kTolerance) << what << " (green)";
  EXPECT_NEAR(actual.b, expected.b, kTolerance) << what << " (blue)";
}

void expectRgba(Rgba actual, Rgba expected, const std::string& what) {
  expectRgb({actual.r, actual.g, actual.b}, {expected.r, expected.g, expected.b}, what);
  EXPECT_NEAR(actual.a, expected.a, kTolerance) << what << " (alpha)";
}

// Separable modes: each channel is its own case, (Cb, Cs) → expected B.
struct ChannelCase {
  BlendMode mode;
  Rgb backdrop, source, expected;
};

TEST(Blend, SeparableModesPerChannel) {
  const ChannelCase cases[] = {
      {BlendMode::kNormal, {.25f, .75f, .1f}, {.75f, .25f, .9f}, {.75f, .25f, .9f}},
      {BlendMode::kDissolve, {.25f, .75f, .1f}, {.75f, .25f, .9f}, {.75f, .25f, .9f}},
      {BlendMode::kMultiply, {.25f, .75f, 1}, {.75f, .25f, .4f}, {.1875f, .1875f, .4f}},
      {BlendMode::kScreen, {.25f, .75f, 0}, {.75f, .25f, .4f}, {.8125f, .8125f, .4f}},
      // Overlay = HardLight(Cs, Cb): the backdrop picks the branch.
      {BlendMode::kOverlay, {.25f, .75f, .5f}, {.75f, .25f, .5f}, {.375f, .625f, .5f}},
      {BlendMode::kDarken, {.25f, .75f, .3f}, {.75f, .25f, .3f}, {.25f, .25f, .3f}},
      {BlendMode::kLighten, {.25f, .75f, .3f}, {.75f, .25f, .3f}, {.75f, .75f, .3f}},
      {BlendMode::kColorDodge, {.25f, 0, .5f}, {.5f, 1, 1}, {.5f, 0, 1}},
      {BlendMode::kColorDodge, {.25f, .75f, .5f}, {.75f, .25f, .25f}, {1, 1, 2.0f / 3}},
      {BlendMode::kColorBurn, {.5f, 1, .5f}, {.75f, 0, 0}, {1.0f / 3, 1, 0}},
      {BlendMode::kColorBurn, {.25f, .75f, .9f}, {.75f, .25f, .5f}, {0, 0, .8f}},
      {BlendMode::kHardLight, {.25f, .75f, .5f}, {.75f, .25f, .5f}, {.625f, .375f, .5f}},
      // Soft light: Cs <= 0.5; Cs > 0.5 with Cb <= 0.25 (polynomial D) and Cb > 0.25 (sqrt D).
      {BlendMode::kSoftLight, {.75f, .25f, .64f}, {.25f, .75f, 1}, {.65625f, .375f, .8f}},
      {BlendMode::kDifference, {.25f, .75f, .1f}, {.75f, .25f, .1f}, {.5f, .5f, 0}},
      {BlendMode::kExclusion, {.25f, .75f, 1}, {.75f, .25f, 1}, {.625f, .625f, 0}},
      {BlendMode::kLinearDodge, {.25f, .25f, .9f}, {.75f, .5f, .9f}, {1, .75f, 1}},
      {BlendMode::kLinearBurn, {.25f, .75f, .1f}, {.75f, .5f, .2f}, {0, .25f, 0}},
      {BlendMode::kLinearLight, {.25f, .75f, .75f}, {.75f, .25f, .75f}, {.75f, .25f, 1}},
      {BlendMode::kLinearLight, {.1f, .5f, .3f}, {.2f, .5f, .6f}, {0, .5f, .5f}},
      // Vivid light: Color Burn with 2 Cs, or Color Dodge with 2 Cs - 1.
      {BlendMode::kVividLight, {.25f, .75f, .5f}, {.75f, .25f, .25f}, {.5f, .5f, 0}},
      {BlendMode::kVividLight, {.2f, .6f, 0}, {.625f, .4f, 1}, {.2666667f, .5f, 0}},
      {BlendMode::kPinLight, {.25f, .75f, .25f}, {.75f, .25f, .25f}, {.5f, .5f, .25f}},
      {BlendMode::kPinLight, {.9f, .1f, .5f}, {.75f, .25f, .5f}, {.9f, .1f, .5f}},
      {BlendMode::kHardMix, {.25f, .75f, .25f}, {.75f, .25f, .5f}, {1, 1, 0}},
      {BlendMode::kSubtraction, {.25f, .75f, .6f}, {.75f, .25f, .6f}, {0, .5f, 0}},
      {BlendMode::kDivide, {.25f, .75f, .5f}, {.75f, .25f, 0}, {1.0f / 3, 1, 1}},
      {BlendMode::kDivide, {0, .2f, .3f}, {0, .8f, .3f}, {0, .25f, 1}},
  };
  for (const auto& c : cases)
    expectRgb(blendColor(c.mode, c.backdrop, c.source), c.expected, std::string(blendModeName(c.mode)));
}

// Non-separable modes (W3C SetLum / SetSat): Cb = (.2, .4, .6), Lum .362, Sat .4;
// Cs = (.9, .5, .3), Lum .598, Sat .6.
TEST(Blend, NonSeparableModes) {
  Rgb cb{.2f, .4f, .6f}, cs{.9f, .5f, .3f};
  // SetSat(Cs, .4) = (.4, .1333, 0), Lum .198667, raised by .163333.
  expectRgb(blendColor(BlendMode::kHue, cb, cs), {.5633333f, .2966667f, .1633333f}, "hue");
  // SetSat(Cb, .6) = (0, .3, .6), Lum .243, raised by .119.
  expectRgb(blendColor(BlendMode::kSaturation, cb, cs), {.119f, .419f, .719f}, "saturation");
  expectRgb(blendColor(BlendMode::kColor, cb, cs), {.664f, .264f, .064f}, "color");
  expectRgb(blendColor(BlendMode::kLuminosity, cb, cs), {.436f, .636f, .836f}, "luminosity");
  expectRgb(blendColor(BlendMode::kLighterColor, cb, cs), cs, "lighter color");
  expectRgb(blendColor(BlendMode::kDarkerColor, cb, cs), cb, "darker color");
  expectRgb(blendColor(BlendMode::kLighterColor, cs, cb), cs, "lighter color, swapped");
  expectRgb(blendColor(BlendMode::kDarkerColor, cs, cb), cb, "darker color, swapped");
}

TEST(Blend, NonSeparableModesClipIntoRange) {
  // Color of blue onto red: SetLum((0, 0, 1), .3) = (.19, .19, 1.19), clipped towards Lum .3.
  float r = .3f - .11f * .7f / .89f;
  expectRgb(blendColor(BlendMode::kColor, {1, 0, 0}, {0, 0, 1}), {r, r, 1}, "color (clip above 1)");
  // Luminosity of black onto blue: (-.11, -.11, .89) clipped to Lum 0 is black.
  expectRgb(blendColor(BlendMode::kLuminosity, {0, 0, 1}, {0, 0, 0}), {0, 0, 0}, "luminosity (clip below 0)");
  // A grey has no hue: Hue of grey keeps the backdrop's luminosity only.
  expectRgb(blendColor(BlendMode::kHue, {.2f, .4f, .6f}, {.5f, .5f, .5f}), {.362f, .362f, .362f}, "hue of grey");
}

Rgba premultiplied(float grey, float alpha) { return {grey * alpha, grey * alpha, grey * alpha, alpha}; }

TEST(Blend, OpaqueSourceOverOpaqueBackdropIsTheBlendFunction) {
  for (int m = 0; m < kBlendModeCount; ++m) {
    auto mode = static_cast<BlendMode>(m);
    Rgb cb{.2f, .4f, .6f}, cs{.9f, .5f, .3f};
    Rgb expected = blendColor(mode, cb, cs);
    expectRgba(blendPixel(mode, {cb.r, cb.g, cb.b, 1}, {cs.r, cs.g, cs.b, 1}),
               {expected.r, expected.g, expected.b, 1}, std::string(blendModeName(mode)));
  }
  expectRgba(blendPixel(BlendMode::kMultiply, premultiplied(.5f, 1), premultiplied(.5f, 1)), premultiplied(.25f, 1),
             "multiply");
}

TEST(Blend, TransparentSourceLeavesTheBackdropAndTransparentBackdropTakesTheSource) {
  Rgba backdrop{.1f, .2f, .3f, .6f}, source{.4f, .1f, .2f, .5f};
  for (int m = 0; m < kBlendModeCount; ++m) {
    auto mode = static_cast<BlendMode>(m);
    std::string name(blendModeName(mode));
    EXPECT_EQ(blendPixel(mode, backdrop, {0, 0, 0, 0}, 0.5), backdrop) << name;
    if (mode == BlendMode::kDissolve) continue;  // draws an opaque source or nothing
    expectRgba(blendPixel(mode, {0, 0, 0, 0}, source), source, name + " over transparent");
  }
}

TEST(Blend, PartialAlphaFollowsTheW3CGeneralFormula) {
  // Cb = .5 at ab = .5, Cs = .8 at as = .5, multiply: B = .4;
  // co = (1 - ab) cs + as ab B + (1 - as) cb = .5*.4 + .25*.4 + .5*.25 = .425; ao = .75.
  expectRgba(blendPixel(BlendMode::kMultiply, premultiplied(.5f, .5f), premultiplied(.8f, .5f)),
             {.425f, .425f, .425f, .75f}, "multiply, half alpha");
  // Screen of Cs = .5 at as = .25 over Cb = .5 at ab = .8: B = .75;
  // co = .2*.125 + .25*.8*.75 + .75*.4 = .025 + .15 + .3 = .475; ao = .25 + .8*.75 = .85.
  expectRgba(blendPixel(BlendMode::kScreen, premultiplied(.5f, .8f), premultiplied(.5f, .25f)),
             {.475f, .475f, .475f, .85f}, "screen, partial alpha");
  // Normal reduces to source-over: co = cs + (1 - as) cb.
  expectRgba(blendPixel(BlendMode::kNormal, premultiplied(1, .5f), premultiplied(.2f, .5f)),
             {.1f + .25f, .1f + .25f, .1f + .25f, .75f}, "normal, partial alpha");
}

TEST(Blend, DissolvePixelIsOpaqueSourceBelowItsAlphaElseNothing) {
  Rgba backdrop = premultiplied(.2f, 1), source = premultiplied(.8f, .5f);
  expectRgba(blendPixel(BlendMode::kDissolve, backdrop, source, 0.49), premultiplied(.8f, 1), "draw below alpha");
  EXPECT_EQ(blendPixel(BlendMode::kDissolve, backdrop, source, 0.5), backdrop);
  EXPECT_EQ(blendPixel(BlendMode::kDissolve, backdrop, premultiplied(.8f, 1), 0.999), premultiplied(.8f, 1));
}

Image filled(int width, int height, Rgba pixel) {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.at(x, y) = pixel;
  return image;
}

TEST(Blend, ImageIsPlacedAtTheOffsetAndClipped) {
  Image destination = filled(3, 3, premultiplied(.5f, 1));
  Image source(2, 2);
  source.at(0, 0) = premultiplied(.1f, 1);
  source.at(1, 0) = premultiplied(.2f, 1);
  source.at(0, 1) = premultiplied(.3f, 1);
  source.at(1, 1) = premultiplied(.4f, 1);
  blendImage(destination, source, -1, 1, BlendMode::kNormal);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      Rgba expected = premultiplied(.5f, 1);
      if (x == 0 && y == 1) expected = premultiplied(.2f, 1);
      if (x == 0 && y == 2) expected = premultiplied(.4f, 1);
      EXPECT_EQ(destination.at(x, y), expected) << x << "," << y;
    }
  Image untouched = destination;
  for (auto [ox, oy] : {std::pair{INT_MAX, 0}, {INT_MIN, 0}, {0, INT_MAX}, {3, 0}, {-2, -2}})
    blendImage(destination, source, ox, oy, BlendMode::kMultiply);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(destination.at(x, y), untouched.at(x, y));
}

TEST(Blend, OpacityScalesTheSource) {
  Image destination = filled(1, 1, premultiplied(1, 1));
  blendImage(destination, filled(1, 1, premultiplied(0, 1)), 0, 0, BlendMode::kNormal, 0.25f);
  expectRgba(destination.at(0, 0), premultiplied(.75f, 1), "normal at opacity .25");
  blendImage(destination, filled(1, 1, premultiplied(0, 1)), 0, 0, BlendMode::kMultiply, 0.0f);
  expectRgba(destination.at(0, 0), premultiplied(.75f, 1), "opacity 0 changes nothing");
  for (float bad : {-0.1f, 1.5f, std::nanf("")})
    EXPECT_THROW(blendImage(destination, destination, 0, 0, BlendMode::kNormal, bad), std::invalid_argument) << bad;
}

TEST(Blend, DissolveIsDeterministicForASeedAndCoversByAlpha) {
  Image source = filled(64, 64, premultiplied(1, .5f));
  auto dissolved = [&](uint32_t seed, float opacity) {
    Image destination = filled(64, 64, premultiplied(0, 1));
    blendImage(destination, source, 0, 0, BlendMode::kDissolve, opacity, seed);
    return destination;
  };
  auto covered = [](const Image& image) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        Rgba p = image.at(x, y);
        EXPECT_TRUE(p == premultiplied(1, 1) || p == premultiplied(0, 1)) << "dissolve mixes no colours";
        count += p.r == 1;
      }
    return count;
  };
  Image a = dissolved(7, 1), b = dissolved(7, 1), c = dissolved(8, 1);
  int coveredA = covered(a);
  EXPECT_EQ(coveredA, covered(b));
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) ASSERT_EQ(a.at(x, y), b.at(x, y)) << "same seed, same pixels";
  int differing = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) differing += !(a.at(x, y) == c.at(x, y));
  EXPECT_GT(differing, 1000) << "another seed, another pattern";
  // 4096 draws at probability .5 (and .25 at opacity .5): within 6 standard deviations.
  EXPECT_NEAR(coveredA, 2048, 200);
  EXPECT_NEAR(covered(dissolved(7, .5f)), 1024, 170);
}

TEST(Blend, NamesRoundTripAndUnknownNamesAreReported) {
  std::set<std::string_view> constants, names;
  for (int m = 0; m < kBlendModeCount; ++m) {
    auto mode = static_cast<BlendMode>(m);
    constants.insert(blendModeConstantName(mode));
    names.insert(blendModeName(mode));
    EXPECT_EQ(parseBlendMode(blendModeConstantName(mode)), mode);
    EXPECT_EQ(parseBlendMode(blendModeName(mode)), mode);
  }
  EXPECT_EQ(constants.size(), 27u);
  EXPECT_EQ(names.size(), 27u);
  EXPECT_EQ(parseBlendMode("kpsBlendHardMix"), BlendMode::kHardMix);
  EXPECT_EQ(parseBlendMode("color-dodge"), BlendMode::kColorDodge);
  EXPECT_FALSE(findBlendMode("Multiply").has_value());
  try {
    parseBlendMode("kpsBlendPlasma");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown blend mode kpsBlendPlasma"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("linear-burn"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace deco
