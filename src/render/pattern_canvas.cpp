#include "render/pattern_canvas.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "render/bounds.h"
#include "render/cairo_paths.h"
#include "render/pattern_bands.h"
#include "render/tinted_images.h"

namespace deco {

PatternCanvas::PatternCanvas(Image& layer, const ImageLibrary& images,
                             const std::map<std::string, CommandList>& instances,
                             const std::vector<float>* coverage, uint32_t seed, const Frame& sceneToLayer)
    : PathCanvas(instances, sceneToLayer, &images), compositor_(layer, coverage, seed) {}

template <class Draw>
void PatternCanvas::drawThroughScratch(double x0, double y0, double x1, double y1, Draw draw) {
  int width = compositor_.width(), height = compositor_.height();
  int left = static_cast<int>(std::max(0.0, std::floor(x0))), top = static_cast<int>(std::max(0.0, std::floor(y0)));
  int right = static_cast<int>(std::min<double>(width, std::ceil(x1)));
  int bottom = static_cast<int>(std::min<double>(height, std::ceil(y1)));
  if (!(left < right && top < bottom)) return;  // also when a bound is NaN
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, right - left, bottom - top), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("pattern fill: Cairo failed: ") + cairo_status_to_string(cairo_status(cr.get())));
  setCairoDrawingConventions(cr.get());
  cairo_translate(cr.get(), -left, -top);
  draw(cr.get());
  cairo_surface_flush(surface.get());
  const unsigned char* bytes = cairo_image_surface_get_data(surface.get());
  int stride = cairo_image_surface_get_stride(surface.get());
  row_.resize(static_cast<size_t>(right - left));
  for (int y = top; y < bottom; ++y) {
    const auto* pixels = reinterpret_cast<const uint32_t*>(bytes + static_cast<ptrdiff_t>(y - top) * stride);
    for (int x = 0; x < right - left; ++x) {
      uint32_t p = pixels[x];
      constexpr float k = 1.0f / 255;
      row_[static_cast<size_t>(x)] = {((p >> 16) & 255) * k, ((p >> 8) & 255) * k, (p & 255) * k, (p >> 24) * k};
    }
    compositor_.compositeSpan(left, y, row_, BlendMode::kNormal);
  }
}

void PatternCanvas::emitPath(const Path& path, const Style& style, PathKind kind) {
  Bounds2 hull;  // the control points' hull contains the curves
  for (const PathSegment& s : path.segments) {
    int count = s.type == PathSegment::Type::Cubic ? 3 : s.type == PathSegment::Type::Close ? 0 : 1;
    for (int i = 0; i < count; ++i) hull.add(s.points[static_cast<size_t>(i)]);
  }
  // Miter joins reach 4 half-widths out; antialiasing one more pixel.
  double reach = (strokes(style) ? 2 * style.lineWidth : 0) + 1;
  drawThroughScratch(hull.min.x - reach, hull.min.y - reach, hull.max.x + reach, hull.max.y + reach,
                     [&](cairo_t* cr) { drawCairoPath(cr, path, style, kind); });
}

void PatternCanvas::emitCircle(Vector2 center, double radius, const Style& style) {
  double reach = radius + (strokes(style) ? style.lineWidth / 2 : 0) + 1;
  drawThroughScratch(center.x - reach, center.y - reach, center.x + reach, center.y + reach,
                     [&](cairo_t* cr) { drawCairoCircle(cr, center, radius, style); });
}

void PatternCanvas::emitImage(uint32_t id, const Image& image, const Affine2& imageToLayer, const Style& style,
                              const ImageBlending& blending) {
  MipPyramid& pyramid = pyramids_.try_emplace(id, image).first->second;
  compositor_.placeImage(pyramid, {imageToLayer, tintOf(style, blending), blending.pattern});
}

void renderPatternFill(const Scene& scene, Image& layer, const std::vector<float>* coverage, uint32_t seed) {
  // Band by band where the fill allows it: the same pixels, drawn a cache-sized band of the
  // layer at a time rather than each placement over the whole layer's memory.
  if (std::unique_ptr<PatternBands> bands = PatternBands::record(scene, layer.width(), layer.height(), coverage)) {
    for (int band = 0; band < bands->bandCount(); ++band) bands->drawBand(band, &layer.at(0, band * PatternBands::kBandRows));
    return;
  }
  static const ImageLibrary none;
  PatternCanvas canvas(layer, scene.images ? *scene.images : none, scene.instances, coverage, seed);
  replay(scene.frame, canvas);
}

std::vector<float> selectionCoverage(const Image& mask) {
  std::vector<float> coverage(static_cast<size_t>(mask.width()) * static_cast<size_t>(mask.height()));
  const float* p = mask.data();
  for (float& c : coverage) {
    c = std::clamp(0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2], 0.0f, 1.0f);
    p += 4;
  }
  return coverage;
}

}  // namespace deco
