// OBJ target: writes the polygons and meshes of a Scene as one Wavefront OBJ mesh with shared
// vertices (`deco run … -o out.obj`), and its materials as an MTL file beside it. It is the 3D
// counterpart of the SVG target: what modules draw with RenderAPI.Polygon and genCylinder (Op::Mesh),
// under the transform current at the call, becomes faces; lines, circles,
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
// - A mesh's triangles are faces `f i//n j//n k//n` with their vertices' normals (under the
//   transform's inverse transpose, unit length), whatever ObjOptions::normals; a triangle whose
//   corners merge is no face.
// - Materials (render/lighting.h): when the scene sets one and ObjOptions::materialLibrary names
//   the MTL file, the OBJ starts with `mtllib NAME` and each run of faces with the same front
//   material (faceMaterial: faces without a material take their fill colour) with `usemtl
//   materialK`; the MTL has Ka, Kd, Ks, Ke, Ns (shininess), d (the diffuse alpha) and illum 2 per
//   material. OBJ has no back faces and no lights: back materials and lights are left out. A
//   scene without materials gives the OBJ alone, as before.
// - Numbers are the shortest decimals that read back to the same doubles (std::to_chars), so
//   reading the file gives the positions bit for bit; the same Scene gives the same bytes.
#pragma once

#include <string>

#include "render/scene.h"

namespace deco {

struct ObjOptions {
  bool normals = false;
  bool handles = false;         // draw handles (render/display_list.h) too
  std::string materialLibrary{};  // the MTL file's name as the OBJ names it; empty: no materials
};

struct ObjFiles {
  std::string obj;
  std::string mtl;  // empty when there are no materials
};

// Throws CommandStreamError for a malformed scene.
ObjFiles renderObjFiles(const Scene& scene, const ObjOptions& options = {});
std::string renderObj(const Scene& scene, const ObjOptions& options = {});

}  // namespace deco
