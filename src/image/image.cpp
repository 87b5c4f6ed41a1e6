#include "image/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include <zlib.h>

#include "core/atomic_file.h"
#include "core/regular_file.h"

namespace {
// PNG's deflate stream by zlib at its fastest level instead of stb's own compressor (several
// times slower on a fill-sized layer: 4096 × 4096 took seconds); malloc'ed, as stb frees it.
unsigned char* deflateFast(unsigned char* data, int length, int* outLength, int /*quality*/) {
  uLongf size = compressBound(static_cast<uLong>(length));
  auto* out = static_cast<unsigned char*>(std::malloc(size));
  if (out && compress2(out, &size, data, static_cast<uLong>(length), Z_BEST_SPEED) == Z_OK) {
    *outLength = static_cast<int>(size);
    return out;
  }
  std::free(out);
  return nullptr;
}
}  // namespace

// The one translation unit that holds stb's implementations (Debian libstb-dev).
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_TGA
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#define STBIW_ZLIB_COMPRESS deflateFast
#include <stb/stb_image_write.h>

namespace deco {
namespace {

// Straight-alpha channels scaled to [0, 1] → premultiplied pixels.
template <typename Channel>
void fillPremultiplied(Image& image, const Channel* straight, float scale) {
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Channel* p = straight + 4 * (static_cast<size_t>(y) * image.width() + x);
      float a = p[3] * scale;
      image.at(x, y) = {p[0] * scale * a, p[1] * scale * a, p[2] * scale * a, a};
    }
}

// Rounded to nearest, halves up (std::lround's result for these non-negative values, without
// its libm call per channel).
uint8_t toByte(float v) { return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}

// A premultiplied pixel → straight 8-bit RGBA, rounded to nearest.
void toStraight(const Rgba& p, uint8_t* out) {
  float inverse = p.a > 0 ? 1.0f / p.a : 0.0f;
  out[0] = toByte(p.r * inverse);
  out[1] = toByte(p.g * inverse);
  out[2] = toByte(p.b * inverse);
  out[3] = toByte(p.a);
}

// Straight 8-bit RGBA rows, top row first, as PNG or TGA.
std::string encodeStraight(const uint8_t* straight, int width, int height, ImageFileFormat format) {
  std::string encoded;
  // One row filter for every row (Up: on filled layers about as small as stb's per-row choice
  // among all five, at a fraction of the time).
  stbi_write_force_png_filter = 2;
  int ok = format == ImageFileFormat::kPng
               ? stbi_write_png_to_func(appendBytes, &encoded, width, height, 4, straight, width * 4)
               : stbi_write_tga_to_func(appendBytes, &encoded, width, height, 4, straight);
  if (!ok) throw std::runtime_error("image encoding failed");
  return encoded;
}

std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

void Image::checkSize(int64_t width, int64_t height, const char* what) {
  auto size = [&] { return std::string(what) + " size " + std::to_string(width) + "x" + std::to_string(height); };
  if (width < 1 || height < 1) throw std::invalid_argument(size() + " is empty (each side must be at least 1)");
  if (width > kMaxSide || height > kMaxSide || width * height > kMaxPixels)
    throw std::invalid_argument(size() + " is too large (at most " + std::to_string(kMaxSide) + " per side and " +
                                std::to_string(kMaxPixels) + " pixels)");
}

Image::Image(int width, int height) : width_(width), height_(height) {
  checkSize(width, height, "image");
  pixels_.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
}

Image Image::load(const std::filesystem::path& path) { return decode(readRegularFile(path, kImageFile), path.string()); }

Image Image::decode(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) throw std::runtime_error(name + ": cannot load image: the file is empty");
  if (bytes.size() > static_cast<size_t>(INT32_MAX)) throw std::runtime_error(name + ": image file too large");
  auto data = reinterpret_cast<const stbi_uc*>(bytes.data());
  int length = static_cast<int>(bytes.size());
  auto fail = [&](const char* reason) {
    return std::runtime_error(name + ": cannot load image: " + (reason ? reason : "unknown error"));
  };
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(data, length, &width, &height, &channels)) throw fail(stbi_failure_reason());
  try {
    checkSize(width, height, "image");
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(name + ": cannot load image: " + e.what());
  }
  // The image is made once the pixels decoded: a header alone does not allocate its size.
  auto premultiplied = [&](auto* pixels, float scale) {
    if (!pixels) throw fail(stbi_failure_reason());
    std::unique_ptr<void, void (*)(void*)> owned(pixels, stbi_image_free);
    Image image(width, height);
    fillPremultiplied(image, pixels, scale);
    return image;
  };
  if (stbi_is_16_bit_from_memory(data, length))
    return premultiplied(stbi_load_16_from_memory(data, length, &width, &height, &channels, 4), 1.0f / 65535.0f);
  return premultiplied(stbi_load_from_memory(data, length, &width, &height, &channels, 4), 1.0f / 255.0f);
}

std::string Image::encode(ImageFileFormat format) const {
  std::vector<uint8_t> straight(pixels_.size() * 4);
  for (size_t i = 0; i < pixels_.size(); ++i) toStraight(pixels_[i], &straight[4 * i]);
  return encodeStraight(straight.data(), width_, height_, format);
}

std::string encodeBottomUpPremultipliedPng(const uint8_t* pixels, int width, int height) {
  Image::checkSize(width, height, "image");
  auto rowBytes = static_cast<size_t>(width) * 4;
  std::vector<uint8_t> straight(rowBytes * static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = pixels + static_cast<size_t>(height - 1 - y) * rowBytes;
    uint8_t* out = &straight[static_cast<size_t>(y) * rowBytes];
    for (int x = 0; x < 4 * width; x += 4)
      toStraight({row[x] / 255.0f, row[x + 1] / 255.0f, row[x + 2] / 255.0f, row[x + 3] / 255.0f}, out + x);
  }
  return encodeStraight(straight.data(), width, height, ImageFileFormat::kPng);
}

void Image::save(const std::filesystem::path& path) const {
  std::string ext = lowercaseExtension(path);
  if (ext != ".png" && ext != ".tga")
    throw std::runtime_error(path.string() + ": cannot save image: unknown format '" + ext + "' (use .png or .tga)");
  std::string encoded;
  try {
    encoded = encode(ext == ".png" ? ImageFileFormat::kPng : ImageFileFormat::kTga);
  } catch (const std::runtime_error&) {
    throw std::runtime_error(path.string() + ": cannot save image: encoding failed");
  }
  writeFileAtomically(path, encoded);
}

}  // namespace deco
