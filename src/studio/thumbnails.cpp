#include "studio/thumbnails.h"

#include "core/regular_file.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace deco {

namespace fs = std::filesystem;

Thumbnails::Thumbnails(const LibraryRoots& roots, fs::path binary, fs::path workDir)
    : roots_(roots), binary_(std::move(binary)), workDir_(std::move(workDir)), worker_([this] { work(); }) {}

Thumbnails::~Thumbnails() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    if (running_ > 0) kill(running_, SIGKILL);
  }
  wake_.notify_all();
  worker_.join();
  std::error_code ec;
  fs::remove_all(workDir_, ec);
}

namespace {

// What the file is now: its modification time and size (a change makes a new thumbnail).
std::string stampOf(const fs::path& file) {
  std::error_code ec;
  auto time = fs::last_write_time(file, ec).time_since_epoch().count();
  return std::to_string(time) + "/" + std::to_string(fs::file_size(file, ec));
}

// A pattern scriptal: one in a folder named patterns (the studio's Patterns, run by `deco fill`).
bool isPatternScriptal(const std::string& path) {
  fs::path folder = fs::path(path).parent_path();
  return std::find(folder.begin(), folder.end(), fs::path("patterns")) != folder.end();
}

// The pattern a pattern scriptal's thumbnail fills with: the PNG that the `deco fill` line of its
// leading comment names with --pattern, when that file is beside it, else the first PNG beside
// it (by name); nullopt when there is none.
std::optional<fs::path> patternBeside(const fs::path& scriptal) {
  static constexpr FileKind kHead{kScriptalFile.noun, kScriptalFile.article, 64 << 10};
  std::string problem;
  std::istringstream in(readRegularFile(scriptal, kHead, problem, true).value_or(""));
  std::error_code ec;
  for (std::string line; std::getline(in, line) && line.rfind("//", 0) == 0;) {
    size_t at = line.find("--pattern ");
    if (at == std::string::npos) continue;
    std::istringstream words(line.substr(at + 10));
    std::string named;
    words >> named;
    fs::path beside = scriptal.parent_path() / fs::path(named).filename();
    if (!named.empty() && fs::is_regular_file(beside, ec)) return beside;
  }
  std::vector<fs::path> pngs;
  for (const auto& e : fs::directory_iterator(scriptal.parent_path(), ec))
    if (e.path().extension() == ".png" && e.is_regular_file(ec)) pngs.push_back(e.path());
  if (pngs.empty()) return std::nullopt;
  return *std::min_element(pngs.begin(), pngs.end());
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void Thumbnails::request(size_t root, const std::string& path, const fs::path& file, Done done) {
  std::string stamp = stampOf(file);
  {
    std::lock_guard lock(mutex_);
    auto cached = cache_.find(file.string());
    if (cached == cache_.end() || cached->second.first != stamp) {
      queue_.push_back({root, path, file, stamp, std::move(done)});
      wake_.notify_one();
      return;
    }
  }
  done(cache_.at(file.string()).second);  // a cached entry is never erased, only replaced
}

void Thumbnails::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      auto cached = cache_.find(job.file.string());
      if (cached != cache_.end() && cached->second.first == job.stamp) {  // asked twice: made once
        Result result = cached->second.second;
        lock.unlock();
        job.done(result);
        continue;
      }
    }
    Result result = render(job);
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      cache_[job.file.string()] = {job.stamp, result};
    }
    job.done(result);
  }
}

Thumbnails::Result Thumbnails::render(const Job& job) {
  std::error_code ec;
  fs::create_directories(workDir_, ec);
  std::string size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
  // A pattern scriptal is filled as `deco fill` fills it: the thumbnail is the fill of its size.
  if (isPatternScriptal(job.path)) {
    std::optional<fs::path> pattern = patternBeside(job.file);
    if (!pattern) return {"", job.path + ": no pattern image (.png) beside it to fill with"};
    return run(job, {"fill", job.file.string(), "--pattern", pattern->string(), "--size", size, "--max-steps", "400",
                     "--step-timeout", "2", "--max-memory", "1G", "-q"});
  }
  std::vector<std::string> args = {"run", job.file.string(), "--size", size, "--margin", "6", "--max-steps", "400",
                                   "--max-modules", "200000", "--step-timeout", "2", "--max-memory", "1G", "-q"};
  // A tool runs its own events file, clicking into the shapes beside it.
  fs::path events = job.file.parent_path() / "events" / (job.file.stem().string() + ".json");
  fs::path shapes = job.file.parent_path() / "shapes.svg";
  if (fs::is_regular_file(events, ec)) {
    args.insert(args.end(), {"--events", events.string()});
    if (fs::is_regular_file(shapes, ec)) args.insert(args.end(), {"--boundary", shapes.string()});
    return run(job, args);
  }
  Result result = run(job, args);
  // A fill that needs a boundary fails without one: it gets the one it opens with in the studio.
  std::optional<std::pair<size_t, std::string>> fallback = defaultShapes(roots_, job.root, job.path);
  if (!result.png.empty() || !fallback) return result;
  args.insert(args.end(), {"--boundary", roots_.resolve(fallback->first, fallback->second).file.string()});
  return run(job, args);
}

Thumbnails::Result Thumbnails::run(const Job& job, std::vector<std::string> args) {
  std::error_code ec;
  fs::path out = workDir_ / "thumbnail.png";
  fs::remove(out, ec);
  args.insert(args.begin(), binary_.empty() ? "/proc/self/exe" : binary_.string());
  args.insert(args.end(), {"-o", out.string()});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  int error = 0;
  {
    std::lock_guard lock(mutex_);
    if (!stopping_) error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    if (!stopping_ && error == 0) running_ = pid;
  }
  posix_spawn_file_actions_destroy(&actions);
  if (pid <= 0) return {"", error ? "cannot run " + args[0] : "the server is stopping"};
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kTimeLimitSeconds);
  int status = 0;
  bool late = false;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (!late && std::chrono::steady_clock::now() > deadline) {
      late = true;
      kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  {
    std::lock_guard lock(mutex_);
    running_ = -1;
  }
  if (late) return {"", job.path + " ran longer than " + std::to_string(static_cast<int>(kTimeLimitSeconds)) + " s"};
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::is_regular_file(out, ec))
    return {"", "deco " + args[1] + " " + job.path + " failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"};
  Result result{readAll(out), ""};
  fs::remove(out, ec);
  return result;
}

}  // namespace deco
