// Thumbnails: the small PNG pictures of the library's scriptals on the studio's start page
// (GET /api/thumbnail, docs/studio-protocol.md). Each is made by the deco binary's own
// `deco run` — the renderer of the exports, with its file access rules — in a process of its
// own with a step, module and memory budget, killed after kTimeLimitSeconds, so that a scriptal
// that runs away costs a thumbnail and never the server. A tool runs its events file
// (events/NAME.json beside it, clicking into the shapes.svg beside it), and a fill that fails
// without a boundary gets its default shapes (defaultShapes). A pattern scriptal (a patterns/
// folder) is filled as `deco fill` fills it, the thumbnail's size the fill's, with the pattern
// image its leading comment's `deco fill … --pattern FILE` names, when that file is beside it,
// else the first PNG beside it. One
// render at a time, on a worker thread; kept in memory by file, modification time and size
// (a failure too: it is not tried again until the file changes).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>
#include <sys/types.h>

#include "studio/library_roots.h"

namespace deco {

class Thumbnails {
 public:
  static constexpr int kWidth = 240, kHeight = 180;
  static constexpr double kTimeLimitSeconds = 8;

  struct Result {
    std::string png;      // empty when it failed
    std::string problem;  // why, then
  };
  using Done = std::function<void(const Result&)>;

  // `binary`: the deco binary (empty: this process's own); `workDir` is created for the renders.
  Thumbnails(const LibraryRoots& roots, std::filesystem::path binary, std::filesystem::path workDir);
  ~Thumbnails();  // stops the worker (a render in progress is killed) and removes workDir
  Thumbnails(const Thumbnails&) = delete;
  Thumbnails& operator=(const Thumbnails&) = delete;

  // The thumbnail of scriptal `path` of `root` (already Found by LookupResult `file`): `done`
  // runs at once from the cache, else on the worker thread once it is rendered.
  void request(size_t root, const std::string& path, const std::filesystem::path& file, Done done);

 private:
  struct Job {
    size_t root;
    std::string path;
    std::filesystem::path file;
    std::string stamp;
    Done done;
  };
  void work();
  Result render(const Job& job);
  // `deco` with `args` (the command, the scriptal and options) into a PNG of workDir.
  Result run(const Job& job, std::vector<std::string> args);

  const LibraryRoots& roots_;
  std::filesystem::path binary_, workDir_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> queue_;
  std::map<std::string, std::pair<std::string, Result>> cache_;  // file → (stamp, result)
  pid_t running_ = -1;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace deco
