// LibraryRoots: the folders the studio serves files from (docs/studio-protocol.md, "Files and
// path traversal") — root 0 the scriptal library, then the folders of the command line — and
// the only way a request path becomes a file path. A path is refused when it is empty,
// absolute, holds a NUL byte, a backslash, an empty, "." or ".." segment, or names a file that,
// with every symbolic link resolved, lies outside its root.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/file_policy.h"

namespace deco {

enum class Lookup { Found, Refused, NotFound };

struct LookupResult {
  Lookup status = Lookup::NotFound;
  std::filesystem::path file;  // canonical, when Found
};

class LibraryRoots {
 public:
  // Each folder is made canonical; throws std::invalid_argument naming one that is not a folder.
  explicit LibraryRoots(std::vector<std::filesystem::path> folders);

  size_t size() const { return roots_.size(); }
  const std::filesystem::path& root(size_t index) const { return roots_.at(index); }

  // `relative` is already percent-decoded. A directory is NotFound.
  LookupResult resolve(size_t root, std::string_view relative) const;

  // {"roots": [{index, name}], "scriptals": [{path, root, title, group}], "images": [{path, root}]}: every
  // *.js (and every *.png: pattern images) under each root (not those whose name starts with . or
  // _, nor the scriptals of a folder named lib: the files other scriptals include with
  // Engine.evalFile, which run only inside them), sorted by root then path.
  nlohmann::json library() const;

 private:
  std::vector<std::filesystem::path> roots_;
};

// What a studio session's scriptals may reach (core/file_policy.h): read the library roots and
// the session's own folder (dropped files), write only in that folder.
FilePolicy studioFilePolicy(const LibraryRoots& roots, const std::filesystem::path& sessionFolder);

// A scriptal's title: the text of a `// title: …` line of its leading comment, else the first
// sentence of that comment's first paragraph (its "name.js — " and parenthesised asides left
// out), else its file name.
std::string scriptalTitle(const std::filesystem::path& file);

// The library group of a scriptal: in root 0 by its top folder — tools, studio and symmetry "Tools",
// fill "Fills", patterns "Patterns", paper and 3d "Paper", the rest "API"; in another root the
// root folder's name.
std::string libraryGroup(const LibraryRoots& roots, size_t root, const std::string& path);

// The shapes a fill tool opens with (a click-into-shapes or a boundary tool, the studio's
// first run): shapes.svg beside the scriptal in its root, else root 0's shapes/blob.svg;
// nullopt when neither is there.
std::optional<std::pair<size_t, std::string>> defaultShapes(const LibraryRoots& roots, size_t root,
                                                            const std::string& scriptalPath);

// Decodes %XX escapes once; false for a malformed escape.
bool percentDecode(std::string_view in, std::string& out);

}  // namespace deco
