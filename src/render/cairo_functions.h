// Cairo's functions opened on first use (dlopen of libcairo.so.2, Debian's libcairo2) instead of
// linked, so that a run writing no PNG, PDF or pattern fill never loads Cairo nor the sixteen
// libraries it pulls in (fontconfig, freetype, pixman, X11, xcb, …; start-up, issue 16). A file
// that draws with Cairo (render/cairo_target.cpp, render/cairo_paths.cpp,
// render/pattern_canvas.cpp) includes this header, directly or through render/cairo_paths.h;
// the names below then stand for the loaded functions (as functions: calls, &name and
// decltype(&name) mean what they meant), the library opened by the first call. A function used anywhere must be listed here (an unlisted one fails to
// link: deco does not link libcairo).
#pragma once

#include <cairo-pdf.h>
#include <cairo.h>

namespace deco::cairo {

#define DECO_CAIRO_FUNCTIONS(X) \
  X(cairo_arc) \
  X(cairo_close_path) \
  X(cairo_create) \
  X(cairo_curve_to) \
  X(cairo_destroy) \
  X(cairo_fill_preserve) \
  X(cairo_get_source) \
  X(cairo_image_surface_create) \
  X(cairo_image_surface_get_data) \
  X(cairo_image_surface_get_height) \
  X(cairo_image_surface_get_stride) \
  X(cairo_image_surface_get_width) \
  X(cairo_line_to) \
  X(cairo_move_to) \
  X(cairo_new_path) \
  X(cairo_paint) \
  X(cairo_pattern_set_filter) \
  X(cairo_pdf_surface_create_for_stream) \
  X(cairo_pdf_surface_set_metadata) \
  X(cairo_restore) \
  X(cairo_save) \
  X(cairo_set_antialias) \
  X(cairo_set_line_cap) \
  X(cairo_set_line_width) \
  X(cairo_set_miter_limit) \
  X(cairo_set_operator) \
  X(cairo_set_source_rgba) \
  X(cairo_set_source_surface) \
  X(cairo_status) \
  X(cairo_status_to_string) \
  X(cairo_stroke_preserve) \
  X(cairo_surface_destroy) \
  X(cairo_surface_finish) \
  X(cairo_surface_flush) \
  X(cairo_surface_mark_dirty) \
  X(cairo_surface_status) \
  X(cairo_surface_write_to_png_stream) \
  X(cairo_transform) \
  X(cairo_translate)

struct Functions {
#define DECO_CAIRO_POINTER(name) decltype(&::name) name = nullptr;
  DECO_CAIRO_FUNCTIONS(DECO_CAIRO_POINTER)
#undef DECO_CAIRO_POINTER
};

// The functions, libcairo.so.2 opened and every one looked up by the first call; throws
// std::runtime_error naming the library (or the missing function) when that fails.
const Functions& functions();

}  // namespace deco::cairo

#ifndef DECO_CAIRO_FUNCTIONS_DEFINITION
#define cairo_arc (*::deco::cairo::functions().cairo_arc)
#define cairo_close_path (*::deco::cairo::functions().cairo_close_path)
#define cairo_create (*::deco::cairo::functions().cairo_create)
#define cairo_curve_to (*::deco::cairo::functions().cairo_curve_to)
#define cairo_destroy (*::deco::cairo::functions().cairo_destroy)
#define cairo_fill_preserve (*::deco::cairo::functions().cairo_fill_preserve)
#define cairo_get_source (*::deco::cairo::functions().cairo_get_source)
#define cairo_image_surface_create (*::deco::cairo::functions().cairo_image_surface_create)
#define cairo_image_surface_get_data (*::deco::cairo::functions().cairo_image_surface_get_data)
#define cairo_image_surface_get_height (*::deco::cairo::functions().cairo_image_surface_get_height)
#define cairo_image_surface_get_stride (*::deco::cairo::functions().cairo_image_surface_get_stride)
#define cairo_image_surface_get_width (*::deco::cairo::functions().cairo_image_surface_get_width)
#define cairo_line_to (*::deco::cairo::functions().cairo_line_to)
#define cairo_move_to (*::deco::cairo::functions().cairo_move_to)
#define cairo_new_path (*::deco::cairo::functions().cairo_new_path)
#define cairo_paint (*::deco::cairo::functions().cairo_paint)
#define cairo_pattern_set_filter (*::deco::cairo::functions().cairo_pattern_set_filter)
#define cairo_pdf_surface_create_for_stream (*::deco::cairo::functions().cairo_pdf_surface_create_for_stream)
#define cairo_pdf_surface_set_metadata (*::deco::cairo::functions().cairo_pdf_surface_set_metadata)
#define cairo_restore (*::deco::cairo::functions().cairo_restore)
#define cairo_save (*::deco::cairo::functions().cairo_save)
#define cairo_set_antialias (*::deco::cairo::functions().cairo_set_antialias)
#define cairo_set_line_cap (*::deco::cairo::functions().cairo_set_line_cap)
#define cairo_set_line_width (*::deco::cairo::functions().cairo_set_line_width)
#define cairo_set_miter_limit (*::deco::cairo::functions().cairo_set_miter_limit)
#define cairo_set_operator (*::deco::cairo::functions().cairo_set_operator)
#define cairo_set_source_rgba (*::deco::cairo::functions().cairo_set_source_rgba)
#define cairo_set_source_surface (*::deco::cairo::functions().cairo_set_source_surface)
#define cairo_status (*::deco::cairo::functions().cairo_status)
#define cairo_status_to_string (*::deco::cairo::functions().cairo_status_to_string)
#define cairo_stroke_preserve (*::deco::cairo::functions().cairo_stroke_preserve)
#define cairo_surface_destroy (*::deco::cairo::functions().cairo_surface_destroy)
#define cairo_surface_finish (*::deco::cairo::functions().cairo_surface_finish)
#define cairo_surface_flush (*::deco::cairo::functions().cairo_surface_flush)
#define cairo_surface_mark_dirty (*::deco::cairo::functions().cairo_surface_mark_dirty)
#define cairo_surface_status (*::deco::cairo::functions().cairo_surface_status)
#define cairo_surface_write_to_png_stream (*::deco::cairo::functions().cairo_surface_write_to_png_stream)
#define cairo_transform (*::deco::cairo::functions().cairo_transform)
#define cairo_translate (*::deco::cairo::functions().cairo_translate)
#endif
