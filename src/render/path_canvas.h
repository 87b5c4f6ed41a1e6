// PathCanvas: the RenderAPI half that every 2D output target shares. It tracks the transform and
// style (a RenderState) and turns each primitive, under toOutput × current transform, into a
// path in output coordinates (or an exact circle) that it hands to a subclass: the SVG and Cairo
// targets draw it, the bounds pass measures it.
//
// Conventions (paper Appendix D):
// - Primitives are in local coordinates; output coordinates are the x and y of
//   toOutput × ctm × p (an orthographic projection along z).
// - line(a, b) runs from a to b; point(p) is a zero-length stroke, which round caps draw as a
//   dot of diameter lineWidth in the stroke colour.
// - arc(radius, angle) starts at the origin, has its centre at (radius, 0), and is the path of
//   the origin turned by -angle about that centre: for radius 1 and angle 90 it leaves the
//   origin along +y (the frame's heading) and ends at (1, 1). Positive angles are thus
//   clockwise about the centre in y-up scene space (counter-clockwise on a y-down screen);
//   radius × angle < 0 leaves along -y. Sweeps beyond ±360° are drawn as ±360°. It becomes
//   cubic Béziers of at most 90° each.
// - bezier(…, mint, maxt) is the part [mint, maxt] (each clamped to [0, 1]) of the cubic,
//   split off by de Casteljau's algorithm; mint > maxt draws the same part backwards.
// - circle(c, r) is the circle of radius |r| around c in the local xy plane. Under a
//   transform that is a similarity in the output plane it stays a circle (emitCircle),
//   otherwise it becomes four cubics. A circle of radius 0 draws nothing.
// - Line widths are in output pixels: transforms do not scale them.
// - A primitive with any non-finite output coordinate is skipped.
// - drawInstance replays the instance's definition in place, from the caller's transform (the
//   instance's identity) and the default style (the definition sets its own); the caller's
//   transform and style are untouched afterwards. An instance drawn from inside itself, or one
//   not in the library, draws nothing. beginInstance/endInstance draw their content in place.
// - mesh(m) draws each triangle as a FillStroke polygon, in the mesh's order (the mesh seen from
//   above, unshaded).
// - image(id) hands the image, its pixel space → output map (local x, y; its plane is local
//   z = 0), the style and the blend parameters (setParameter, render/image_blending.h) to
//   emitImage; a map that is not finite draws nothing. An id the library lacks (or any id when
//   no library was given) throws std::out_of_range.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/vector.h"
#include "image/affine2.h"
#include "render/command_list.h"
#include "render/image_blending.h"
#include "render/image_library.h"
#include "render/render_state.h"

namespace deco {

struct PathSegment {
  enum class Type { Move, Line, Cubic, Close };
  Type type;
  // Move, Line: points[0]. Cubic: control points [0], [1], end point [2]. Close: none.
  std::array<Vector2, 3> points{};
};

struct Path {
  std::vector<PathSegment> segments;

  void moveTo(Vector2 p) { segments.push_back({PathSegment::Type::Move, {p}}); }
  void lineTo(Vector2 p) { segments.push_back({PathSegment::Type::Line, {p}}); }
  void cubicTo(Vector2 c1, Vector2 c2, Vector2 p) {
    segments.push_back({PathSegment::Type::Cubic, {c1, c2, p}});
  }
  void close() { segments.push_back({PathSegment::Type::Close}); }
  bool isFinite() const;
};

// Stroke: an open shape, stroked only (line, point, arc, bezier). FillStroke: a closed shape,
// filled with the fill colour and then stroked (circle, polygon).
enum class PathKind { Stroke, FillStroke };

// Whether a target paints the stroke (a visible colour and a positive, finite width) and the
// fill (a FillStroke shape with a visible fill colour).
inline bool strokes(const Style& s) {
  return s.stroke.a > 0 && s.lineWidth > 0 && std::isfinite(s.lineWidth);
}
inline bool fills(const Style& s, PathKind kind) {
  return kind == PathKind::FillStroke && s.fill.a > 0;
}

class PathCanvas : public RenderAPI {
 public:
  // `instances` is the library drawInstance draws from and `images` the one image draws from
  // (both must outlive the canvas); `toOutput` maps scene coordinates to output coordinates.
  PathCanvas(const std::map<std::string, CommandList>& instances, const Frame& toOutput,
             const ImageLibrary* images = nullptr)
      : instances_(&instances), images_(images), toOutput_(toOutput) {}

