#include "render/cairo_target.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "render/cairo_functions.h"
#include "render/cairo_paths.h"
#include "render/tinted_images.h"

namespace deco {
namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

// A cairo_write_func_t appending to the std::string `closure`.
cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  try {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  } catch (...) {
    return CAIRO_STATUS_NO_MEMORY;
  }
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string(what) + " failed: " + cairo_status_to_string(status));
}

View cairoView(const DisplayList& shown, const OutputOptions& options) {
  View view = View::fit(shown, options);
  checkCairoSize(view.width(), view.height());
  return view;
}

void setSource(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// An Image as a Cairo ARGB32 surface (premultiplied, rounded to 8 bits).
Surface imageSurface(const Image& image) {
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width(), image.height()));
  check(cairo_surface_status(surface.get()), "creating a Cairo image");
  cairo_surface_flush(surface.get());
  unsigned char* bytes = cairo_image_surface_get_data(surface.get());
  int stride = cairo_image_surface_get_stride(surface.get());
  auto byte = [](float v, float limit) { return static_cast<uint32_t>(std::lround(std::clamp(v, 0.0f, limit) * 255)); };
  for (int y = 0; y < image.height(); ++y) {
    auto* row = reinterpret_cast<uint32_t*>(bytes + static_cast<ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width(); ++x) {
      const Rgba& p = image.at(x, y);
      float a = std::clamp(p.a, 0.0f, 1.0f);
      row[x] = byte(a, 1) << 24 | byte(p.r, a) << 16 | byte(p.g, a) << 8 | byte(p.b, a);
    }
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

// The Cairo operator of a pattern blend mode: Cairo has the W3C modes; the others (and
// Dissolve) are drawn as Normal.
cairo_operator_t cairoOperator(BlendMode mode) {
  switch (mode) {
    case BlendMode::kMultiply: return CAIRO_OPERATOR_MULTIPLY;
    case BlendMode::kScreen: return CAIRO_OPERATOR_SCREEN;
    case BlendMode::kOverlay: return CAIRO_OPERATOR_OVERLAY;
    case BlendMode::kDarken: return CAIRO_OPERATOR_DARKEN;
    case BlendMode::kLighten: return CAIRO_OPERATOR_LIGHTEN;
    case BlendMode::kColorDodge: return CAIRO_OPERATOR_COLOR_DODGE;
    case BlendMode::kColorBurn: return CAIRO_OPERATOR_COLOR_BURN;
    case BlendMode::kHardLight: return CAIRO_OPERATOR_HARD_LIGHT;
    case BlendMode::kSoftLight: return CAIRO_OPERATOR_SOFT_LIGHT;
    case BlendMode::kDifference: return CAIRO_OPERATOR_DIFFERENCE;
    case BlendMode::kExclusion: return CAIRO_OPERATOR_EXCLUSION;
    case BlendMode::kHue: return CAIRO_OPERATOR_HSL_HUE;
    case BlendMode::kSaturation: return CAIRO_OPERATOR_HSL_SATURATION;
    case BlendMode::kColor: return CAIRO_OPERATOR_HSL_COLOR;
    case BlendMode::kLuminosity: return CAIRO_OPERATOR_HSL_LUMINOSITY;
    default: return CAIRO_OPERATOR_OVER;
  }
}

class CairoCanvas final : public PathCanvas {
 public:
  CairoCanvas(const Scene& scene, const Frame& toOutput, cairo_t* cr)
      : PathCanvas(scene.instances, toOutput, scene.images.get()), cr_(cr) {}

 protected:
  void emitPath(const Path& path, const Style& style, PathKind kind) override {
    drawCairoPath(cr_, path, style, kind);
  }
  void emitCircle(Vector2 center, double radius, const Style& style) override {
    drawCairoCircle(cr_, center, radius, style);
  }
  // A surface pattern under the image's matrix, filtered bilinearly, transparent beyond its edge.
  void emitImage(uint32_t id, const Image& image, const Affine2& m, const Style& style,
                 const ImageBlending& blending) override {
    if (!m.inverse()) return;  // Cairo refuses a singular matrix; nothing would show anyway
    TintedImages::Entry entry = tinted_.get(id, image, tintOf(style, blending));
    if (entry.isNew) surfaces_.push_back(imageSurface(*entry.image));
    cairo_matrix_t matrix{m.xx, m.yx, m.xy, m.yy, m.x0, m.y0};
    cairo_save(cr_);
    cairo_transform(cr_, &matrix);
    cairo_set_source_surface(cr_, surfaces_[entry.index].get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_BILINEAR);
    cairo_set_operator(cr_, cairoOperator(blending.pattern));
    cairo_paint(cr_);
    cairo_restore(cr_);
  }

 private:
  cairo_t* cr_;
  TintedImages tinted_;
  std::vector<Surface> surfaces_;  // by TintedImages index
};

void drawScene(cairo_surface_t* surface, const DisplayList& shown, const View& view,
               const OutputOptions& options) {
  Context cr(cairo_create(surface));
  check(cairo_status(cr.get()), "creating a Cairo context");
  if (options.background) {
    setSource(cr.get(), *options.background);
    cairo_paint(cr.get());
  }
  setCairoDrawingConventions(cr.get());
  CairoCanvas canvas(shown.scene(), view.toOutput(), cr.get());
  shown.draw(canvas, {.handles = options.handles});
  check(cairo_status(cr.get()), "Cairo drawing");
}

}  // namespace

