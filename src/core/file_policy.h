// FilePolicy: what a scriptal may read and write. Scriptals are downloaded with tool libraries,
// so their file calls (Engine.evalFile, Geometry.load, Image.load and save, MeshLoader.load, an
// environment's setBoundary(file)) reach only what the host granted: folders (with everything
// under them) and single files to read, folders to write. A path is checked after every symlink
// in it is resolved as the kernel would (also a link whose target does not exist yet, which
// std::filesystem::weakly_canonical leaves alone), so `../` and links that lead out of a granted
// folder are refused. A refusal is a FileRefused naming the call, the path, the rule, what
// is allowed and how the user allows more (the host's hint, e.g. "use --allow-write DIR").
// A default FilePolicy grants nothing.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace deco {

class FileRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FilePolicy {
 public:
  void allowReadingFolder(const std::filesystem::path& folder);
  void allowReadingFile(const std::filesystem::path& file);
  void allowWritingFolder(const std::filesystem::path& folder);
  // How the user grants more, appended to refusals ("use --allow-read DIR").
  void setHints(std::string read, std::string write);

  bool mayRead(const std::filesystem::path& path) const;
  bool mayWrite(const std::filesystem::path& path) const;
  // Throw FileRefused "<what>: <path>: not in a folder this scriptal may write (allowed: none;
  // use --allow-write DIR)" (no "<what>: " when `what` is empty).
  void checkRead(const std::filesystem::path& path, std::string_view what) const;
  void checkWrite(const std::filesystem::path& path, std::string_view what) const;

 private:
  std::vector<std::filesystem::path> readFolders_, readFiles_, writeFolders_;  // resolved
  std::string readHint_, writeHint_;
};

}  // namespace deco
