// ObjMesh: the polygons of a Wavefront OBJ file as read by tinyobjloader (Debian's
// libtinyobjloader-dev), checked so that bad input is an error naming its line.
//
// Conventions:
// - positions are the file's `v` statements in order; vertex k of the file (1-based in the
//   file, as OBJ counts) is positions[k - 1]. Negative (relative) indices are resolved.
// - faces are the file's `f` statements in order across all groups and objects, each with its
//   vertex indices (0-based), the smoothing group in force (`s N`; `s off` and no `s` at all
//   are group 0) and the line it is on. polylines are the `l` statements in order, as vertex
//   indices (0-based). Texture coordinates, normals, materials and `p` statements are read by
//   tinyobjloader and ignored here.
// - Errors (MeshError): a file that cannot be read; a `v` statement without three numbers, an
//   `f` statement with fewer than three vertices or an index that is zero, not a number or
//   names no vertex — each as "FILE:LINE: message".
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vector.h"

namespace deco {

struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ObjFace {
  std::vector<uint32_t> vertices;  // 0-based indices into ObjMesh::positions, in file order
  uint32_t smoothingGroup = 0;
  int line = 0;                    // 1-based line of the `f` statement
};

struct ObjMesh {
  std::string source;  // the file name, for messages
  std::vector<Vector3> positions;
  std::vector<ObjFace> faces;
  std::vector<std::vector<uint32_t>> polylines;
};

// Reads `path`. Throws MeshError.
ObjMesh readObj(const std::filesystem::path& path);
// Parses OBJ text; `source` names it in messages. Throws MeshError.
ObjMesh parseObj(const std::string& text, const std::string& source);

}  // namespace deco
