// Tests of the banded pattern fill (render/pattern_bands.h): placements that cross the 16-row
// band boundaries, rotated, scaled (mipmapped and magnified), tinted, under several pattern blend
// modes, through a selection, into a layer whose last band is short, draw bit for bit what one
// pass into the whole layer draws, band by band into buffers of a band's size; Dissolve and
// vector primitives are left to the one pass; encodePatternFillPng writes the one pass's bytes
// for every kind of fill, and renderPatternFill draws a fill by bands with the one pass's pixels.
#include "render/pattern_bands.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "core/constants.h"
#include "core/prng.h"
#include "render/pattern_canvas.h"

namespace deco {
namespace {

constexpr int kWidth = 97, kHeight = 61;  // bands of 16, 16, 16 and 13 rows

struct Fixture {
  Scene scene;
  uint32_t gradient = 0;  // 16 × 16, translucent, a transparent border
  Fixture() {
    scene.images = std::make_shared<ImageLibrary>();
    auto g = std::make_shared<Image>(16, 16);
    for (int y = 1; y < 15; ++y)
      for (int x = 1; x < 15; ++x) {
        float a = 0.3f + 0.05f * static_cast<float>(x);
        g->at(x, y) = {a * static_cast<float>(x) / 16, a * static_cast<float>(y) / 16, a * 0.5f, a};
      }
    gradient = scene.images->add(g);
  }
};

// `count` placements of the gradient at seeded places, angles and scales (0.1 to 4), the fill
// colour and the pattern's blend mode changing from one to the next; `dissolveEvery` > 0 makes
// every so many a Dissolve placement.
void placeMany(Fixture& f, int count, int dissolveEvery = 0) {
  SceneRecorder r(f.scene);
  Prng prng(5);
  const int modes[] = {k::psBlendNormal, k::psBlendMultiply, k::psBlendScreen, k::psBlendOverlay};
  for (int i = 0; i < count; ++i) {
    r.pushMatrix();
    r.translate({prng.nextDouble() * kWidth, prng.nextDouble() * kHeight, 0});
    r.multMatrix(Frame::rotation(prng.nextDouble() * 360, {0, 0, 1}));
    double s = 0.1 + 3.9 * prng.nextDouble();
    r.multMatrix(Frame::scaling({s, s, 1}));
    r.translate({-8, -8, 0});
    r.color(ColorKind::Fill, {prng.nextDouble(), prng.nextDouble(), prng.nextDouble(), prng.nextDouble()});
    bool dissolve = dissolveEvery > 0 && i % dissolveEvery == 0;
    r.setParameter(k::psPatternBlendMode, dissolve ? k::psBlendDissolve : modes[i % 4]);
    r.image(f.gradient);
    r.popMatrix();
  }
}

// The one pass: every placement drawn over the whole layer in order by a PatternCanvas (what
// renderPatternFill does for a fill that cannot be drawn by bands).
void onePass(const Scene& scene, Image& layer, const std::vector<float>* coverage = nullptr, uint32_t seed = 1) {
  PatternCanvas canvas(layer, *scene.images, scene.instances, coverage, seed);
  replay(scene.frame, canvas);
}

std::vector<float> gradientSelection() {
  std::vector<float> coverage(static_cast<size_t>(kWidth * kHeight));
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) coverage[static_cast<size_t>(y * kWidth + x)] = std::fmod(0.013f * static_cast<float>(x * y), 1.0f);
  return coverage;
}

TEST(PatternBands, PlacementsAcrossBandBoundariesDrawAsInOnePass) {
  Fixture f;
  placeMany(f, 150);
  std::vector<float> selection = gradientSelection();
  for (const std::vector<float>* coverage : std::vector<const std::vector<float>*>{nullptr, &selection}) {
    Image whole(kWidth, kHeight);
    onePass(f.scene, whole, coverage);
    std::unique_ptr<PatternBands> bands = PatternBands::record(f.scene, kWidth, kHeight, coverage);
    ASSERT_TRUE(bands);
    ASSERT_EQ(bands->bandCount(), 4);
    int differing = 0, drawn = 0;
    for (int band = 0; band < bands->bandCount(); ++band) {
      int top = band * PatternBands::kBandRows, rows = std::min(PatternBands::kBandRows, kHeight - top);
      std::vector<Rgba> pixels(static_cast<size_t>(rows * kWidth));  // just the band, transparent
      bands->drawBand(band, pixels.data());
      for (int y = top; y < top + rows; ++y)
        for (int x = 0; x < kWidth; ++x) {
          const Rgba& p = pixels[static_cast<size_t>((y - top) * kWidth + x)];
          if (std::memcmp(&p, &whole.at(x, y), sizeof p) != 0) ++differing;
          if (p.a > 0) ++drawn;
        }
    }
    EXPECT_EQ(differing, 0) << "pixels that differ from the one pass";
    EXPECT_GT(drawn, kWidth * kHeight / 2);
  }
}

// Each band's rows as they are: drawing onto a band keeps what is under the placements.
TEST(PatternBands, ABandIsDrawnOntoTheRowsAsTheyAre) {
  Fixture f;
  placeMany(f, 40);
  Image whole(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) whole.at(x, y) = {0, 0.25f, 0.5f, 0.5f};
  Image banded = whole;
  onePass(f.scene, whole);
  std::unique_ptr<PatternBands> bands = PatternBands::record(f.scene, kWidth, kHeight);
  ASSERT_TRUE(bands);
  for (int band = 0; band < bands->bandCount(); ++band) bands->drawBand(band, &banded.at(0, band * PatternBands::kBandRows));
  EXPECT_EQ(std::memcmp(banded.data(), whole.data(), sizeof(Rgba) * kWidth * kHeight), 0);
}

TEST(PatternBands, DissolveAndVectorPrimitivesAreLeftToTheOnePass) {
  Fixture mode;
  placeMany(mode, 20, 7);
  EXPECT_FALSE(PatternBands::record(mode.scene, kWidth, kHeight));

  Fixture tint;
  {
    SceneRecorder r(tint.scene);
    r.setParameter(k::psColorBlendMode, k::psBlendDissolve);
    r.color(ColorKind::Fill, {1, 0, 0, 0});  // alpha 0: the tint changes nothing, draws nothing
    r.image(tint.gradient);
  }
  EXPECT_TRUE(PatternBands::record(tint.scene, kWidth, kHeight));
  {
    SceneRecorder r(tint.scene);
    r.color(ColorKind::Fill, {1, 0, 0, 0.5});
    r.image(tint.gradient);
  }
  EXPECT_FALSE(PatternBands::record(tint.scene, kWidth, kHeight));

  Fixture vector;
  placeMany(vector, 5);
  {
    SceneRecorder r(vector.scene);
    r.color(ColorKind::Fill, {0, 0, 1, 1});
    r.circle({20, 20, 0}, 10);
  }
  EXPECT_FALSE(PatternBands::record(vector.scene, kWidth, kHeight));
}

TEST(PatternBands, TheEncodedFillIsTheOnePassLayersPng) {
  Fixture banded, dissolve, vector;
  placeMany(banded, 150);
  placeMany(dissolve, 60, 5);
  placeMany(vector, 30);
  {
    SceneRecorder r(vector.scene);
    r.color(ColorKind::Fill, {0, 0, 1, 0.5});
    r.circle({40, 30, 0}, 20);
  }
  std::vector<float> coverage = gradientSelection();
  for (const Scene* scene : {&banded.scene, &dissolve.scene, &vector.scene})
    for (const std::vector<float>* selection : std::vector<const std::vector<float>*>{nullptr, &coverage}) {
      Image whole(kWidth, kHeight);
      onePass(*scene, whole, selection, 3);
      EXPECT_TRUE(encodePatternFillPng(*scene, kWidth, kHeight, selection, 3) == whole.encode(ImageFileFormat::kPng));
    }
  // A fill taller than a few bands, as the pipeline's buffers rotate.
  Scene tall;
  tall.images = banded.scene.images;
  {
    SceneRecorder r(tall);
    for (int i = 0; i < 40; ++i) {
      r.pushMatrix();
      r.translate({3.0 * i, 9.7 * i, 0});
      r.multMatrix(Frame::rotation(11.0 * i, {0, 0, 1}));
      r.image(banded.gradient);
      r.popMatrix();
    }
  }
  Image whole(120, 400);
  onePass(tall, whole);
  EXPECT_TRUE(encodePatternFillPng(tall, 120, 400) == whole.encode(ImageFileFormat::kPng));
}

TEST(PatternBands, RenderPatternFillDrawsByBandsTheOnePassPixels) {
  Fixture f;
  placeMany(f, 150);
  std::vector<float> selection = gradientSelection();
  Image whole(kWidth, kHeight), rendered(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) whole.at(x, y) = rendered.at(x, y) = {0.1f, 0.2f, 0.3f, 0.4f};
  onePass(f.scene, whole, &selection);
  renderPatternFill(f.scene, rendered, &selection);
  EXPECT_EQ(std::memcmp(rendered.data(), whole.data(), sizeof(Rgba) * kWidth * kHeight), 0);
}

}  // namespace
}  // namespace deco
