#include "render/cairo_paths.h"

#include <numbers>

namespace deco {
namespace {

void setSource(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// Fills, then strokes, the current path, and clears it.
void paint(cairo_t* cr, const Style& style, PathKind kind) {
  if (fills(style, kind)) {
    setSource(cr, style.fill);
    cairo_fill_preserve(cr);
  }
  if (strokes(style)) {
    setSource(cr, style.stroke);
    cairo_set_line_width(cr, style.lineWidth);
    cairo_stroke_preserve(cr);
  }
  cairo_new_path(cr);
}

}  // namespace

void setCairoDrawingConventions(cairo_t* cr) {
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_GRAY);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_miter_limit(cr, 4);
}

void drawCairoPath(cairo_t* cr, const Path& path, const Style& style, PathKind kind) {
  cairo_new_path(cr);
  for (const PathSegment& s : path.segments) {
    const auto& p = s.points;
    switch (s.type) {
      case PathSegment::Type::Move: cairo_move_to(cr, p[0].x, p[0].y); break;
      case PathSegment::Type::Line: cairo_line_to(cr, p[0].x, p[0].y); break;
      case PathSegment::Type::Cubic: cairo_curve_to(cr, p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y); break;
      case PathSegment::Type::Close: cairo_close_path(cr); break;
    }
  }
  paint(cr, style, kind);
}

void drawCairoCircle(cairo_t* cr, Vector2 center, double radius, const Style& style) {
  cairo_new_path(cr);
  cairo_arc(cr, center.x, center.y, radius, 0, 2 * std::numbers::pi);
  cairo_close_path(cr);
  paint(cr, style, PathKind::FillStroke);
}

}  // namespace deco
