// glTF target: writes a Scene as glTF 2.0 (`deco run … -o out.gltf` or `out.glb`) with tinygltf:
// the scene's meshes (genCylinder, Op::Mesh) and polygons with their normals, materials and
// lights, and its instances as nodes sharing one mesh, so a symmetry's copies are not duplicated.
// Polygons and meshes are taken from the DisplayList (render/display_list.h): in kRenderOrder's
// order, handles only with GltfOptions::handles; lines, circles, points, arcs, Béziers and images
// have no surface and are left out.
//
// Conventions:
// - Coordinates are the scene's (glTF's +y is the scene's y; no axis is swapped), float32.
// - Each mesh call is a glTF mesh (positions, normals, uint32 indices, one triangle primitive)
//   under a node whose matrix is the transform current at the call; each run of consecutive
//   polygons with one material is one mesh (each polygon a triangle fan, exact for convex ones,
//   with its Newell normal; polygons without area or with a corner that is not finite are left
//   out), its corners under their transforms. A transform glTF cannot hold as a node matrix (one
//   with shear: not translation × rotation × scale) is applied to the vertices instead.
// - An instance drawn with DrawInstance is a node named after it whose matrix is the caller's
//   transform; the meshes of its definition are made once and every drawing's nodes refer to them.
// - Materials (render/lighting.h faceMaterial of the front face): pbrMetallicRoughness with
//   baseColorFactor the diffuse colour, metallic 0, roughness √(2 / (shininess + 2)), the
//   emission as emissiveFactor, BLEND when the diffuse alpha is below 1, doubleSided when a back
//   material is set; the OpenGL values (ambient, specular, shininess) are kept in `extras`.
// - Lights (render/lighting.h sceneLights) are KHR_lights_punctual lights on nodes of their own:
//   directional (the node's -z is the way it shines) or point (at the node's origin), coloured by
//   their diffuse colour, intensity 1; ambient and attenuation are kept in `extras`.
// - .gltf is JSON with its buffer embedded (a data URI); .glb the binary container. The same
//   Scene gives the same bytes.
#pragma once

#include <string>

#include "render/scene.h"

namespace deco {

struct GltfOptions {
  bool binary = false;   // .glb
  bool handles = false;  // draw handles (render/display_list.h) too
};

// Throws CommandStreamError for a malformed scene.
std::string renderGltf(const Scene& scene, const GltfOptions& options = {});

}  // namespace deco
