#include "render/cairo_target.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace deco {
namespace {

// A 100 × 100 px image of the window (0, 0)–(10, 10) with a 10 px thick black line across the
// middle, from (10, 50) to (90, 50) px.
Scene thickLine() {
  Scene scene;
  scene.sceneBBox = SceneBBox{{0, 0, 0}, {10, 10, 0}};
  SceneRecorder r(scene);
  r.lineWidth(10);
  r.line({1, 5, 0}, {9, 5, 0});
  return scene;
}
const OutputOptions kWhite{.width = 100, .height = 100, .background = Color{1, 1, 1, 1}};

// Decoded PNG pixels, premultiplied ARGB as Cairo stores them.
class Image {
 public:
  explicit Image(const std::string& png) : png_(png) {
    surface_.reset(cairo_image_surface_create_from_png_stream(read, this));
  }
  cairo_status_t status() const { return cairo_surface_status(surface_.get()); }
  int width() const { return cairo_image_surface_get_width(surface_.get()); }
  int height() const { return cairo_image_surface_get_height(surface_.get()); }
  uint32_t pixel(int x, int y) const {
    cairo_surface_flush(surface_.get());
    int stride = cairo_image_surface_get_stride(surface_.get());
    const unsigned char* row = cairo_image_surface_get_data(surface_.get()) + y * stride;
    uint32_t argb;
    std::memcpy(&argb, row + 4 * x, 4);
    return argb;
  }

 private:
  static cairo_status_t read(void* closure, unsigned char* data, unsigned int length) {
    auto* self = static_cast<Image*>(closure);
    if (self->offset_ + length > self->png_.size()) return CAIRO_STATUS_READ_ERROR;
    std::memcpy(data, self->png_.data() + self->offset_, length);
    self->offset_ += length;
    return CAIRO_STATUS_SUCCESS;
  }
  struct Destroy {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  };
  const std::string& png_;
  size_t offset_ = 0;
  std::unique_ptr<cairo_surface_t, Destroy> surface_;
};

int brightness(uint32_t argb) { return (argb >> 16 & 255) + (argb >> 8 & 255) + (argb & 255); }

TEST(Png, ThickBlackLineDarkensItsPixelsAndNothingElse) {
  std::string png = renderPng(thickLine(), kWhite);
  Image image(png);
  ASSERT_EQ(image.status(), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(image.width(), 100);
  EXPECT_EQ(image.height(), 100);
  for (int x : {12, 50, 88})
    for (int y : {46, 49, 50, 53}) EXPECT_EQ(image.pixel(x, y), 0xff000000u) << x << ", " << y;
  EXPECT_EQ(image.pixel(2, 2), 0xffffffffu);    // far corner
  EXPECT_EQ(image.pixel(97, 97), 0xffffffffu);  // the other one
  EXPECT_EQ(image.pixel(50, 40), 0xffffffffu);  // above the line
  EXPECT_EQ(image.pixel(50, 60), 0xffffffffu);  // below it
  EXPECT_LT(brightness(image.pixel(7, 50)), 3 * 255);  // the round cap reaches past x = 10
}

TEST(Png, WithoutBackgroundIsTransparent) {
  Image image(renderPng(thickLine(), {.width = 100, .height = 100}));
  ASSERT_EQ(image.status(), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(image.pixel(2, 2), 0u);
  EXPECT_EQ(image.pixel(50, 50), 0xff000000u);
}

TEST(Png, YDownFlipsTheImage) {
  Scene scene;
  scene.sceneBBox = SceneBBox{{0, 0, 0}, {10, 10, 0}};
  SceneRecorder r(scene);
  r.lineWidth(10);
  r.line({1, 2, 0}, {9, 2, 0});  // 20 px from the bottom with y up, from the top with y down
  OutputOptions options = kWhite;
  Image up(renderPng(scene, options));
  EXPECT_EQ(up.pixel(50, 80), 0xff000000u);
  EXPECT_EQ(up.pixel(50, 20), 0xffffffffu);
  options.yUp = false;
  Image down(renderPng(scene, options));
  EXPECT_EQ(down.pixel(50, 20), 0xff000000u);
  EXPECT_EQ(down.pixel(50, 80), 0xffffffffu);
}

TEST(Png, SameSceneGivesTheSameBytes) {
  EXPECT_EQ(renderPng(thickLine(), kWhite), renderPng(thickLine(), kWhite));
}

TEST(Pdf, IsAPdfAndTheSameBytesEveryTime) {
  std::string first = renderPdf(thickLine(), kWhite);
  ASSERT_GE(first.size(), 5u);
  EXPECT_EQ(first.substr(0, 5), "%PDF-");
  EXPECT_NE(first.find("%%EOF"), std::string::npos);
  EXPECT_NE(first.find("/CreationDate ("), std::string::npos);
  EXPECT_NE(first.find("20000101000000Z)"), std::string::npos);  // kPdfCreationDate, not now
  EXPECT_EQ(first, renderPdf(thickLine(), kWhite));
}

TEST(CairoTargets, RefuseOversizedOutput) {
  for (OutputOptions options : {OutputOptions{.width = 16385, .height = 10},
                                OutputOptions{.width = 16384, .height = 16000}}) {
    for (auto render : {renderPng, renderPdf}) {
      try {
        render(thickLine(), options);
        ADD_FAILURE() << "no error for " << options.width << " × " << options.height;
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("16384 px per side and 256000000 px in total"),
                  std::string::npos)
            << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace deco
