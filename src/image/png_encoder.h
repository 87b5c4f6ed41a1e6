// PNG encoding of 8-bit RGBA rows, streamed: each row is filtered (Up) and deflated (zlib's
// fastest level) as it is produced, so a large image needs no whole-image byte buffer. The bytes
// are those stb_image_write writes with the Up filter forced and zlib level 1 as its compressor
// (signature, IHDR, one IDAT, IEND), which earlier outputs were written with.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace deco {

// `row(y, bytes)` writes row y (top first) as width × 4 bytes, straight-alpha RGBA. Throws
// std::runtime_error if zlib fails.
std::string encodeRgbaPng(int width, int height, const std::function<void(int y, uint8_t* bytes)>& row);

}  // namespace deco
