// ShapeSet: the shapes a user can click into (issue 5, Figure 7 left) — the elements of an SVG
// (or OBJ) file as env/geometry_file.h loads them, each with the calls it draws (from its
// setParameter(kGeometryID, n) to the next) and its closed rings. shapeAt(p) is the shape
// whose rings contain p (even-odd over the element's rings, so a hole is outside); the last
// such element in the file wins (it is drawn on top); nullopt when none does. Coordinates are
// the file's, used as scene units (as deco run --boundary hands a file over).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "core/vector.h"
#include "render/command_list.h"

namespace deco {

class ShapeSet {
 public:
  ShapeSet() = default;
  // Throws GeometryFileError naming the file.
  static ShapeSet load(const std::filesystem::path& file);

  size_t size() const { return shapes_.size(); }
  std::optional<CommandList> shapeAt(Vector2 p) const;

 private:
  struct Shape {
    CommandList calls;
    std::vector<std::vector<Vector2>> rings;
  };
  std::vector<Shape> shapes_;
};

}  // namespace deco
