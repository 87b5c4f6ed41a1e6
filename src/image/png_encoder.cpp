#include "image/png_encoder.h"

#include <stdexcept>
#include <vector>

#include <zlib.h>

namespace deco {
namespace {

void appendBigEndian(std::string& out, uint32_t v) {
  const char bytes[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
  out.append(bytes, 4);
}

// Appends the CRC of the chunk whose type starts at out[start] (type and data).
void appendCrc(std::string& out, size_t start) {
  uLong crc = crc32_z(0, reinterpret_cast<const Bytef*>(out.data() + start), out.size() - start);
  appendBigEndian(out, static_cast<uint32_t>(crc));
}

// zlib's deflate of the filtered rows into `out`, one call per row (the same stream a single
// compress2 call over all of them makes: deflate's output does not depend on how the input is
// handed to it).
class Deflater {
 public:
  // `out` is reserved for the most `size` bytes can deflate to, plus `tail` (no copy as it grows;
  // reserved pages that are never written are never touched).
  Deflater(std::string& out, size_t size, size_t tail) : out_(out) {
    if (deflateInit(&stream_, Z_BEST_SPEED) != Z_OK) throw std::runtime_error("PNG encoding: zlib failed to start");
    out.reserve(out.size() + deflateBound(&stream_, static_cast<uLong>(size)) + tail);
  }
  ~Deflater() { deflateEnd(&stream_); }
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;

  void write(const uint8_t* bytes, size_t size, int flush) {
    stream_.next_in = const_cast<Bytef*>(bytes);
    stream_.avail_in = static_cast<uInt>(size);
    int status;
    do {
      stream_.next_out = buffer_;
      stream_.avail_out = sizeof buffer_;
      status = deflate(&stream_, flush);
      if (status == Z_STREAM_ERROR) throw std::runtime_error("PNG encoding: zlib failed");
      out_.append(reinterpret_cast<const char*>(buffer_), sizeof buffer_ - stream_.avail_out);
    } while (stream_.avail_out == 0 || (flush == Z_FINISH && status != Z_STREAM_END));
  }

 private:
  std::string& out_;
  z_stream stream_{};
  Bytef buffer_[1 << 16];
};

}  // namespace

std::string encodeRgbaPng(int width, int height, const std::function<void(int y, uint8_t* bytes)>& row) {
  std::string out("\x89PNG\r\n\x1a\n", 8);
  appendBigEndian(out, 13);
  size_t chunk = out.size();
  out += "IHDR";
  appendBigEndian(out, static_cast<uint32_t>(width));
  appendBigEndian(out, static_cast<uint32_t>(height));
  out.append("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, adaptive filtering, no interlace
  appendCrc(out, chunk);

  size_t lengthAt = out.size();
  appendBigEndian(out, 0);  // the IDAT length, set below
  chunk = out.size();
  out += "IDAT";
  {
    size_t rowBytes = static_cast<size_t>(width) * 4;
    std::vector<uint8_t> previous(rowBytes, 0), current(rowBytes), line(rowBytes + 1);
    line[0] = 2;  // Up: each byte minus the one above (the first row's "above" is zero)
    Deflater deflater(out, (rowBytes + 1) * static_cast<size_t>(height), 4 + 12);  // IDAT's CRC, IEND
    for (int y = 0; y < height; ++y) {
      row(y, current.data());
      for (size_t i = 0; i < rowBytes; ++i) line[i + 1] = static_cast<uint8_t>(current[i] - previous[i]);
      deflater.write(line.data(), line.size(), y + 1 < height ? Z_NO_FLUSH : Z_FINISH);
      previous.swap(current);
    }
  }
  uint32_t length = static_cast<uint32_t>(out.size() - chunk - 4);
  for (int i = 0; i < 4; ++i) out[lengthAt + static_cast<size_t>(i)] = static_cast<char>(length >> (24 - 8 * i));
  appendCrc(out, chunk);

  appendBigEndian(out, 0);
  chunk = out.size();
  out += "IEND";
  appendCrc(out, chunk);
  return out;
}

}  // namespace deco
