#include "image/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include <sys/mman.h>

#include "core/atomic_file.h"
#include "core/regular_file.h"
#include "image/pixel4.h"
#include "image/png_encoder.h"


// The one translation unit that holds stb's implementations (Debian libstb-dev).
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_TGA
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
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

// `count` premultiplied pixels as straight-alpha bytes: colour divided by alpha (0 where alpha
// is 0), each channel clamped to [0, 1] and rounded to nearest, halves up (std::lround's result
// for these non-negative values), four channels at a time.
void straightBytes(const Rgba* pixels, size_t count, uint8_t* out) {
  using Lanes = int __attribute__((vector_size(16)));
  for (size_t i = 0; i < count; ++i) {
    Pixel4 p = loadPixel(pixels[i]);
    float inverse = p[3] > 0 ? 1.0f / p[3] : 0.0f;
    Pixel4 v = p * Pixel4{inverse, inverse, inverse, 1.0f};
    v = v < 0.0f ? Pixel4{} : (1.0f < v ? Pixel4{} + 1.0f : v);  // std::clamp(v, 0, 1)
    Lanes bytes = __builtin_convertvector(v * 255.0f + 0.5f, Lanes);
    for (int c = 0; c < 4; ++c) out[4 * i + static_cast<size_t>(c)] = static_cast<uint8_t>(bytes[c]);
  }
}

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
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

namespace {
// Beyond this the pixels are mapped pages (2 MiB: one transparent huge page).
constexpr size_t kMappedBytes = size_t{2} << 20;
size_t mappedLength(size_t count) { return (count * sizeof(Rgba) + kMappedBytes - 1) / kMappedBytes * kMappedBytes; }
}  // namespace

std::unique_ptr<Rgba[], Image::Release> Image::allocatePixels(size_t count) {
  void* memory;
  if (count * sizeof(Rgba) < kMappedBytes) {
    memory = std::calloc(count, sizeof(Rgba));
    if (!memory) throw std::bad_alloc();
  } else {
    // Anonymous pages read as zero until written: no fill pass. Huge pages cut the page faults
    // of a 4096 × 4096 layer from 65536 to 128 where the kernel grants them (a hint only).
    memory = mmap(nullptr, mappedLength(count), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(memory, mappedLength(count), MADV_HUGEPAGE);
#endif
  }
  return {static_cast<Rgba*>(memory), Release{count}};
}

void Image::Release::operator()(Rgba* pixels) const {
  if (count * sizeof(Rgba) < kMappedBytes)
    std::free(pixels);
  else
    munmap(pixels, mappedLength(count));
}

Image::Image(int width, int height) : width_(width), height_(height) {
  checkSize(width, height, "image");
  pixels_ = allocatePixels(pixelCount());
}

Image::Image(const Image& other) : width_(other.width_), height_(other.height_), pixels_(allocatePixels(other.pixelCount())) {
  std::memcpy(static_cast<void*>(pixels_.get()), other.pixels_.get(), pixelCount() * sizeof(Rgba));
}

Image& Image::operator=(const Image& other) {
  if (this != &other) *this = Image(other);
  return *this;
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
  if (format == ImageFileFormat::kPng) return encodePremultipliedPng(width_, height_, [&](int y) { return &at(0, y); });
  std::vector<uint8_t> straight(pixelCount() * 4);
  for (int y = 0; y < height_; ++y)
    straightBytes(&at(0, y), static_cast<size_t>(width_), straight.data() + static_cast<size_t>(y) * static_cast<size_t>(width_) * 4);
  std::string encoded;
  if (!stbi_write_tga_to_func(appendBytes, &encoded, width_, height_, 4, straight.data())) throw std::runtime_error("image encoding failed");
  return encoded;
}

std::string encodePremultipliedPng(int width, int height, const std::function<const Rgba*(int y)>& row) {
  return encodeRgbaPng(width, height, [&](int y, uint8_t* bytes) { straightBytes(row(y), static_cast<size_t>(width), bytes); });
}

std::string encodeBottomUpPremultipliedPng(const uint8_t* pixels, int width, int height) {
  Image::checkSize(width, height, "image");
  auto rowBytes = static_cast<size_t>(width) * 4;
  std::vector<Rgba> premultiplied(static_cast<size_t>(width));
  auto row = [&](int y) {
    const uint8_t* source = pixels + static_cast<size_t>(height - 1 - y) * rowBytes;
    for (size_t x = 0; x < premultiplied.size(); ++x)
      premultiplied[x] = {source[4 * x] / 255.0f, source[4 * x + 1] / 255.0f, source[4 * x + 2] / 255.0f, source[4 * x + 3] / 255.0f};
    return premultiplied.data();
  };
  return encodePremultipliedPng(width, height, row);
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
