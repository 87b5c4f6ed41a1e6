// AtomicFile: writes an output file under a temporary name in the same folder and renames it
// into place on commit(), so a failed run never leaves a half-written file behind.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace deco {

class AtomicFile {
 public:
  // Opens `<path>.tmp-<pid>`; throws std::runtime_error naming the path if it cannot.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::filesystem::path& temporaryPath() const { return tmp_; }
  // Flushes, closes and renames; throws std::runtime_error naming the path on failure.
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `bytes` to `path` atomically.
void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes);

}  // namespace deco
