#include "script/rewrite_cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <system_error>

#include "core/atomic_file.h"
#include "core/regular_file.h"
#include "core/sha256.h"

namespace deco {

namespace embedded {
extern const std::string_view acorn_sha256, rewrite_sha256;
}

namespace {

constexpr std::string_view kMagic = "OpenDeco rewrite cache 1\n";
// An entry holds a rewritten file (a scriptal is at most kScriptalFile's 16 MiB; its rewrite
// adds calls and checks) and its map; a larger one is neither written nor read.
constexpr size_t kMaxEntryBytes = 8 * kScriptalFile.maxBytes;

// Owned by this user and writable by no one else.
bool trusted(const struct stat& st) { return st.st_uid == ::geteuid() && (st.st_mode & (S_IWGRP | S_IWOTH)) == 0; }

// The entry's file name: the rewriter's identity and the file's name (the rewrite writes the
// name into the code it makes: `throw __decoAt(X, "name", …)`).
std::string entryName(std::string_view name) {
  static const std::string rewriter = sha256Hex(std::string(embedded::acorn_sha256) + std::string(embedded::rewrite_sha256));
  return sha256Hex(rewriter + "\n" + std::string(name)) + ".rewrite";
}

// An entry: the magic line, "KEY SOURCE-SHA256 CODE-BYTES MAP-BYTES\n", the code, the map.
std::string header(const std::string& key, std::string_view source, const RewrittenFile& file) {
  return std::string(kMagic) + key + " " + sha256Hex(source) + " " + std::to_string(file.code.size()) + " " +
         std::to_string(file.map.size()) + "\n";
}

// The bytes of the entry `name` in the open folder, if it is one to trust (rewrite_cache.h).
std::optional<std::string> readEntry(int folder, const std::string& name) {
  int fd = ::openat(folder, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> bytes;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && trusted(st) && static_cast<size_t>(st.st_size) <= kMaxEntryBytes) {
    bytes.emplace(static_cast<size_t>(st.st_size), '\0');
    size_t done = 0;
    while (done < bytes->size()) {
      ssize_t n = ::read(fd, bytes->data() + done, bytes->size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    if (done != bytes->size()) bytes.reset();
  }
  ::close(fd);
  return bytes;
}

}  // namespace

RewriteCache::RewriteCache(const std::filesystem::path& folder) : path_(folder) {
  std::error_code error;
  if (folder.has_parent_path()) std::filesystem::create_directories(folder.parent_path(), error);
  ::mkdir(folder.c_str(), 0700);  // EEXIST is fine: the folder is checked below either way
  int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode) && trusted(st)) folder_ = fd;
  else ::close(fd);
}

RewriteCache::~RewriteCache() {
  if (folder_ >= 0) ::close(folder_);
}

std::optional<std::filesystem::path> RewriteCache::userFolder() {
  if (std::getenv("DECO_NO_CACHE")) return std::nullopt;
  for (auto [variable, below] : {std::pair{"XDG_CACHE_HOME", ""}, std::pair{"HOME", ".cache"}}) {
    const char* value = std::getenv(variable);
    if (value && std::filesystem::path(value).is_absolute()) return std::filesystem::path(value) / below / "opendeco";
  }
  return std::nullopt;
}

std::optional<RewrittenFile> RewriteCache::find(std::string_view name, std::string_view source) const {
  if (!enabled()) return std::nullopt;
  std::string key = entryName(name);
  std::optional<std::string> bytes = readEntry(folder_, key);
  if (!bytes) return std::nullopt;
  // The header must be the one store() writes for this key and this text, with the lengths
  // that make up the rest of the file exactly.
  size_t end = bytes->find('\n', kMagic.size());
  if (bytes->compare(0, kMagic.size(), kMagic) != 0 || end == std::string::npos) return std::nullopt;
  std::string_view line = std::string_view(*bytes).substr(kMagic.size(), end - kMagic.size());
  std::string expected = std::string(key) + " " + sha256Hex(source) + " ";
  if (line.substr(0, expected.size()) != expected) return std::nullopt;
  std::string_view sizes = line.substr(expected.size());
  size_t codeBytes = 0, mapBytes = 0;
  size_t space = sizes.find(' ');
  auto number = [](std::string_view digits, size_t& out) {
    if (digits.empty() || digits.size() > 12 || digits.find_first_not_of("0123456789") != std::string_view::npos) return false;
    out = std::stoull(std::string(digits));
    return true;
  };
  if (space == std::string_view::npos || !number(sizes.substr(0, space), codeBytes) ||
      !number(sizes.substr(space + 1), mapBytes) || bytes->size() - (end + 1) != codeBytes + mapBytes)
    return std::nullopt;
  return RewrittenFile{bytes->substr(end + 1, codeBytes), bytes->substr(end + 1 + codeBytes)};
}

void RewriteCache::store(std::string_view name, std::string_view source, const RewrittenFile& file) const {
  if (!enabled()) return;
  std::string key = entryName(name);
  std::string head = header(key, source, file);
  if (head.size() + file.code.size() + file.map.size() > kMaxEntryBytes) return;
  try {
    AtomicFile out(path_ / key, 0600);
    out.write(head);
    out.write(file.code);
    out.write(file.map);
    out.commit();
  } catch (const std::exception&) {
    // Not written: the next run rewrites the file again.
  }
}

}  // namespace deco