  void line(Vector3 a, Vector3 b) override;
  void circle(Vector3 center, double radius) override;
  void point(Vector3 p) override;
  void polygon(std::span<const Vector3> points) override;
  void arc(double radius, double degrees) override;
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) override;
  void image(uint32_t id) override;
  void mesh(const MeshView& mesh) override;

  void multMatrix(const Frame& f) override { state_.multMatrix(f); }
  void loadIdentity() override { state_.loadIdentity(); }
  void pushMatrix() override { state_.pushMatrix(); }
  void popMatrix() override { state_.popMatrix(); }
  Frame currentFrame() const override { return state_.ctm(); }

  void color(ColorKind kind, Color c) override {
    state_.color(kind, c);
    ++styleVersion_;
  }
  void lineWidth(double width) override {
    state_.lineWidth(width);
    ++styleVersion_;
  }
  void material(MaterialFace face, const std::optional<Material>& m) override {
    state_.material(face, m);
    ++styleVersion_;
  }
  void setParameter(int key, double value) override { blending_.setParameter(key, value); }

  void beginInstance(const std::string&) override {}
  void endInstance() override {}
  void drawInstance(const std::string& id) override { drawInstanceInPlace(id); }

  // Replays the definition of instance `id` through this canvas as described above, whatever
  // a subclass's drawInstance does instead. Throws CommandStreamError for a malformed one.
  void drawInstanceInPlace(const std::string& id);

 protected:
  // Local coordinates → output coordinates for the primitive being drawn.
  Frame localToOutput() const { return toOutput_ * state_.ctm(); }
  const std::map<std::string, CommandList>& instances() const { return *instances_; }
  // The current style (the one emitPath and the others are given), and a number that changes
  // whenever it may have changed, so that a target can tell cheaply that it has not.
  const Style& currentStyle() const { return state_.style(); }
  uint64_t styleVersion() const { return styleVersion_; }

  // `path` is non-empty, finite and starts with a Move.
  virtual void emitPath(const Path& path, const Style& style, PathKind kind) = 0;
  // The Stroke path Move a, Line b (line and point draw it); a and b are finite. By default it
  // goes to emitPath; a target may draw it more directly.
  virtual void emitLine(Vector2 a, Vector2 b, const Style& style);
  // A FillStroke circle; `radius` > 0.
  virtual void emitCircle(Vector2 center, double radius, const Style& style) = 0;
  // Image `id` (`image`) drawn under `imageToOutput` (finite); the fill colour tints it by
  // blending.color and it composites by blending.pattern.
  virtual void emitImage(uint32_t id, const Image& image, const Affine2& imageToOutput, const Style& style,
                         const ImageBlending& blending) = 0;

 private:
  // The x and y rows of localToOutput(), all a primitive needs: the same values, computed as
  // Frame::operator* computes them (column by column, with applyToVector and applyToPoint), but
  // leaving out the z row.
  struct Projection {
    Vector2 right, heading, up, position;
    // The x and y of Frame::applyToPoint, in its order of operations.
    Vector2 operator()(Vector3 p) const {
      return right * p.x + heading * p.y + up * p.z + position;
    }
  };
  Projection projection() const;

  void emitIfFinite(const Path& path, PathKind kind);
  // The path buffer every primitive is built in, emptied; reused so that drawing allocates
  // only while paths grow longer than any before.
  Path& newPath() {
    path_.segments.clear();
    return path_;
  }

  const std::map<std::string, CommandList>* instances_;
  const ImageLibrary* images_;
  ImageBlending blending_;
  Frame toOutput_;
  RenderState state_;
  std::set<std::string> drawing_;  // instances being replayed, to stop recursion
  Path path_;
  uint64_t styleVersion_ = 0;
};

}  // namespace deco
