#include "core/sha256.h"

#include <glib.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <vector>

namespace deco {
namespace {

struct ChecksumFree {
  void operator()(GChecksum* c) const { g_checksum_free(c); }
};
using Checksum = std::unique_ptr<GChecksum, ChecksumFree>;

void update(GChecksum* c, const char* data, size_t size) {
  // g_checksum_update takes a gssize: feed a huge buffer in pieces.
  constexpr size_t kPiece = size_t{1} << 30;
  for (size_t done = 0; done < size; done += kPiece)
    g_checksum_update(c, reinterpret_cast<const guchar*>(data + done), static_cast<gssize>(std::min(kPiece, size - done)));
}

}  // namespace

std::string sha256Hex(std::string_view bytes) {
  Checksum c(g_checksum_new(G_CHECKSUM_SHA256));
  update(c.get(), bytes.data(), bytes.size());
  return g_checksum_get_string(c.get());
}

std::optional<std::string> fileSha256Hex(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  Checksum c(g_checksum_new(G_CHECKSUM_SHA256));
  std::vector<char> buffer(size_t{1} << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    update(c.get(), buffer.data(), static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) return std::nullopt;
  return g_checksum_get_string(c.get());
}

}  // namespace deco
