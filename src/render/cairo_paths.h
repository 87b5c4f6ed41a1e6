// Cairo drawing of PathCanvas output, shared by the Cairo targets (cairo_target.h) and the
// pattern-fill layer (pattern_canvas.h): the path filled (FillStroke shapes with a visible fill)
// and then stroked, with the conventions every 2D target has — antialiased, round caps, miter
// joins with SVG's default miter limit of 4.
#pragma once

#include "render/cairo_functions.h"

#include "render/path_canvas.h"

namespace deco {

// Sets the antialiasing, caps and joins above on `cr`.
void setCairoDrawingConventions(cairo_t* cr);
void drawCairoPath(cairo_t* cr, const Path& path, const Style& style, PathKind kind);
void drawCairoCircle(cairo_t* cr, Vector2 center, double radius, const Style& style);

}  // namespace deco
