// Tests of deco::Image (src/image/image.h): size limits, PNG and TGA round trips through 8-bit
// files, 16-bit and grey PNG input (written here by a minimal encoder: stored deflate blocks), and every
// load/save error path naming the file, with no file left behind by a failed save.
#include "image/image.h"
#include "core/resident_memory.h"
#include "core/sha256.h"
#include "../support/test_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace deco {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::makeTestFolder();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path file(const std::string& name) const { return dir_ / name; }
  void write(const fs::path& path, const std::string& bytes) const {
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }
  fs::path dir_;
};

// Expects `f` to throw std::exception whose message contains every one of `parts`.
template <typename F>
void expectError(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const std::exception& e) {
    for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

// --- A minimal PNG encoder (any bit depth, RGBA), for inputs stb_image_write cannot produce. ---

uint32_t crc32(const std::string& bytes) {
  uint32_t crc = 0xffffffffu;
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void appendBigEndian(std::string& out, uint32_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

void appendChunk(std::string& png, const std::string& type, const std::string& data) {
  appendBigEndian(png, static_cast<uint32_t>(data.size()), 4);
  png += type + data;
  appendBigEndian(png, crc32(type + data), 4);
}

// PNG colour types used here, with their channel counts.
struct PngFormat {
  int bitDepth, colourType, channels;
};
constexpr PngFormat kRgba16{16, 6, 4}, kGrey8{8, 0, 1}, kGreyAlpha16{16, 4, 2};

// The signature and IHDR of a PNG.
std::string pngHeader(uint32_t width, uint32_t height, PngFormat format) {
  std::string header;
  appendBigEndian(header, width, 4);
  appendBigEndian(header, height, 4);
  header.push_back(static_cast<char>(format.bitDepth));
  header.push_back(static_cast<char>(format.colourType));
  header += std::string(3, '\0');  // deflate, filter method 0, no interlace
  std::string png = "\x89PNG\r\n\x1a\n";
  appendChunk(png, "IHDR", header);
  return png;
}

// `samples` row-major, width * height * channels of them, big-endian in the file.
std::string encodePng(uint32_t width, uint32_t height, PngFormat format, const std::vector<uint16_t>& samples) {
  std::string raw;
  uint32_t perRow = width * static_cast<uint32_t>(format.channels);
  for (uint32_t y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (uint32_t i = 0; i < perRow; ++i) appendBigEndian(raw, samples[y * perRow + i], format.bitDepth / 8);
  }
  std::string zlib = "\x78\x01";
  zlib.push_back(1);  // one final stored block (raw stays below 64 KiB here)
  zlib.push_back(static_cast<char>(raw.size() & 0xff));
  zlib.push_back(static_cast<char>(raw.size() >> 8));
  zlib.push_back(static_cast<char>(~raw.size() & 0xff));
  zlib.push_back(static_cast<char>((~raw.size() >> 8) & 0xff));
  zlib += raw;
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  appendBigEndian(zlib, (b << 16) | a, 4);
  std::string png = pngHeader(width, height, format);
  appendChunk(png, "IDAT", zlib);
  appendChunk(png, "IEND", "");
  return png;
}

TEST(Image, StartsTransparentWithTheDocumentedLayout) {
  Image image(3, 2);
  EXPECT_EQ(image.width(), 3);
  EXPECT_EQ(image.height(), 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(image.at(x, y), (Rgba{0, 0, 0, 0}));
  image.at(2, 1) = {.1f, .2f, .3f, .4f};
  const float* p = image.data() + 4 * (1 * 3 + 2);
  EXPECT_EQ(p[0], .1f);
  EXPECT_EQ(p[1], .2f);
  EXPECT_EQ(p[2], .3f);
  EXPECT_EQ(p[3], .4f);
}

// The shaded PNG's shortcut (render/gl_target.cpp): OpenGL's bottom-up premultiplied bytes
// encoded straight are the bytes of the Image they make, for every colour and alpha byte.
TEST(Image, BottomUpPremultipliedBytesEncodeAsTheirImage) {
  const int width = 256, height = 257;  // x: a colour byte, y: an alpha byte (and one more row)
  std::vector<uint8_t> bottomUp(static_cast<size_t>(width) * height * 4);
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      uint8_t alpha = static_cast<uint8_t>(y), colour[3] = {static_cast<uint8_t>(x), static_cast<uint8_t>(255 - x),
                                                            static_cast<uint8_t>(x / 2)};
      uint8_t* p = &bottomUp[(static_cast<size_t>(height - 1 - y) * width + x) * 4];
      p[0] = colour[0], p[1] = colour[1], p[2] = colour[2], p[3] = alpha;
      image.at(x, y) = {colour[0] / 255.0f, colour[1] / 255.0f, colour[2] / 255.0f, alpha / 255.0f};
    }
  EXPECT_EQ(encodeBottomUpPremultipliedPng(bottomUp.data(), width, height), image.encode(ImageFileFormat::kPng));
  EXPECT_THROW(encodeBottomUpPremultipliedPng(bottomUp.data(), 0, height), std::invalid_argument);
}

TEST(Image, ZeroAndEnormousSizesAreRefused) {
  expectError([] { Image(0, 5); }, {"image size 0x5", "empty"});
  expectError([] { Image(5, -1); }, {"image size 5x-1", "empty"});
  expectError([] { Image(Image::kMaxSide + 1, 1); }, {"too large", "65536 per side"});
  expectError([] { Image(10000, 10000); }, {"image size 10000x10000", "too large"});
  Image::checkSize(8192, 8192, "fill");
  expectError([] { Image::checkSize(8193, 8192, "--size"); }, {"--size size 8193x8192 is too large"});
}

// A 4096 × 4096 layer (256 MiB of floats) is zero pages until drawn: making one, drawing a
// corner and reading a row back costs a few MiB of resident memory, not the whole layer (the
// vector it was before filled every pixel with zeros: 256 MiB resident at once).
TEST(ImageStorage, ALargeImageTakesMemoryOnlyWhereItIsWritten) {
  size_t before = residentMemoryBytes(0).value();
  Image layer(4096, 4096);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) layer.at(x, y) = {0.5f, 0.25f, 0, 0.5f};
  float sum = 0;
  for (int x = 0; x < 4096; ++x) sum += layer.at(x, 4000).a;  // untouched: transparent
  size_t after = residentMemoryBytes(0).value();
  EXPECT_EQ(sum, 0);
  EXPECT_EQ(layer.at(63, 63), (Rgba{0.5f, 0.25f, 0, 0.5f}));
  EXPECT_LT(after - std::min(after, before), size_t{32} << 20) << "resident memory grew by " << (after - before) << " bytes";
}

TEST(ImageStorage, CopiesAreDeepAndMovesLeaveTheSource) {
  for (int side : {3, 1024}) {  // allocated, and mapped (beyond 2 MiB)
    Image image(side, side);
    image.at(side - 1, side - 1) = {.1f, .2f, .3f, .4f};
    Image copy = image;
    copy.at(0, 0) = {1, 1, 1, 1};
    EXPECT_EQ(image.at(0, 0), (Rgba{}));
    EXPECT_EQ(copy.at(side - 1, side - 1), (Rgba{.1f, .2f, .3f, .4f}));
    Image assigned(1, 1);
    assigned = copy;
    EXPECT_EQ(assigned.width(), side);
    EXPECT_EQ(assigned.at(0, 0), (Rgba{1, 1, 1, 1}));
    Image moved = std::move(copy);
    EXPECT_EQ(moved.at(side - 1, side - 1), (Rgba{.1f, .2f, .3f, .4f}));
  }
}

// The encoder's bytes are pinned: SHA-256 of what the stb_image_write encoder (Up filter, zlib
// level 1) wrote for these images before PNG encoding was streamed, so every earlier PNG (the
// fill goldens, images embedded in SVG goldens) keeps its bytes.
Image encodingSample(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float a = static_cast<float>((x * 7 + y * 13) % 256) / 255.0f;
      float r = static_cast<float>(x) / static_cast<float>(width - 1), g = static_cast<float>(y) / static_cast<float>(height - 1);
      float b = static_cast<float>((x ^ y) & 15) / 15.0f;
      image.at(x, y) = {r * a, g * a, b * a, a};
    }
  image.at(0, 0) = {2.0f, -1.0f, 0.5f, 1.5f};  // out of range: clamped
  image.at(1, 0) = {0.3f, 0.2f, 0.1f, 0.0f};   // colour without alpha
  return image;
}

TEST(ImageEncoding, BytesAreThoseEarlierOutputsWereWrittenWith) {
  Image sample = encodingSample(61, 37);
  EXPECT_EQ(sha256Hex(sample.encode(ImageFileFormat::kPng)), "47c5113916b9cd3af9f0677f5b530eb3aa4e9537dce8747f726f1a8543be39f5");
  EXPECT_EQ(sha256Hex(sample.encode(ImageFileFormat::kTga)), "69ab39b8b2cd8ff5e81a2104c0adae82a9b48814b4047d0c0286a682453df696");
  Image sparse(1024, 700);  // mapped storage, mostly transparent
  for (int y = 300; y < 340; ++y)
    for (int x = 500; x < 620; ++x) sparse.at(x, y) = {0.25f, 0.5f * static_cast<float>(x - 500) / 120.0f, 0.1f, 0.5f};
  EXPECT_EQ(sha256Hex(sparse.encode(ImageFileFormat::kPng)), "857fd6a722312257871c775930b53d47a645e388dcda156cdc6c6e6d032b1a02");
}

// Straight 8-bit values, premultiplied the way load does it, so save → load is exact.
Image gradient() {
  Image image(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      float a = static_cast<float>(y == 0 ? 255 : 40 + 50 * x) * (1.0f / 255.0f);
      auto channel = [&](int v) { return static_cast<float>(v) * (1.0f / 255.0f) * a; };
      image.at(x, y) = {channel(50 * x), channel(255 - 60 * y), channel(17 * x + 3 * y), a};
    }
  image.at(4, 2) = {0, 0, 0, 0};
  return image;
}

void expectSamePixels(const Image& actual, const Image& expected) {
  ASSERT_EQ(actual.width(), expected.width());
  ASSERT_EQ(actual.height(), expected.height());
  for (int y = 0; y < expected.height(); ++y)
    for (int x = 0; x < expected.width(); ++x) {
      Rgba p = actual.at(x, y), q = expected.at(x, y);
      EXPECT_NEAR(p.r, q.r, 1e-6f) << x << "," << y;
      EXPECT_NEAR(p.g, q.g, 1e-6f) << x << "," << y;
      EXPECT_NEAR(p.b, q.b, 1e-6f) << x << "," << y;
      EXPECT_NEAR(p.a, q.a, 1e-6f) << x << "," << y;
    }
}

TEST_F(ImageFiles, PngAndTgaRoundTripEightBitPixels) {
  Image image = gradient();
  for (const char* name : {"out.png", "out.tga", "upper.PNG"}) {
    image.save(file(name));
    expectSamePixels(Image::load(file(name)), image);
  }
  // Straight alpha in the file: an opaque row's bytes are the colour itself.
  std::ifstream in(file("out.png"), std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_EQ(head, "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(entries().size(), 3u) << "no temporary files left";
}

TEST_F(ImageFiles, SaveRoundsColourToNearestAndWritesIdenticalBytes) {
  Image image(1, 1);
  image.at(0, 0) = {0.5f * 0.5f, 1.002f * 0.5f, -0.1f, 0.5f};  // straight .5, over-range, negative
  image.save(file("a.png"));
  image.save(file("b.png"));
  Rgba p = Image::load(file("a.png")).at(0, 0);
  EXPECT_NEAR(p.a, 128.0f / 255, 1e-6f);
  EXPECT_NEAR(p.r, 128.0f / 255 * p.a, 1e-6f);
  EXPECT_NEAR(p.g, 1.0f * p.a, 1e-6f);
  EXPECT_EQ(p.b, 0.0f);
  auto bytes = [&](const char* name) {
    std::ifstream in(file(name), std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes("a.png"), bytes("b.png"));
}

TEST_F(ImageFiles, SixteenBitPngKeepsItsPrecision) {
  std::vector<uint16_t> samples = {1000, 0x1234, 65535, 65535,  // opaque, values between 8-bit steps
                                   65535, 0, 32768, 0x8001,     // about half alpha
                                   12345, 54321, 7, 0};         // transparent
  write(file("deep.png"), encodePng(3, 1, kRgba16, samples));
  Image image = Image::load(file("deep.png"));
  ASSERT_EQ(image.width(), 3);
  ASSERT_EQ(image.height(), 1);
  for (int x = 0; x < 3; ++x) {
    float a = samples[4 * x + 3] / 65535.0f;
    Rgba p = image.at(x, 0);
    EXPECT_NEAR(p.r, samples[4 * x] / 65535.0f * a, 1e-7f) << x;
    EXPECT_NEAR(p.g, samples[4 * x + 1] / 65535.0f * a, 1e-7f) << x;
    EXPECT_NEAR(p.b, samples[4 * x + 2] / 65535.0f * a, 1e-7f) << x;
    EXPECT_NEAR(p.a, a, 1e-7f) << x;
  }
  EXPECT_EQ(image.at(2, 0), (Rgba{0, 0, 0, 0}));
  // Saved back as 8 bits: 1000/65535 rounds to 4/255.
  image.save(file("shallow.png"));
  EXPECT_NEAR(Image::load(file("shallow.png")).at(0, 0).r, 4.0f / 255, 1e-6f);
}

TEST_F(ImageFiles, GreyPngsBecomeOpaqueOrTranslucentGrey) {
  write(file("grey8.png"), encodePng(2, 1, kGrey8, {0, 200}));
  Image grey = Image::load(file("grey8.png"));
  EXPECT_EQ(grey.at(0, 0), (Rgba{0, 0, 0, 1}));
  float v = 200.0f / 255;
  expectSamePixels(grey, [&] {
    Image expected(2, 1);
    expected.at(0, 0) = {0, 0, 0, 1};
    expected.at(1, 0) = {v, v, v, 1};
    return expected;
  }());
  write(file("greyalpha16.png"), encodePng(1, 1, kGreyAlpha16, {40000, 20000}));
  Rgba p = Image::load(file("greyalpha16.png")).at(0, 0);
  float a = 20000.0f / 65535;
  EXPECT_NEAR(p.a, a, 1e-7f);
  for (float c : {p.r, p.g, p.b}) EXPECT_NEAR(c, 40000.0f / 65535 * a, 1e-7f);
}

TEST_F(ImageFiles, MissingCorruptAndTruncatedFilesNameTheFileAndTheReason) {
  expectError([&] { Image::load(file("absent.png")); }, {file("absent.png").string(), "cannot read the image", "No such file"});
  write(file("garbage.png"), "this is not an image at all, not even a TGA header.......");
  expectError([&] { Image::load(file("garbage.png")); }, {file("garbage.png").string(), "cannot load image:"});
  write(file("empty.png"), "");
  expectError([&] { Image::load(file("empty.png")); }, {file("empty.png").string(), "cannot load image: the file is empty"});
  std::string png = encodePng(4, 4, kRgba16, std::vector<uint16_t>(64, 500));
  write(file("truncated.png"), png.substr(0, png.size() - 40));
  expectError([&] { Image::load(file("truncated.png")); }, {file("truncated.png").string(), "cannot load image:"});
  std::string badCrc = png;
  badCrc[40] ^= 0x55;  // inside IDAT's compressed data
  write(file("damaged.png"), badCrc);
  expectError([&] { Image::load(file("damaged.png")); }, {file("damaged.png").string(), "cannot load image:"});
  expectError([&] { Image::load(dir_); }, {dir_.string(), ": is a directory, not an image"});
}

TEST_F(ImageFiles, EnormousImagesAreRefusedBeforeDecoding) {
  // The header claims 9000 x 9000 (below stb's own limit); only IHDR is read before the size check.
  write(file("huge.png"), pngHeader(9000, 9000, kRgba16));
  expectError([&] { Image::load(file("huge.png")); }, {file("huge.png").string(), "9000x9000", "too large"});
}

TEST_F(ImageFiles, DecodeReadsBytesAsLoadReadsTheFile) {
  std::string png = encodePng(2, 1, kRgba16, {65535, 0, 0, 65535, 0, 0, 65535, 32768});
  write(file("two.png"), png);
  expectSamePixels(Image::decode(png, "bytes"), Image::load(file("two.png")));
  expectError([&] { Image::decode(png.substr(0, 30), "pattern.png"); }, {"pattern.png: cannot load image:"});
  expectError([&] { Image::decode("", "pattern.png"); }, {"pattern.png: cannot load image: the file is empty"});
}

TEST_F(ImageFiles, FailedSavesNameTheFileAndLeaveNothing) {
  Image image = gradient();
  expectError([&] { image.save(file("out.jpg")); }, {file("out.jpg").string(), "unknown format '.jpg'"});
  expectError([&] { image.save(file("noextension")); }, {file("noextension").string(), "unknown format"});
  expectError([&] { image.save(file("missing-dir") / "out.png"); }, {(file("missing-dir") / "out.png").string(), "cannot write"});
  EXPECT_TRUE(entries().empty());
}

}  // namespace
}  // namespace deco
