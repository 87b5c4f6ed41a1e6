#include "host/animation.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <thread>

#include "core/at_scope_exit.h"
#include "core/child_signals.h"
#include "core/atomic_file.h"
#include "render/bounds.h"
#include "render/display_list.h"
#include "render/scene3d.h"

extern char** environ;

namespace deco {
namespace {

namespace fs = std::filesystem;

constexpr const char* kEncoder = "ffmpeg";

// The ffmpeg PATH finds (as posix_spawnp would), or empty.
fs::path encoderOnPath() {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    fs::path candidate = fs::path(folder.empty() ? "." : folder) / kEncoder;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

fs::path encoder() {
  fs::path found = encoderOnPath();
  if (found.empty())
    throw EncoderUnavailable(
        "animations (.webm, .mp4, .gif) are encoded by ffmpeg, which is not on PATH: install Debian's ffmpeg "
        "package (apt-get install --no-install-recommends ffmpeg)");
  return found;
}

// The window every frame is drawn in (see the header); nullopt when every frame has the same
// sceneBBox already, or none draws anything.
std::optional<SceneBBox> commonWindow(const std::vector<Scene>& frames, const OutputOptions& options) {
  auto same = [](const std::optional<SceneBBox>& a, const std::optional<SceneBBox>& b) {
    return a && b && a->min == b->min && a->max == b->max;
  };
  if (std::all_of(frames.begin(), frames.end(), [&](const Scene& f) { return same(f.sceneBBox, frames.front().sceneBBox); }))
    return std::nullopt;
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vector3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  auto add = [&](Vector3 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  };
  bool solid = false;
  for (const Scene& frame : frames) {
    if (frame.sceneBBox && isFinite(frame.sceneBBox->min) && isFinite(frame.sceneBBox->max)) {
      add(frame.sceneBBox->min);
      add(frame.sceneBBox->max);
      solid = solid || frame.sceneBBox->min.z < frame.sceneBBox->max.z;
      continue;
    }
    DisplayList shown(frame);
    Scene3D scene3D = options.view.plan ? Scene3D{} : collectScene3D(shown, {.handles = options.handles});
    if (scene3D.is3D) {
      solid = true;
      if (scene3D.bounds.min.x <= scene3D.bounds.max.x) {
        add(scene3D.bounds.min);
        add(scene3D.bounds.max);
      }
      continue;
    }
    Bounds2 drawn = geometryBounds(shown, {.handles = options.handles});
    if (drawn.empty()) continue;
    add({drawn.min.x, drawn.min.y, 0});
    add({drawn.max.x, drawn.max.y, 0});
  }
  if (!(lo.x <= hi.x)) return std::nullopt;
  if (!solid) lo.z = hi.z = 0;
  // A 3D window needs a z range to count as one (render/camera.h); a flat solid gets a sliver.
  if (solid && !(lo.z < hi.z)) {
    double sliver = 1e-6 * std::max({hi.x - lo.x, hi.y - lo.y, 1e-3});
    lo.z -= sliver;
    hi.z += sliver;
  }
  return SceneBBox{lo, hi};
}

// A frame's pixels for ffmpeg: 8-bit RGBA, opaque (drawn on an opaque background, so the
// premultiplied colour is the colour).
std::vector<uint8_t> opaqueRgba8(const Image& image) {
  std::vector<uint8_t> bytes(static_cast<size_t>(image.width()) * image.height() * 4);
  const float* p = image.data();
  for (size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = i % 4 == 3 ? 255 : static_cast<uint8_t>(std::clamp(p[i], 0.0f, 1.0f) * 255.0f + 0.5f);
  return bytes;
}

std::string decimal(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string hexColor(const Color& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  char text[16];
  std::snprintf(text, sizeof text, "0x%02X%02X%02X", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

// ffmpeg's arguments after its input: the filter and codec of `format`, deterministic.
std::vector<std::string> encoderArguments(ExportFormat format, const Color& background) {
  std::string pad = "pad=ceil(iw/2)*2:ceil(ih/2)*2:0:0:" + hexColor(background);
  std::vector<std::string> common = {"-fflags", "+bitexact", "-flags:v", "+bitexact", "-map_metadata", "-1", "-threads", "1"};
  std::vector<std::string> codec;
  switch (format) {
    case ExportFormat::Webm:
      codec = {"-vf", pad, "-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-crf", "30", "-b:v", "0", "-deadline", "good",
               "-cpu-used", "4", "-row-mt", "0", "-f", "webm"};
      break;
    case ExportFormat::Mp4:
      codec = {"-vf", pad, "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", "-preset", "medium",
               "-movflags", "+faststart", "-f", "mp4"};
      break;
    case ExportFormat::Gif:
      codec = {"-filter_complex", "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a",
               "-loop", "0", "-f", "gif"};
      break;
    default:
      throw std::invalid_argument("." + std::string(extensionOf(format)) + " is no animation format (use .webm, .mp4 or .gif)");
  }
  common.insert(common.end(), codec.begin(), codec.end());
  return common;
}

// ffmpeg running with a pipe to its stdin; its stderr is collected for the message when it fails.
class EncoderProcess {
 public:
  explicit EncoderProcess(const std::vector<std::string>& arguments) {
    int input[2], errors[2];
    if (pipe2(input, O_CLOEXEC) != 0) throw std::runtime_error(std::string("ffmpeg: pipe: ") + std::strerror(errno));
    if (pipe2(errors, O_CLOEXEC) != 0) {
      close(input[0]);
      close(input[1]);
      throw std::runtime_error(std::string("ffmpeg: pipe: ") + std::strerror(errno));
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, input[0], 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, errors[1], 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, defaultChildSignals(attr));
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    int error = posix_spawn(&pid_, arguments[0].c_str(), &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    close(input[0]);
    close(errors[1]);
    if (error != 0) {
      close(input[1]);
      close(errors[0]);
      throw std::runtime_error(arguments[0] + ": cannot start: " + std::strerror(error));
    }
    input_ = input[1];
    reader_ = std::thread([this, fd = errors[0]] {
      char buffer[4096];
      for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;
        if (errors_.size() < 64 * 1024) errors_.append(buffer, static_cast<size_t>(n));
      }
      close(fd);
    });
  }
  ~EncoderProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      finish();
    }
  }
  EncoderProcess(const EncoderProcess&) = delete;
  EncoderProcess& operator=(const EncoderProcess&) = delete;

  // Writes one frame; false when ffmpeg stopped reading (it failed: finish() says why).
  bool write(const std::vector<uint8_t>& bytes) {
    const uint8_t* at = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
      ssize_t n = ::write(input_, at, left);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return false;
      at += n;
      left -= static_cast<size_t>(n);
    }
    return true;
  }
  // Ends the input and waits; throws std::runtime_error with ffmpeg's message unless it succeeded.
  void finish() {
    if (input_ >= 0) close(input_);
    input_ = -1;
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (reader_.joinable()) reader_.join();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    std::string said = errors_;
    while (!said.empty() && (said.back() == '\n' || said.back() == '\r')) said.pop_back();
    throw std::runtime_error("ffmpeg failed" + (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")" : "") +
                             (said.empty() ? std::string() : ": " + said));
  }

 private:
  pid_t pid_ = -1;
  int input_ = -1;
  std::thread reader_;
  std::string errors_;
};

}  // namespace

void requireEncoder() { encoder(); }

void Animation::encodeInto(const fs::path& file, ExportFormat format, const AnimationOptions& options) const {
  if (frames_.empty()) throw std::invalid_argument("an animation needs at least one frame; the run drew none");
  if (!(options.fps >= kMinFps && options.fps <= kMaxFps))
    throw std::invalid_argument("fps " + decimal(options.fps) + ": expected frames per second from " + decimal(kMinFps) +
                                " to " + decimal(kMaxFps));
  OutputOptions output = options.output;
  Color background = output.background.value_or(Color{1, 1, 1, 1});
  background.a = 1;
  output.background = background;
  std::vector<std::string> codec = encoderArguments(format, background);
  std::optional<SceneBBox> window = commonWindow(frames_, output);
  auto draw = [&](const Scene& frame) {
    if (!window) return renderSceneImage(frame, output);
    Scene framed = frame;
    framed.sceneBBox = window;
    return renderSceneImage(framed, output);
  };

  Image first = draw(frames_.front());
  std::string size = std::to_string(first.width()) + "x" + std::to_string(first.height());
  std::vector<std::string> arguments = {encoder().string(), "-nostdin", "-hide_banner", "-loglevel", "error",
                                        "-f", "rawvideo", "-pix_fmt", "rgba", "-video_size", size,
                                        "-framerate", decimal(options.fps), "-i", "pipe:0"};
  arguments.insert(arguments.end(), codec.begin(), codec.end());
  arguments.insert(arguments.end(), {"-y", file.string()});

  // A write to ffmpeg after it failed returns EPIPE instead of ending the process.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &previous);
  AtScopeExit restore{[&] { sigaction(SIGPIPE, &previous, nullptr); }};

  EncoderProcess ffmpeg(arguments);
  bool open = ffmpeg.write(opaqueRgba8(first));
  for (size_t i = 1; open && i < frames_.size(); ++i) {
    Image image = draw(frames_[i]);
    if (image.width() != first.width() || image.height() != first.height())
      throw std::logic_error("animation frame " + std::to_string(i + 1) + " is " + std::to_string(image.width()) + "x" +
                             std::to_string(image.height()) + ", not " + size);
    open = ffmpeg.write(opaqueRgba8(image));
  }
  ffmpeg.finish();
}

std::string Animation::encode(ExportFormat format, const AnimationOptions& options) const {
  // Written to a file (MP4 seeks back to write its index), read back, and removed.
  AtomicFile file(fs::temp_directory_path() / ("deco-animation." + std::string(extensionOf(format))));
  encodeInto(file.temporaryPath(), format, options);
  std::ifstream in(file.temporaryPath(), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw std::runtime_error("cannot read the encoded animation back");
  return bytes;
}

void Animation::write(const fs::path& path, const AnimationOptions& options) const {
  ExportFormat format = exportFormatOf(path, ExportKind::Animation);
  AtomicFile file(path);
  encodeInto(file.temporaryPath(), format, options);
  file.commit();
}

}  // namespace deco
