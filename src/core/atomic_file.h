// AtomicFile: writes an output file under a temporary name in the same folder and renames it
// into place on commit(), so a failed run never leaves a half-written file behind. The temporary
// file is created exclusively and never through a symlink (O_CREAT | O_EXCL | O_NOFOLLOW), with a
// name not taken yet (`<path>.tmp-<pid>-<random>`), mode 0666 (or the one given) less the umask:
// a link planted at any name it might use is not written through. The rename replaces whatever
// is at <path> (a symlink there is replaced, not followed).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace deco {

class AtomicFile {
 public:
  // Creates the temporary file; throws std::runtime_error naming the path if it cannot.
  explicit AtomicFile(std::filesystem::path path, unsigned mode = 0666);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Appends bytes; throws std::runtime_error naming the path on failure.
  void write(std::string_view bytes);
  const std::filesystem::path& temporaryPath() const { return tmp_; }
  // Closes and renames; throws std::runtime_error naming the path on failure.
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

// Removes the temporary file of every AtomicFile neither committed nor destroyed yet: for a
// process about to end at once (_exit: the watchdog's stop of a runaway or a memory overrun in
// the middle of writing an output), so that it leaves no <path>.tmp-* behind. Thread-safe.
void removeUnfinishedOutputs();

// Writes `bytes` to `path` atomically.
void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes);

}  // namespace deco
