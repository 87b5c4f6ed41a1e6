#include "studio/session_frames.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

namespace deco {

std::array<char, kFrameHeaderBytes> frameHeader(FrameKind kind, size_t length) {
  std::array<char, kFrameHeaderBytes> h;
  for (int i = 0; i < 4; ++i) h[i] = static_cast<char>((length >> (8 * i)) & 0xff);
  h[4] = static_cast<char>(kind);
  return h;
}

std::optional<std::pair<FrameKind, size_t>> parseFrameHeader(const char* header) {
  size_t length = 0;
  for (int i = 0; i < 4; ++i) length |= size_t{static_cast<unsigned char>(header[i])} << (8 * i);
  auto kind = static_cast<uint8_t>(header[4]);
  if (kind < static_cast<uint8_t>(FrameKind::Start) || kind > static_cast<uint8_t>(FrameKind::Busy) ||
      length > kMaxFrameBytes)
    return std::nullopt;
  return std::pair{static_cast<FrameKind>(kind), length};
}

namespace {

bool writeAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    ssize_t n = send(fd, data, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool readAll(int fd, char* data, size_t size) {
  while (size > 0) {
    ssize_t n = read(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

bool writeFrame(int fd, FrameKind kind, std::string_view data) {
  auto header = frameHeader(kind, data.size());
  return writeAll(fd, header.data(), header.size()) && writeAll(fd, data.data(), data.size());
}

std::optional<SessionFrame> readFrame(int fd) {
  char header[kFrameHeaderBytes];
  if (!readAll(fd, header, sizeof header)) return std::nullopt;
  auto parsed = parseFrameHeader(header);
  if (!parsed) return std::nullopt;
  SessionFrame frame{parsed->first, std::string(parsed->second, '\0')};
  if (!readAll(fd, frame.data.data(), frame.data.size())) return std::nullopt;
  return frame;
}

}  // namespace deco
