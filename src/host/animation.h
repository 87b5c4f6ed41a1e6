// Animation: the frames of a run — its timeline frames when the scriptal makes them, else one
// per simulation step, the rule `--frames` follows — encoded as one WebM (VP9), MP4 (H.264) or
// GIF file by ffmpeg (Debian's `ffmpeg` package). ffmpeg is spawned as a process (argv, no
// shell) with the frames piped on its stdin as raw 8-bit RGBA, rendered in this process exactly
// as the PNG export draws them (a 3D scene shaded through EGL, render/export.h renderSceneImage);
// no frame goes through a file.
//
// Conventions:
// - Every frame is drawn in one window, so the picture does not jump: the scriptal's
//   setSceneBBox when every frame has the same, else the union of every frame's window (its
//   setSceneBBox, or the bounds of what it draws; in 3D the box the camera fits). The size,
//   margin, y direction and view are those of OutputOptions, as for a PNG.
// - A video has no transparency: without a background the frames are drawn on white. WebM and
//   MP4 are 4:2:0, so an odd side is padded by one pixel of the background.
// - GIF gets a palette made for the whole animation (ffmpeg's palettegen / paletteuse) and loops.
// - The same frames and options give byte-identical files (ffmpeg runs with -bitexact, one
//   thread, no metadata).
// - Frames are kept (as recorded Scenes) until the file is encoded.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/export.h"
#include "render/scene.h"
#include "render/view.h"

namespace deco {

constexpr double kDefaultFps = 12;
constexpr double kMinFps = 0.1, kMaxFps = 120;

// ffmpeg is not installed: the message names it and the Debian package that has it.
struct EncoderUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct AnimationOptions {
  OutputOptions output;
  double fps = kDefaultFps;  // frames per second, from kMinFps to kMaxFps
};

// Throws EncoderUnavailable when no `ffmpeg` is on PATH (a host checks before it runs a model).
void requireEncoder();

class Animation {
 public:
  // Keeps a copy of `frame` as the next frame.
  void add(const Scene& frame) { frames_.push_back(frame); }
  const std::vector<Scene>& frames() const { return frames_; }

  // The animation in `format` (WebM, MP4 or GIF). Throws EncoderUnavailable, std::invalid_argument
  // for no frames, a bad option or a format that is no animation, std::runtime_error with
  // ffmpeg's own message when it fails, and what rendering a frame throws (render/export.h).
  std::string encode(ExportFormat format, const AnimationOptions& options) const;
  // The same written to `path` (its extension picks the format) atomically: a failed encoding
  // leaves no file; also throws std::runtime_error naming the path when it cannot be written.
  void write(const std::filesystem::path& path, const AnimationOptions& options) const;

 private:
  void encodeInto(const std::filesystem::path& file, ExportFormat format, const AnimationOptions& options) const;
  std::vector<Scene> frames_;
};

}  // namespace deco
