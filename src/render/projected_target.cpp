#include "render/projected_target.h"

#include <algorithm>

#include "render/cairo_target.h"
#include "render/normals.h"
#include "render/shading.h"
#include "render/svg_target.h"

namespace deco {
namespace {

// One triangle or segment to draw, at its depth.
struct Piece {
  double depth;
  size_t index;  // into triangles, or segments past triangles.size()
};

// The output options that draw projectScene's pixels as they are.
OutputOptions pixelOptions(const Camera& camera, const OutputOptions& options) {
  OutputOptions pixels;
  pixels.width = camera.width();
  pixels.height = camera.height();
  pixels.background = options.background;
  pixels.yUp = false;
  return pixels;
}

}  // namespace

Scene projectScene(const Scene3D& scene, const Camera& camera) {
  std::vector<Piece> pieces;
  auto inFront = [&](Vector3 p) { return camera.project(p).depth >= camera.nearPlane(); };
  for (size_t i = 0; i < scene.triangles.size(); ++i) {
    const auto& c = scene.triangles[i].corners;
    if (!inFront(c[0]) || !inFront(c[1]) || !inFront(c[2])) continue;
    double depth = (camera.project(c[0]).depth + camera.project(c[1]).depth + camera.project(c[2]).depth) / 3;
    pieces.push_back({depth, i});
  }
  for (size_t i = 0; i < scene.segments.size(); ++i) {
    const Segment3& s = scene.segments[i];
    if (!inFront(s.a) || !inFront(s.b)) continue;
    pieces.push_back({(camera.project(s.a).depth + camera.project(s.b).depth) / 2, scene.triangles.size() + i});
  }
  std::stable_sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.depth > b.depth; });

  std::vector<SceneLight> lights = lightsSeen(scene, camera);
  Scene out;
  out.sceneBBox = SceneBBox{{0, 0, 0}, {static_cast<double>(camera.width()), static_cast<double>(camera.height()), 0}};
  SceneRecorder recorder(out);
  auto pixel = [&](Vector3 p) {
    Vector2 q = camera.project(p).pixel;
    return Vector3{q.x, q.y, 0};
  };
  for (const Piece& piece : pieces) {
    if (piece.index < scene.triangles.size()) {
      const Triangle3& t = scene.triangles[piece.index];
      Vector3 centroid = (t.corners[0] + t.corners[1] + t.corners[2]) / 3;
      bool front = newellNormal(t.corners).dot(camera.eye() - centroid) >= 0;
      Vector3 normal = (t.normals[0] + t.normals[1] + t.normals[2]).normalized();
      const SurfaceMaterials& m = scene.materials[t.materials];
      Color c = shade(front ? m.front : m.back, front ? normal : normal * -1, centroid, camera.eye(), lights);
      recorder.color(ColorKind::Fill, c);
      recorder.color(ColorKind::Stroke, c);
      recorder.lineWidth(kSeamWidth);
      Vector3 corners[3] = {pixel(t.corners[0]), pixel(t.corners[1]), pixel(t.corners[2])};
      recorder.polygon(corners);
    } else {
      const Segment3& s = scene.segments[piece.index - scene.triangles.size()];
      recorder.color(ColorKind::Stroke, s.color);
      recorder.lineWidth(1);
      recorder.line(pixel(s.a), pixel(s.b));
    }
  }
  return out;
}

std::string renderProjectedSvg(const Scene3D& scene, const Camera& camera, const OutputOptions& options) {
  return renderSvg(projectScene(scene, camera), pixelOptions(camera, options));
}

std::string renderProjectedPdf(const Scene3D& scene, const Camera& camera, const OutputOptions& options) {
  return renderPdf(projectScene(scene, camera), pixelOptions(camera, options));
}

}  // namespace deco
