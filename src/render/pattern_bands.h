// PatternBands: a pattern fill (render/pattern_canvas.h) drawn band by band — kBandRows rows of
// the layer at a time, into a buffer of a band's size — instead of into a whole layer at once. The
// scene's image placements are recorded once, each with the layer rows it reaches
// (image/layer_compositor.h rowsPlaced), and a band is drawn by placing, in drawing order, those
// that reach it, each clipped to the band's rows. Every layer pixel meets the same placements in
// the same order, and LayerCompositor draws a row the same in a band as in the whole layer, so the
// pixels are those of renderPatternFill, bit for bit.
// Only a fill made of image placements without Dissolve is drawn so: Dissolve (as the pattern's
// blend mode or its tint) draws from one generator in drawing order, and vector primitives are
// rasterised by Cairo over their whole box, so a scene with either is drawn in one pass.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "image/layer_compositor.h"
#include "image/mip_pyramid.h"
#include "render/scene.h"

namespace deco {

class PatternBands {
 public:
  // Rows a band: a 4096-pixel band is 1 MiB of pixels (a core's cache, near enough), and a
  // placement of the benchmark (up to 181 rows tall) reaches a dozen bands at most.
  static constexpr int kBandRows = 16;

  // The scene's placements for a width × height layer (`coverage` as renderPatternFill takes
  // it, outliving the bands; the scene's images must outlive them too); null if the scene draws
  // a vector primitive or uses Dissolve. Throws as renderPatternFill does for a malformed scene.
  static std::unique_ptr<PatternBands> record(const Scene& scene, int width, int height,
                                              const std::vector<float>* coverage = nullptr);

  int width() const { return width_; }
  int height() const { return height_; }
  int bandCount() const { return static_cast<int>(bands_.size()); }

  // Draws band `band`'s rows (band × kBandRows …, kBandRows of them or what is left of the layer)
  // onto `pixels`, those rows as they are (row-major, width() pixels a row).
  void drawBand(int band, Rgba* pixels);

 private:
  struct Placed {
    MipPyramid* image;
    Placement placement;
  };
  class Recorder;  // the scene's replay

  PatternBands(int width, int height, const std::vector<float>* coverage);
  // Keeps a placement (in drawing order) in the bands of the rows it reaches.
  void add(MipPyramid& image, const Placement& placement);

  int width_, height_;
  const std::vector<float>* coverage_;
  std::map<uint32_t, MipPyramid> pyramids_;  // by image id
  std::vector<Placed> placed_;                // in drawing order
  std::vector<std::vector<uint32_t>> bands_;  // by band: indices into placed_, ascending
};

// The PNG (Image::encode's bytes) of the scene's fill drawn onto transparency with
// renderPatternFill's arguments. A fill PatternBands draws is drawn band by band on a second
// thread while this one encodes the bands drawn before (image/band_pipeline.h): the two share two
// cores, and the fill takes a few bands of memory instead of a whole layer. Any other is drawn
// into a whole layer first. The same bytes either way. Throws as renderPatternFill and
// Image::encode do.
std::string encodePatternFillPng(const Scene& scene, int width, int height, const std::vector<float>* coverage = nullptr,
                                 uint32_t seed = 1);

}  // namespace deco
