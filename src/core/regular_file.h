// Reading an input file — a scriptal, an SVG or OBJ shape, an image, an events file — without
// trusting what is at the path: it is opened without blocking (a FIFO with no writer would block
// a plain open forever), must be a regular file (not a directory, a FIFO, a device such as
// /dev/zero, a socket), and may be at most its kind's size cap (README, "What a scriptal may read
// and write"). Every reader of input files goes through readRegularFile.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace deco {

// What is read, for messages ("a" + noun: "a scriptal"), and its size cap.
struct FileKind {
  const char* noun;
  const char* article;  // "a" or "an"
  size_t maxBytes;
};

inline constexpr size_t kMiB = size_t{1} << 20;
inline constexpr FileKind kScriptalFile{"scriptal", "a", 16 * kMiB};     // also Engine.evalFile's files
inline constexpr FileKind kSvgFile{"SVG file", "an", 64 * kMiB};
inline constexpr FileKind kObjFile{"OBJ file", "an", 256 * kMiB};
inline constexpr FileKind kImageFile{"image", "an", 256 * kMiB};         // PNG or TGA
inline constexpr FileKind kEventsFile{"events file", "an", 64 * kMiB};

// The file's bytes, or (in `problem`) why it cannot be read: "<path>: is a directory, not a
// scriptal", "<path>: is a FIFO (named pipe), not a regular file", "<path>: cannot read the
// image: No such file or directory", "<path>: the SVG file is larger than its cap of 64 MiB".
// With `prefixOnly`, at most kind.maxBytes bytes are read and a longer file is not an error.
std::optional<std::string> readRegularFile(const std::filesystem::path& path, const FileKind& kind,
                                           std::string& problem, bool prefixOnly = false);

// The same, throwing `Error` (constructed from the message) when the file cannot be read.
template <class Error = std::runtime_error>
std::string readRegularFile(const std::filesystem::path& path, const FileKind& kind) {
  std::string problem;
  std::optional<std::string> bytes = readRegularFile(path, kind, problem);
  if (!bytes) throw Error(problem);
  return std::move(*bytes);
}

}  // namespace deco
