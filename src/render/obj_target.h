// OBJ target: writes the polygons of a Scene as one Wavefront OBJ mesh with shared vertices
// (`deco run … -o out.obj`). It is the 3D counterpart of the SVG target: what modules draw with
// RenderAPI.Polygon, under the transform current at the call, becomes faces; lines, circles,
// points, arcs and Béziers have no surface and are left out, and so are styles. Polygons are taken
// from the DisplayList (render/display_list.h): in kRenderOrder's order, handles only with
// ObjOptions::handles.
//
// Conventions:
// - Vertices are the polygons' corners in scene coordinates (current transform × point), in
//   order of first use. Corners whose coordinates are exactly equal (after turning -0 into 0)
//   are one vertex; no epsilon, so the output does not depend on the order of the faces.
// - Faces are the polygons in the order drawn (instances drawn with DrawInstance included, from
//   the caller's transform), each as `f i j k …` with the polygon's own winding. Corners that
//   repeat the previous one (after merging) are dropped; a polygon left with fewer than three
//   corners is no face, and so is a polygon with a corner that is not finite.
// - With normals on, each face also gets the unit normal of its polygon (Newell's method, right
//   hand on the winding) as a `vn` shared by equal normals, written `f i//n j//n …`; a face
//   without a defined normal (no area) gets none.
// - Numbers are the shortest decimals that read back to the same doubles (std::to_chars), so
//   reading the file gives the positions bit for bit; the same Scene gives the same bytes.
#pragma once

#include <string>

#include "render/scene.h"

namespace deco {

struct ObjOptions {
  bool normals = false;
  bool handles = false;  // draw handles (render/display_list.h) too
};

// Throws CommandStreamError for a malformed scene.
std::string renderObj(const Scene& scene, const ObjOptions& options = {});

}  // namespace deco
