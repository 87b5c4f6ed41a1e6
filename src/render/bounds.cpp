#include "render/bounds.h"

#include <cmath>

#include "render/path_canvas.h"

namespace deco {
namespace {

Vector2 cubicAt(const std::array<Vector2, 4>& p, double t) {
  double s = 1 - t;
  return p[0] * (s * s * s) + p[1] * (3 * s * s * t) + p[2] * (3 * s * t * t) + p[3] * (t * t * t);
}

// Adds the points of the cubic p where one coordinate has an extremum inside (0, 1): the roots
// of the derivative a t² + b t + c, solved in the cancellation-free form.
void addCubicExtrema(Bounds2& box, const std::array<Vector2, 4>& p) {
  for (double Vector2::*axis : {&Vector2::x, &Vector2::y}) {
    double p0 = p[0].*axis, p1 = p[1].*axis, p2 = p[2].*axis, p3 = p[3].*axis;
    double a = -p0 + 3 * p1 - 3 * p2 + p3, b = 2 * (p0 - 2 * p1 + p2), c = p1 - p0;
    auto addAt = [&](double t) {
      if (t > 0 && t < 1) box.add(cubicAt(p, t));
    };
    if (a == 0) {
      if (b != 0) addAt(-c / b);
      continue;
    }
    double discriminant = b * b - 4 * a * c;
    if (discriminant < 0) continue;
    double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    addAt(q / a);
    if (q != 0) addAt(c / q);
  }
}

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
        case PathSegment::Type::Cubic:
          addCubicExtrema(bounds_, {current, s.points[0], s.points[1], s.points[2]});
          current = s.points[2];
          bounds_.add(current);
          break;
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

Bounds2 geometryBounds(const Scene& scene) {
  BoundsCanvas canvas(scene.instances, scene.images.get());
  replay(scene.frame, canvas);
  return canvas.bounds();
}

Bounds2 geometryBounds(const CommandList& calls, const ImageLibrary* images) {
  static const std::map<std::string, CommandList> none;
  BoundsCanvas canvas(none, images);
  replay(calls, canvas);
  return canvas.bounds();
}

}  // namespace deco
