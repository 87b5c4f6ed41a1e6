// Image: the pixel container behind the paper's Image object (Appendix F) and the pattern-fill
// layer. Pixels are RGBA floats, colour PREMULTIPLIED by alpha, nominally in [0, 1] (a valid
// pixel has 0 <= r, g, b <= a <= 1). Layout: row-major, top row first, no padding; pixel (x, y)
// is the four floats r, g, b, a at data()[4 * (y * width + x)]. Files are stored unpremultiplied
// (straight alpha), as PNG and TGA are; load converts 8- and 16-bit PNG and 8-bit TGA to this
// layout, save writes 8-bit PNG or TGA through AtomicFile so a failed save leaves no file.
// Storage: a new image's pixels are zero pages the kernel hands out on first touch (mmap, with
// transparent huge pages asked for beyond 2 MiB): no zero-fill pass, and what is never drawn
// (a fill's untouched area) costs neither time nor memory until it is read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace deco {

// One premultiplied pixel.
struct Rgba {
  float r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

enum class ImageFileFormat { kPng, kTga };

class Image {
 public:
  // Size limits: every side at least 1 and at most kMaxSide, at most kMaxPixels pixels in all
  // (8192 x 8192, 1 GiB of floats).
  static constexpr int kMaxSide = 65536;
  static constexpr int64_t kMaxPixels = int64_t{1} << 26;

  // A transparent image; throws std::invalid_argument naming the size if it is out of limits.
  Image(int width, int height);
  Image(const Image& other);
  Image& operator=(const Image& other);
  Image(Image&&) noexcept = default;
  Image& operator=(Image&&) noexcept = default;

  // Reads a PNG (8 or 16 bits per channel, any colour type) or TGA file; throws
  // std::runtime_error naming the file and the reason (missing, unreadable, corrupt, too large).
  static Image load(const std::filesystem::path& path);
  // The same for a file's bytes; `name` stands for the file in messages.
  static Image decode(std::string_view bytes, const std::string& name);
  // Writes 8-bit RGBA, PNG or TGA by the extension (.png / .tga, any case); colour is
  // unpremultiplied and rounded to nearest. Throws std::runtime_error naming the file.
  void save(const std::filesystem::path& path) const;
  // The bytes save writes (deterministic: the same pixels give the same bytes; PNG with the Up
  // filter and zlib's fastest level); throws std::runtime_error if encoding fails.
  std::string encode(ImageFileFormat format) const;

  int width() const { return width_; }
  int height() const { return height_; }

  // Unchecked access; 0 <= x < width, 0 <= y < height.
  Rgba& at(int x, int y) { return pixels_[index(x, y)]; }
  const Rgba& at(int x, int y) const { return pixels_[index(x, y)]; }
  float* data() { return &pixels_.get()->r; }
  const float* data() const { return &pixels_.get()->r; }

  // Throws std::invalid_argument naming `what` and the size if width x height is out of limits.
  static void checkSize(int64_t width, int64_t height, const char* what);

 private:
  size_t index(int x, int y) const { return static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x); }

  size_t pixelCount() const { return static_cast<size_t>(width_) * static_cast<size_t>(height_); }

  // Unmaps (or frees) what allocatePixels returned for `count` pixels.
  struct Release {
    size_t count;
    void operator()(Rgba* pixels) const;
  };
  // `count` transparent pixels; throws std::bad_alloc.
  static std::unique_ptr<Rgba[], Release> allocatePixels(size_t count);

  int width_, height_;
  std::unique_ptr<Rgba[], Release> pixels_;
};

static_assert(sizeof(Rgba) == 4 * sizeof(float), "Rgba must alias four floats of Image::data()");

// The bytes Image::encode(kPng) writes for the width × height image whose row y (top first,
// width pixels) `row(y)` points to. Rows are asked for in order, each once, so they may be made
// as they are asked for (render/pattern_bands.h). Throws as encode does, and what `row` throws.
std::string encodePremultipliedPng(int width, int height, const std::function<const Rgba*(int y)>& row);

// 8-bit premultiplied RGBA pixels, width × 4 bytes a row, rows from the bottom up (as OpenGL's
// glReadPixels gives them), as PNG: the bytes Image::encode writes for the image of these pixels
// (each channel / 255, the top row first), without making that image. Throws as encode does.
std::string encodeBottomUpPremultipliedPng(const uint8_t* pixels, int width, int height);

}  // namespace deco
