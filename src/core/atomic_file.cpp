#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>
#include <system_error>

namespace deco {
namespace {

constexpr int kNameAttempts = 100;

// The temporary files being written, for removeUnfinishedOutputs.
std::mutex unfinishedMutex;
std::set<std::string>& unfinished() {
  static std::set<std::string> paths;
  return paths;
}
void track(const std::string& tmp, bool writing) {
  std::lock_guard lock(unfinishedMutex);
  if (writing) unfinished().insert(tmp);
  else unfinished().erase(tmp);
}

std::runtime_error cannotWrite(const std::filesystem::path& path, int error) {
  return std::runtime_error(path.string() + ": cannot write: " + std::strerror(error));
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path, unsigned mode) : path_(std::move(path)) {
  std::random_device random;
  for (int attempt = 0; attempt < kNameAttempts; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp-%d-%08x", static_cast<int>(::getpid()), static_cast<unsigned>(random()));
    tmp_ = path_.string() + suffix;
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, static_cast<mode_t>(mode));
    if (fd_ >= 0) {
      track(tmp_, true);
      return;
    }
    if (errno != EEXIST) break;  // EEXIST: a file or a planted link has that name: try another
  }
  int error = errno;
  tmp_.clear();
  throw cannotWrite(path_, error);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) {
    ::unlink(tmp_.c_str());
    track(tmp_, false);
  }
}

void AtomicFile::write(std::string_view bytes) {
  while (!bytes.empty()) {
    ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw cannotWrite(path_, errno);
    bytes.remove_prefix(static_cast<size_t>(n));
  }
}

void AtomicFile::commit() {
  int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw std::runtime_error(path_.string() + ": write failed: " + std::strerror(errno));
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) throw cannotWrite(path_, errno);
  committed_ = true;
  track(tmp_, false);
}

void removeUnfinishedOutputs() {
  std::lock_guard lock(unfinishedMutex);
  for (const std::string& tmp : unfinished()) ::unlink(tmp.c_str());
  unfinished().clear();
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

}  // namespace deco
