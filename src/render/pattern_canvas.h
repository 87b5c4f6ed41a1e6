// PatternCanvas: the RenderAPI target of a pattern fill (Photoshop's Fill ▸ Scripted Patterns,
// paper Section 9.3; docs/scriptal-api.md "Photoshop pattern-fill mode"). It draws into a layer
// Image of the fill's size: pixels y-down, origin at the top-left, one scene unit per pixel unless
// `sceneToLayer` says otherwise (e.g. a translation by -kpsOrigin when the scene is in document
// coordinates).
// - image(id) places the library's image with LayerCompositor (image/layer_compositor.h):
//   bilinear, mipmapped when scaled down by more than 2×, tinted by the fill colour per
//   kpsColorBlendMode (default Multiply), composited by kpsPatternBlendMode (default Normal)
//   through a scratch row; the image's MipPyramid is built once per id.
// - Vector primitives (line, polygon, circle, Bézier, arc, point) are drawn by Cairo (the same
//   conventions as the PNG target, render/cairo_paths.h) into a scratch surface over the
//   primitive's bounding box, which is then composited source-over (Normal) onto the layer.
// - The selection's coverage (0…1 per layer pixel, optional) scales the alpha of everything
//   composited, so nothing lands outside the selection; drawing starts from the layer's
//   pixels as given (transparent, or an existing layer to blend into).
// - Deterministic: Dissolve draws from Prng(seed) in drawing order.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "image/layer_compositor.h"
#include "image/mip_pyramid.h"
#include "render/path_canvas.h"
#include "render/scene.h"

namespace deco {

class PatternCanvas final : public PathCanvas {
 public:
  // Everything given must outlive the canvas. Throws std::invalid_argument for a coverage of
  // another size than the layer.
  PatternCanvas(Image& layer, const ImageLibrary& images, const std::map<std::string, CommandList>& instances,
                const std::vector<float>* coverage = nullptr, uint32_t seed = 1,
                const Frame& sceneToLayer = Frame::identity());

 protected:
  void emitPath(const Path& path, const Style& style, PathKind kind) override;
  void emitCircle(Vector2 center, double radius, const Style& style) override;
  void emitImage(uint32_t id, const Image& image, const Affine2& imageToLayer, const Style& style,
                 const ImageBlending& blending) override;

 private:
  // Draws with `draw(cr)` into a scratch surface over layer pixels [x0, x1) × [y0, y1)
  // (clipped to the layer), then composites it.
  template <class Draw>
  void drawThroughScratch(double x0, double y0, double x1, double y1, Draw draw);

  LayerCompositor compositor_;
  std::map<uint32_t, MipPyramid> pyramids_;
  std::vector<Rgba> row_;
};

// The scene's frame drawn into `layer` (see PatternCanvas); the scene must have an image
// library if it draws images. Throws CommandStreamError for a malformed scene. A fill that
// render/pattern_bands.h can draw band by band is drawn so (the same pixels, a band of the
// layer's memory at a time); any other by a PatternCanvas in one pass.
void renderPatternFill(const Scene& scene, Image& layer, const std::vector<float>* coverage = nullptr,
                       uint32_t seed = 1);

// A selection mask image as coverage: each pixel's premultiplied luminance (0.2126 r + 0.7152 g
// + 0.0722 b), so opaque white selects fully and black or transparent not at all.
std::vector<float> selectionCoverage(const Image& mask);

}  // namespace deco
