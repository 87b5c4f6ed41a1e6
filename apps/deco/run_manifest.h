// RunManifest: what `deco run --manifest FILE.json` writes when the run ends, for job arrays
// (README "Many runs: job arrays"): the deco version, the scriptal and its SHA-256, the seed, the
// --set values, the steps run, the events file replayed, every file the run wrote (path, bytes,
// SHA-256) and the exit status. The manifest's temporary file is created when the run starts, so
// a path that cannot be written fails then (exit 2) and leaves no file; it is renamed into place
// at the end (core/atomic_file.h), after a failed run too (exit status 1, no outputs).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"

namespace deco {

struct RunRecord {
  std::string scriptal;
  uint32_t seed = 1;
  std::vector<std::string> sets;
  std::string events;  // "" when none
};

class RunManifest {
 public:
  // Throws std::runtime_error naming the path when it cannot be written.
  RunManifest(const std::string& path, RunRecord record);
  // What the run did: its steps, and each file it wrote, in order.
  void setSteps(uint64_t steps) { steps_ = steps; }
  void addOutput(const std::string& path) { outputs_.push_back(path); }
  // Writes the manifest with this exit status (outputs only when 0) and renames it into place;
  // throws std::runtime_error on an I/O error. Once.
  void finish(int exitStatus);

 private:
  std::string path_;
  RunRecord record_;
  std::optional<uint64_t> steps_;
  std::vector<std::string> outputs_;
  std::unique_ptr<AtomicFile> file_;
};

}  // namespace deco
