// Projected targets: a 3D scene (render/scene3d.h) as a 2D drawing for SVG and PDF, seen by the
// camera (render/camera.h) and flat-shaded by the scene's lights (render/shading.h, once per
// triangle at its centroid with the mean of its corners' normals; the side seen, by its
// winding, chooses the front or back material). It is drawn by
// the painter's algorithm: triangles and segments sorted far to near by the depth of their
// centroid (the mean of their corners' depths; equal depths keep the scene's order), each
// triangle filled and outlined (kSeamWidth px) in its colour so that neighbours meet without a
// hairline seam, each segment stroked 1 px in its colour. The 2D targets then write it
// (render/svg_target.h, render/cairo_target.h) at the camera's output size.
//
// Limits, by the nature of a painter's drawing: faces that intersect, or that overlap in a cycle,
// cannot be ordered and are drawn whole one over the other (the shaded PNG, depth-tested per
// pixel, has no such limit); a triangle or segment with a corner behind the eye or nearer than the
// camera's near plane is left out rather than clipped; shading is flat (one colour a triangle).
#pragma once

#include <string>

#include "render/camera.h"
#include "render/scene.h"
#include "render/scene3d.h"

namespace deco {

constexpr double kSeamWidth = 1;  // px

// The 2D scene (pixel coordinates, y down, sceneBBox the whole output) drawn as described.
Scene projectScene(const Scene3D& scene, const Camera& camera);

// Throw as renderSvg / renderPdf do.
std::string renderProjectedSvg(const Scene3D& scene, const Camera& camera, const OutputOptions& options);
std::string renderProjectedPdf(const Scene3D& scene, const Camera& camera, const OutputOptions& options);

}  // namespace deco
