#include "core/file_policy.h"

#include <algorithm>
#include <deque>
#include <system_error>

namespace deco {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxLinks = 40;  // as the kernel's path lookup (ELOOP)

// The absolute path that `path` leads to, with every symlink in it resolved — also one whose
// target does not exist (yet), and components after a missing one — and no `.` or `..` left;
// each `..` applies to what the components before it resolved to, as the kernel does. Empty when
// it cannot be resolved (a loop of links).
fs::path resolved(const fs::path& path) {
  std::error_code ec;
  fs::path start = fs::absolute(path, ec);
  if (ec) return {};
  std::deque<fs::path> pending(std::next(start.begin()), start.end());  // after the root
  fs::path done = start.root_path();
  int links = 0;
  while (!pending.empty()) {
    fs::path part = std::move(pending.front());
    pending.pop_front();
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      done = done.parent_path();
      continue;
    }
    fs::path next = done / part;
    if (!fs::is_symlink(fs::symlink_status(next, ec))) {
      done = std::move(next);
      continue;
    }
    if (++links > kMaxLinks) return {};
    fs::path target = fs::read_symlink(next, ec);
    if (ec) return {};
    if (target.is_absolute()) done = target.root_path();
    fs::path relative = target.relative_path();
    pending.insert(pending.begin(), relative.begin(), relative.end());
  }
  return done;
}

// Whether `path` is `folder` or under it (both resolved).
bool within(const fs::path& folder, const fs::path& path) {
  return std::mismatch(folder.begin(), folder.end(), path.begin(), path.end()).first == folder.end();
}

bool anyWithin(const std::vector<fs::path>& folders, const fs::path& path) {
  return std::any_of(folders.begin(), folders.end(), [&](const fs::path& f) { return within(f, path); });
}

std::string listed(const std::vector<fs::path>& a, const std::vector<fs::path>& b = {}) {
  std::string text;
  for (const auto* list : {&a, &b})
    for (const fs::path& p : *list) text += (text.empty() ? "" : ", ") + p.string();
  return text.empty() ? "none" : text;
}

[[noreturn]] void refuse(const fs::path& path, std::string_view what, const std::string& rule,
                         const std::string& allowed, const std::string& hint) {
  fs::path real = resolved(path);
  std::string shown = path.string();
  if (real != path) shown += " (that is " + real.string() + ")";
  throw FileRefused((what.empty() ? "" : std::string(what) + ": ") + shown + ": " + rule + " (allowed: " + allowed +
                    (hint.empty() ? "" : "; " + hint) + ")");
}

}  // namespace

void FilePolicy::allowReadingFolder(const fs::path& folder) { readFolders_.push_back(resolved(folder)); }
void FilePolicy::allowReadingFile(const fs::path& file) { readFiles_.push_back(resolved(file)); }
void FilePolicy::allowWritingFolder(const fs::path& folder) { writeFolders_.push_back(resolved(folder)); }

void FilePolicy::setHints(std::string read, std::string write) {
  readHint_ = std::move(read);
  writeHint_ = std::move(write);
}

bool FilePolicy::mayRead(const fs::path& path) const {
  fs::path real = resolved(path);
  return anyWithin(readFolders_, real) || std::find(readFiles_.begin(), readFiles_.end(), real) != readFiles_.end();
}

bool FilePolicy::mayWrite(const fs::path& path) const {
  fs::path real = resolved(path);
  // A file inside the folder, not the folder itself.
  return std::any_of(writeFolders_.begin(), writeFolders_.end(),
                     [&](const fs::path& f) { return real != f && within(f, real); });
}

void FilePolicy::checkRead(const fs::path& path, std::string_view what) const {
  if (!mayRead(path))
    refuse(path, what, "not in a folder or file this scriptal may read", listed(readFolders_, readFiles_), readHint_);
}

void FilePolicy::checkWrite(const fs::path& path, std::string_view what) const {
  if (!mayWrite(path))
    refuse(path, what, "not in a folder this scriptal may write", listed(writeFolders_), writeHint_);
}

}  // namespace deco
