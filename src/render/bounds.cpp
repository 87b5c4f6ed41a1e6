#include "render/bounds.h"

#include "core/bezier.h"
#include "render/path_canvas.h"

namespace deco {
namespace {

class BoundsCanvas final : public PathCanvas {
 public:
  BoundsCanvas(const std::map<std::string, CommandList>& instances, const ImageLibrary* images)
      : PathCanvas(instances, Frame::identity(), images) {}
  const Bounds2& bounds() const { return bounds_; }

 protected:
  void emitPath(const Path& path, const Style&, PathKind) override {
    Vector2 current;
    for (const PathSegment& s : path.segments) {
      switch (s.type) {
        case PathSegment::Type::Move:
        case PathSegment::Type::Line:
          current = s.points[0];
          bounds_.add(current);
          break;
        case PathSegment::Type::Cubic: {
          BezierBox box = bezierBounds({current, s.points[0], s.points[1], s.points[2]});
          bounds_.add(box.min);
          bounds_.add(box.max);
          current = s.points[2];
          break;
        }
        case PathSegment::Type::Close: break;  // back to a point already added
      }
    }
  }
  void emitCircle(Vector2 center, double radius, const Style&) override {
    bounds_.add(center - Vector2{radius, radius});
    bounds_.add(center + Vector2{radius, radius});
  }
  void emitImage(uint32_t, const Image& image, const Affine2& m, const Style&, const ImageBlending&) override {
    for (double x : {0, image.width()})
      for (double y : {0, image.height()}) bounds_.add({m.xx * x + m.xy * y + m.x0, m.yx * x + m.yy * y + m.y0});
  }

 private:
  Bounds2 bounds_;
};

}  // namespace

Bounds2 geometryBounds(const Scene& scene) { return geometryBounds(DisplayList(scene), {.handles = true}); }

Bounds2 geometryBounds(const DisplayList& shown, const DisplayOptions& options) {
  BoundsCanvas canvas(shown.scene().instances, shown.scene().images.get());
  shown.draw(canvas, options);
  return canvas.bounds();
}

Bounds2 geometryBounds(const CommandList& calls, const ImageLibrary* images) {
  return geometryBounds(calls.data, calls.strings, calls.meshes, images);
}

Bounds2 geometryBounds(std::span<const double> calls, std::span<const std::string> strings,
                       std::span<const MeshRef> meshes, const ImageLibrary* images) {
  static const std::map<std::string, CommandList> none;
  BoundsCanvas canvas(none, images);
  replay(calls, strings, meshes, canvas);
  return canvas.bounds();
}

}  // namespace deco
