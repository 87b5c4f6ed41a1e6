// The C++ half of the MeshLoader user object (src/script/js/mesh_loader.js): an OBJ file read
// and built into a VvMesh (src/geometry/vv_mesh.h), handed to JS in one go as JSON text:
//   {"positions": [x0, y0, z0, x1, …], "objIndex": [...],
//    "vertex": [[ring of 0], …], "boundary": [[b0, bk] or [], …], "crease": [[…], …]}
// with vertices numbered as in VvMesh (the OBJ vertices on a face, in file order). Numbers are
// the shortest decimals that read back to the same doubles.
#pragma once

#include <filesystem>
#include <string>

namespace deco {

// Throws MeshError (src/geometry/obj_mesh.h) naming the file and the line or vertex at fault.
std::string meshLoaderJson(const std::filesystem::path& file, double creaseAngleDegrees);

}  // namespace deco
