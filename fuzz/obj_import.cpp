// Fuzz target: OBJ text → parseObj (tinyobjloader, checked) → buildVvMesh, MeshLoader's
// vertex-vertex structure. MeshError is the documented refusal; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "geometry/obj_mesh.h"
#include "geometry/vv_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    deco::ObjMesh mesh = deco::parseObj(std::string(reinterpret_cast<const char*>(data), size), "fuzz.obj");
    deco::buildVvMesh(mesh);
  } catch (const deco::MeshError&) {
  }
  return 0;
}