void checkCairoSize(int width, int height) {
  if (width > kMaxCairoSide || height > kMaxCairoSide || int64_t{width} * height > kMaxCairoPixels)
    throw std::invalid_argument("PNG and PDF output is limited to " + std::to_string(kMaxCairoSide) +
                                " px per side and " + std::to_string(kMaxCairoPixels) + " px in total, not " +
                                std::to_string(width) + " × " + std::to_string(height));
}

namespace {

// The scene drawn into a Cairo ARGB32 image of its view's size.
Surface rasterSurface(const Scene& scene, const OutputOptions& options) {
  DisplayList shown(scene);
  View view = cairoView(shown, options);
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, view.width(), view.height()));
  check(cairo_surface_status(surface.get()), "creating a Cairo image");
  drawScene(surface.get(), shown, view, options);
  cairo_surface_flush(surface.get());
  return surface;
}

}  // namespace

Image renderImage(const Scene& scene, const OutputOptions& options) {
  Surface surface = rasterSurface(scene, options);
  const unsigned char* bytes = cairo_image_surface_get_data(surface.get());
  int stride = cairo_image_surface_get_stride(surface.get());
  Image image(cairo_image_surface_get_width(surface.get()), cairo_image_surface_get_height(surface.get()));
  constexpr float k = 1.0f / 255;
  for (int y = 0; y < image.height(); ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(bytes + static_cast<ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width(); ++x) {
      uint32_t p = row[x];
      image.at(x, y) = {((p >> 16) & 255) * k, ((p >> 8) & 255) * k, (p & 255) * k, (p >> 24) * k};
    }
  }
  return image;
}

std::string renderPng(const Scene& scene, const OutputOptions& options) {
  Surface surface = rasterSurface(scene, options);
  std::string png;
  check(cairo_surface_write_to_png_stream(surface.get(), appendToString, &png), "PNG encoding");
  return png;
}

std::string renderPdf(const Scene& scene, const OutputOptions& options) {
  DisplayList shown(scene);
  View view = cairoView(shown, options);
  std::string pdf;  // declared first: the surface writes into it until it is destroyed
  Surface surface(
      cairo_pdf_surface_create_for_stream(appendToString, &pdf, view.width(), view.height()));
  check(cairo_surface_status(surface.get()), "creating a Cairo PDF");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, kPdfCreationDate);
  drawScene(surface.get(), shown, view, options);
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "PDF encoding");
  surface.reset();
  return pdf;
}

}  // namespace deco
