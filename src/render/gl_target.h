// GL target: the shaded PNG of a 3D scene (render/scene3d.h), drawn by OpenGL ES 3 headless —
// an EGL display on EGL_PLATFORM_SURFACELESS_MESA (Mesa's llvmpipe without a GPU, the GPU's
// driver with one), no window — into an offscreen multisampled framebuffer (kGlSamples, or the
// most the driver has), depth-tested, lit per pixel by the scene's lights with the front or back
// material of the side seen (render/shading.h is the equation), through the camera
// (render/camera.h). Segments are drawn unlit, 1 px wide. The resolved pixels are read back and
// written as 8-bit RGBA by the project's PNG writer (image/image.h); where nothing is drawn the
// background shows (transparent unless one is given).
//
// A machine without a working EGL (no libEGL vendor, no surfaceless platform, no OpenGL ES 3
// context) gets GlUnavailable naming the step that failed and what to install; nothing is drawn
// and no other output is attempted.
#pragma once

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

// Throws GlUnavailable as above, std::invalid_argument for an output larger than the driver's
// framebuffer or image/image.h's limits, std::runtime_error when drawing fails.
std::string renderShadedPng(const Scene3D& scene, const Camera& camera, const OutputOptions& options);
// Its pixels (premultiplied, as image/image.h keeps them), for a host that encodes them itself
// (host/animation.h).
Image renderShadedImage(const Scene3D& scene, const Camera& camera, const OutputOptions& options);

}  // namespace deco
