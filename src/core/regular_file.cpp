#include "core/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace deco {
namespace {

const char* fileTypeName(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string capText(size_t bytes) {
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::optional<std::string> readRegularFile(const std::filesystem::path& path, const FileKind& kind,
                                           std::string& problem, bool prefixOnly) {
  const std::string name = path.string();
  auto cannotRead = [&](int error) {
    problem = name + ": cannot read the " + kind.noun + ": " + std::strerror(error);
    return std::nullopt;
  };
  // O_NONBLOCK: opening a FIFO that has no writer returns at once instead of waiting for one.
  Descriptor file{::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) return cannotRead(errno);
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) return cannotRead(errno);
  if (S_ISDIR(info.st_mode)) {
    problem = name + ": is a directory, not " + kind.article + " " + kind.noun;
    return std::nullopt;
  }
  if (!S_ISREG(info.st_mode)) {
    problem = name + ": is " + fileTypeName(info.st_mode) + ", not a regular file (" + kind.article + " " +
              kind.noun + " must be one)";
    return std::nullopt;
  }
  auto tooLarge = [&] {
    problem = name + ": the " + kind.noun + " is larger than the " + capText(kind.maxBytes) + " " + kind.article +
              " " + kind.noun + " may have";
    return std::nullopt;
  };
  if (!prefixOnly && static_cast<uintmax_t>(info.st_size) > kind.maxBytes) return tooLarge();
  // Read to the end (the size stat gives may be stale, or 0 for files of /proc), one byte past
  // the cap at most.
  std::string bytes;
  bytes.resize(std::min<size_t>(static_cast<size_t>(info.st_size), kind.maxBytes) + 1);
  size_t length = 0;
  for (;;) {
    if (length == bytes.size()) {
      if (length > kind.maxBytes) break;
      bytes.resize(std::min(bytes.size() * 2, kind.maxBytes + 1));
    }
    ssize_t n = ::read(file.fd, bytes.data() + length, bytes.size() - length);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return cannotRead(errno);
    if (n == 0) break;
    length += static_cast<size_t>(n);
  }
  if (length > kind.maxBytes) {
    if (!prefixOnly) return tooLarge();
    length = kind.maxBytes;
  }
  bytes.resize(length);
  return bytes;
}

}  // namespace deco
