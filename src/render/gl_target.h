// GL target: the shaded PNG of a 3D scene (render/scene3d.h), drawn by OpenGL ES 3 headless —
// an EGL display on EGL_PLATFORM_SURFACELESS_MESA (Mesa's llvmpipe without a GPU, the GPU's
// driver with one), no window — into an offscreen multisampled framebuffer (kGlSamples, or the
// most the driver has), depth-tested, lit per pixel by the scene's lights with the front or back
// material of the side seen (render/shading.h is the equation), through the camera
// (render/camera.h). Segments are drawn unlit, 1 px wide. The resolved pixels are read back and
// written as 8-bit RGBA by the project's PNG writer (image/image.h); where nothing is drawn the
// background shows (transparent unless one is given).
//
// The scene is drawn from Scene3DUse::Shaded's vertices as they are (client-side arrays: no
// OpenGL buffer to allocate, zero and fill).
//
// GlStart makes the EGL display, the context and, when the output's size is given (both sides),
// the framebuffers on a thread of its own, so that loading Mesa and LLVM, creating the context and
// clearing 66 MB of multisampled buffers at 1920×1080 happen on the second core while the caller
// collects the scene (render/export.cpp); the drawing then takes them over. What is drawn does not
// depend on it: the same calls make the same pixels.
//
// A machine without a working EGL (no libEGL vendor, no surfaceless platform, no OpenGL ES 3
// context) gets GlUnavailable naming the step that failed and what to install; nothing is drawn
// and no other output is attempted. A failure on GlStart's thread is thrown when the drawing
// takes it over, as if it had happened there.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "image/image.h"
#include "render/camera.h"
#include "render/scene3d.h"

namespace deco {

constexpr int kGlSamples = 4;

struct GlUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The OpenGL start of a shaded picture of `options`' size, begun on a thread when made; taken
// over by one drawing (renderShadedPng, renderShadedImage), or given up (the destructor waits
// for the thread and releases what it made).
class GlStart {
 public:
  explicit GlStart(const OutputOptions& options);
  ~GlStart();
  GlStart(const GlStart&) = delete;
  GlStart& operator=(const GlStart&) = delete;

  struct Started;
  // Waits for the thread; throws what it failed with; the context is current on this thread.
  Started& take();

 private:
  std::unique_ptr<Started> started_;
};

// `scene` collected for Scene3DUse::Shaded. Throws GlUnavailable as above, std::invalid_argument
// for an output larger than the driver's framebuffer or image/image.h's limits,
// std::runtime_error when drawing fails.
std::string renderShadedPng(const Scene3D& scene, const Camera& camera, const OutputOptions& options, GlStart& start);
// Its pixels (premultiplied, as image/image.h keeps them), for a host that encodes them itself
// (host/animation.h).
Image renderShadedImage(const Scene3D& scene, const Camera& camera, const OutputOptions& options, GlStart& start);

}  // namespace deco
