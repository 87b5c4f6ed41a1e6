#include "render/cairo_target.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <memory>
#include <numbers>
#include <stdexcept>

#include "core/atomic_file.h"
#include "render/path_canvas.h"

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

View cairoView(const Scene& scene, const OutputOptions& options) {
  View view = View::fit(scene, options);
  if (view.width() > kMaxCairoSide || view.height() > kMaxCairoSide ||
      int64_t{view.width()} * view.height() > kMaxCairoPixels)
    throw std::invalid_argument(
        "PNG and PDF output is limited to " + std::to_string(kMaxCairoSide) + " px per side and " +
        std::to_string(kMaxCairoPixels) + " px in total, not " + std::to_string(view.width()) +
        " × " + std::to_string(view.height()));
  return view;
}

void setSource(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

class CairoCanvas final : public PathCanvas {
 public:
  CairoCanvas(const Scene& scene, const Frame& toOutput, cairo_t* cr)
      : PathCanvas(scene.instances, toOutput), cr_(cr) {}

 protected:
  void emitPath(const Path& path, const Style& style, PathKind kind) override {
    cairo_new_path(cr_);
    for (const PathSegment& s : path.segments) {
      const auto& p = s.points;
      switch (s.type) {
        case PathSegment::Type::Move: cairo_move_to(cr_, p[0].x, p[0].y); break;
        case PathSegment::Type::Line: cairo_line_to(cr_, p[0].x, p[0].y); break;
        case PathSegment::Type::Cubic:
          cairo_curve_to(cr_, p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y);
          break;
        case PathSegment::Type::Close: cairo_close_path(cr_); break;
      }
    }
    paint(style, kind);
  }
  void emitCircle(Vector2 center, double radius, const Style& style) override {
    cairo_new_path(cr_);
    cairo_arc(cr_, center.x, center.y, radius, 0, 2 * std::numbers::pi);
    cairo_close_path(cr_);
    paint(style, PathKind::FillStroke);
  }

 private:
  // Fills, then strokes, the current path, and clears it.
  void paint(const Style& style, PathKind kind) {
    if (fills(style, kind)) {
      setSource(cr_, style.fill);
      cairo_fill_preserve(cr_);
    }
    if (strokes(style)) {
      setSource(cr_, style.stroke);
      cairo_set_line_width(cr_, style.lineWidth);
      cairo_stroke_preserve(cr_);
    }
    cairo_new_path(cr_);
  }

  cairo_t* cr_;
};

void drawScene(cairo_surface_t* surface, const Scene& scene, const View& view,
               const OutputOptions& options) {
  Context cr(cairo_create(surface));
  check(cairo_status(cr.get()), "creating a Cairo context");
  if (options.background) {
    setSource(cr.get(), *options.background);
    cairo_paint(cr.get());
  }
  cairo_set_antialias(cr.get(), CAIRO_ANTIALIAS_GRAY);
  cairo_set_line_cap(cr.get(), CAIRO_LINE_CAP_ROUND);
  cairo_set_miter_limit(cr.get(), 4);
  CairoCanvas canvas(scene, view.toOutput(), cr.get());
  replay(scene.frame, canvas);
  check(cairo_status(cr.get()), "Cairo drawing");
}

}  // namespace

std::string renderPng(const Scene& scene, const OutputOptions& options) {
  View view = cairoView(scene, options);
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, view.width(), view.height()));
  check(cairo_surface_status(surface.get()), "creating a Cairo image");
  drawScene(surface.get(), scene, view, options);
  std::string png;
  check(cairo_surface_write_to_png_stream(surface.get(), appendToString, &png), "PNG encoding");
  return png;
}

std::string renderPdf(const Scene& scene, const OutputOptions& options) {
  View view = cairoView(scene, options);
  std::string pdf;  // declared first: the surface writes into it until it is destroyed
  Surface surface(
      cairo_pdf_surface_create_for_stream(appendToString, &pdf, view.width(), view.height()));
  check(cairo_surface_status(surface.get()), "creating a Cairo PDF");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, kPdfCreationDate);
  drawScene(surface.get(), scene, view, options);
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "PDF encoding");
  surface.reset();
  return pdf;
}

void writePng(const Scene& scene, const OutputOptions& options, const std::filesystem::path& path) {
  writeFileAtomically(path, renderPng(scene, options));
}

void writePdf(const Scene& scene, const OutputOptions& options, const std::filesystem::path& path) {
  writeFileAtomically(path, renderPdf(scene, options));
}

}  // namespace deco
