#include "render/pattern_bands.h"

#include <algorithm>

#include "image/band_pipeline.h"
#include "render/path_canvas.h"
#include "render/pattern_canvas.h"
#include "render/tinted_images.h"

namespace deco {
namespace {

// Dissolve draws from the compositor's generator: as the blend mode at every composited pixel,
// as a tint wherever the tint changes anything.
bool drawsFromTheGenerator(const Placement& p) {
  return p.mode == BlendMode::kDissolve || (p.tint.mode == BlendMode::kDissolve && !p.tint.isIdentity());
}

}  // namespace

// The scene replayed as PatternCanvas replays it, each image placement kept (with the pyramid
// PatternCanvas would build for its image) instead of drawn.
class PatternBands::Recorder final : public PathCanvas {
 public:
  Recorder(const Scene& scene, const ImageLibrary& images, PatternBands& bands)
      : PathCanvas(scene.instances, Frame::identity(), &images), bands_(bands) {}

  bool bandable() const { return bandable_; }

 protected:
  void emitPath(const Path&, const Style&, PathKind) override { bandable_ = false; }
  void emitCircle(Vector2, double, const Style&) override { bandable_ = false; }
  void emitImage(uint32_t id, const Image& image, const Affine2& imageToLayer, const Style& style,
                 const ImageBlending& blending) override {
    Placement placement{imageToLayer, tintOf(style, blending), blending.pattern};
    if (drawsFromTheGenerator(placement)) bandable_ = false;
    if (bandable_) bands_.add(bands_.pyramids_.try_emplace(id, image).first->second, placement);
  }

 private:
  PatternBands& bands_;
  bool bandable_ = true;
};

PatternBands::PatternBands(int width, int height, const std::vector<float>* coverage)
    : width_(width), height_(height), coverage_(coverage), bands_(static_cast<size_t>((height + kBandRows - 1) / kBandRows)) {}

std::unique_ptr<PatternBands> PatternBands::record(const Scene& scene, int width, int height,
                                                   const std::vector<float>* coverage) {
  Image::checkSize(width, height, "pattern fill");
  std::unique_ptr<PatternBands> bands(new PatternBands(width, height, coverage));
  static const ImageLibrary none;
  Recorder recorder(scene, scene.images ? *scene.images : none, *bands);
  replay(scene.frame, recorder);
  if (!recorder.bandable()) return nullptr;
  return bands;
}

void PatternBands::add(MipPyramid& image, const Placement& placement) {
  RowRange rows = rowsPlaced(image, placement, width_, height_);
  if (rows.first >= rows.last) return;  // draws nothing
  auto index = static_cast<uint32_t>(placed_.size());
  placed_.push_back({&image, placement});
  for (int band = rows.first / kBandRows; band <= (rows.last - 1) / kBandRows; ++band)
    bands_[static_cast<size_t>(band)].push_back(index);
}

void PatternBands::drawBand(int band, Rgba* pixels) {
  int top = band * kBandRows;
  LayerCompositor compositor(LayerRows{pixels, width_, height_, top, std::min(kBandRows, height_ - top)}, coverage_);
  for (uint32_t index : bands_[static_cast<size_t>(band)]) compositor.placeImage(*placed_[index].image, placed_[index].placement);
}

std::string encodePatternFillPng(const Scene& scene, int width, int height, const std::vector<float>* coverage,
                                 uint32_t seed) {
  std::unique_ptr<PatternBands> bands = PatternBands::record(scene, width, height, coverage);
  if (!bands) {
    Image layer(width, height);
    renderPatternFill(scene, layer, coverage, seed);
    return layer.encode(ImageFileFormat::kPng);
  }
  // The bands (their placements and pyramids, whose levels record built) are used by the drawing
  // thread alone from here on; this thread only reads the rows the pipeline hands over.
  BandPipeline pipeline(width, height, PatternBands::kBandRows,
                        [&](int top, int, Rgba* pixels) { bands->drawBand(top / PatternBands::kBandRows, pixels); });
  return encodePremultipliedPng(width, height, [&](int y) { return pipeline.row(y); });
}

}  // namespace deco
