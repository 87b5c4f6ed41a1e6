#include "geometry/obj_mesh.h"

#include <tiny_obj_loader.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>

#include "core/regular_file.h"

namespace deco {
namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& message) {
  throw MeshError(source + ":" + std::to_string(line) + ": " + message);
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// A finite number (OBJ coordinates; "nan" and "inf" are not).
bool isNumber(std::string_view s) {
  double v;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

// The vertex index of an `f` token "i", "i/j", "i//k" or "i/j/k": a nonzero integer.
bool isVertexReference(std::string_view s) {
  std::string_view index = s.substr(0, s.find('/'));
  long v;
  auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), v);
  return ec == std::errc() && end == index.data() + index.size() && v != 0;
}

// What tinyobjloader does not check: the syntax of `v` and `f` statements. Returns the line of
// every `f` statement, in order.
std::vector<int> checkStatements(const std::string& text, const std::string& source) {
  std::vector<int> faceLines;
  int line = 0;
  size_t at = 0;
  while (at <= text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    ++line;
    std::string_view content(text.data() + at, end - at);
    content = content.substr(0, content.find('#'));
    auto t = tokens(content);
    if (!t.empty() && t[0] == "v") {
      if (t.size() < 4 || !isNumber(t[1]) || !isNumber(t[2]) || !isNumber(t[3]))
        fail(source, line, "parse error: a vertex (v) needs three numbers x y z");
    } else if (!t.empty() && t[0] == "f") {
      if (t.size() < 4) fail(source, line, "degenerate face: fewer than three vertices");
      if (t.size() - 1 > 255) fail(source, line, "a face has more than 255 vertices");
      for (size_t i = 1; i < t.size(); ++i) {
        if (!isVertexReference(t[i]))
          fail(source, line, "parse error: \"" + std::string(t[i]) + "\" is not a vertex reference (1-based, or negative)");
      }
      faceLines.push_back(line);
    }
    at = end + 1;
  }
  return faceLines;
}

}  // namespace

ObjMesh parseObj(const std::string& text, const std::string& source) {
  std::vector<int> faceLines = checkStatements(text, source);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in(text);
  bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, /*triangulate=*/false);
  if (!ok || !err.empty()) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '.')) err.pop_back();
    throw MeshError(source + ": parse error: " + err);
  }

  ObjMesh mesh;
  mesh.source = source;
  mesh.positions.reserve(attrib.vertices.size() / 3);
  for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
    mesh.positions.push_back({attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]});

  for (const tinyobj::shape_t& shape : shapes) {
    const tinyobj::mesh_t& m = shape.mesh;
    size_t offset = 0;
    for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
      ObjFace face;
      face.line = mesh.faces.size() < faceLines.size() ? faceLines[mesh.faces.size()] : 0;
      face.smoothingGroup = f < m.smoothing_group_ids.size() ? m.smoothing_group_ids[f] : 0;
      for (size_t k = 0; k < m.num_face_vertices[f]; ++k) {
        int index = m.indices[offset + k].vertex_index;
        if (index < 0 || static_cast<size_t>(index) >= mesh.positions.size())
          fail(source, face.line, "the face names a vertex that does not exist (the file has " +
                                      std::to_string(mesh.positions.size()) + " vertices)");
        face.vertices.push_back(static_cast<uint32_t>(index));
      }
      offset += m.num_face_vertices[f];
      mesh.faces.push_back(std::move(face));
    }
    const tinyobj::lines_t& l = shape.lines;
    offset = 0;
    for (int n : l.num_line_vertices) {
      std::vector<uint32_t> polyline;
      for (int k = 0; k < n; ++k) {
        int index = l.indices[offset + static_cast<size_t>(k)].vertex_index;
        if (index < 0 || static_cast<size_t>(index) >= mesh.positions.size())
          throw MeshError(source + ": a line element names a vertex that does not exist (the file has " +
                          std::to_string(mesh.positions.size()) + " vertices)");
        polyline.push_back(static_cast<uint32_t>(index));
      }
      offset += static_cast<size_t>(n);
      mesh.polylines.push_back(std::move(polyline));
    }
  }
  if (mesh.faces.size() != faceLines.size())
    throw MeshError(source + ": read " + std::to_string(mesh.faces.size()) + " faces of the " +
                    std::to_string(faceLines.size()) + " in the file");
  return mesh;
}

ObjMesh readObj(const std::filesystem::path& path) {
  return parseObj(readRegularFile<MeshError>(path, kObjFile), path.string());
}

}  // namespace deco
