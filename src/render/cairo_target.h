// Cairo targets: a Scene rendered with Cairo as PNG (raster, ARGB, transparent where nothing is
// drawn unless a background is given) or PDF (vector, one page of width × height points),
// fitted by View (view.h), drawn from the DisplayList (render/display_list.h) and converted by
// PathCanvas (path_canvas.h) exactly as the SVG target is: antialiased, round caps, miter joins with SVG's default miter limit of 4, instances drawn
// in place. PDF output is byte-identical across runs: its creation date is fixed
// (kPdfCreationDate) instead of the current time. An image (RenderAPI::image) is a surface
// pattern of its tinted pixels (render/tinted_images.h) under the current matrix, filtered
// bilinearly, composited with the Cairo operator of kpsPatternBlendMode where Cairo has one
// (the W3C modes), else source-over; an image the scene's ImageLibrary lacks throws
// std::out_of_range.
#pragma once

#include <cstdint>
#include <string>

#include "image/image.h"
#include "render/scene.h"
#include "render/view.h"

namespace deco {

constexpr int kMaxCairoSide = 16384;                  // pixels per side
constexpr int64_t kMaxCairoPixels = 256'000'000;      // width × height
constexpr const char* kPdfCreationDate = "2000-01-01T00:00:00Z";

// Throws std::invalid_argument for a size over the limits above (a host checks a size it was
// given before it runs the model).
void checkCairoSize(int width, int height);

// Each throws std::invalid_argument for bad options (View) or a size over the limits above,
// CommandStreamError for a malformed scene, and std::runtime_error when Cairo fails.
std::string renderPng(const Scene& scene, const OutputOptions& options);
// The pixels of renderPng's picture (premultiplied, as image/image.h keeps them), for a host that
// encodes them itself (host/animation.h).
Image renderImage(const Scene& scene, const OutputOptions& options);
std::string renderPdf(const Scene& scene, const OutputOptions& options);

}  // namespace deco
