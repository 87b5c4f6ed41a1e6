// RewriteCache: the operator rewrite (src/script/js/rewrite.js) of the scriptal files a run
// loads, kept in files between runs, so that a file whose text did not change is not parsed by
// acorn again, and a run whose files are all in the cache never evaluates acorn at all
// (ScriptRuntime evaluates it on first use). An entry holds the rewritten code and its position
// map, under a name made of the file's name and the rewriter's identity (the SHA-256 of the
// acorn.js and rewrite.js embedded in this binary), and is used only for the same text (its
// SHA-256). Scriptals are untrusted, and so is what sits in a cache folder: the folder is used
// only when it is a directory, not a link, owned by this user and writable by no one else; an
// entry only when it is a regular file, not a link, owned by this user, writable by no one else,
// within its size cap and well-formed with the very key and text digest asked for. Anything
// else is a miss (the file is rewritten, and the entry written anew). A scriptal cannot write
// an entry: the only file it may write is an image (Image.save), never of this format.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace deco {

struct RewrittenFile {
  std::string code;  // what JavaScriptCore runs
  std::string map;   // its position map (rewrite.js's format) as JSON
};

class RewriteCache {
 public:
  // The cache in `folder`, created (mode 0700, missing parents too) if it does not exist. When
  // it cannot be made or is not to be trusted (above), the cache is off: find() finds nothing
  // and store() stores nothing.
  explicit RewriteCache(const std::filesystem::path& folder);
  ~RewriteCache();
  RewriteCache(const RewriteCache&) = delete;
  RewriteCache& operator=(const RewriteCache&) = delete;

  // This user's cache folder: $XDG_CACHE_HOME/opendeco, else $HOME/.cache/opendeco (only an
  // absolute path counts); none when DECO_NO_CACHE is set, or neither variable is.
  static std::optional<std::filesystem::path> userFolder();

  bool enabled() const { return folder_ >= 0; }
  // The rewrite of the file named `name` whose text is `source`, if the cache holds it.
  std::optional<RewrittenFile> find(std::string_view name, std::string_view source) const;
  // Keeps a rewrite for find(); written atomically (mode 0600). A failure to write (a full disk,
  // a read-only folder) is not an error: the cache is only ever an accelerator.
  void store(std::string_view name, std::string_view source, const RewrittenFile& file) const;

 private:
  std::filesystem::path path_;
  int folder_ = -1;  // the trusted folder, open (O_DIRECTORY); -1: off
};

}  // namespace deco
