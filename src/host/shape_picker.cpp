#include "host/shape_picker.h"

#include "core/constants.h"
#include "core/polygon.h"
#include "env/geometry_file.h"
#include "env/geometry_outline.h"

namespace deco {

ShapeSet ShapeSet::load(const std::filesystem::path& file) { return fromCalls(loadGeometryFile(file)); }

ShapeSet ShapeSet::fromCalls(const CommandList& all) {
  // Split the stream at each setParameter(kGeometryID, n): one shape per element.
  ShapeSet set;
  std::span<const double> d = all.data;
  for (size_t at = 0; at < d.size();) {
    size_t n = commandLength(d, at);
    bool starts = static_cast<Op>(static_cast<int>(d[at])) == Op::SetParameter && d[at + 1] == k::GeometryID;
    if (starts) {
      set.shapes_.emplace_back();
    } else if (set.shapes_.empty()) {
      set.shapes_.emplace_back();  // calls before the first id (an OBJ file): one shape
    }
    set.shapes_.back().calls.data.insert(set.shapes_.back().calls.data.end(), d.begin() + at, d.begin() + at + n);
    at += n;
  }
  for (Shape& shape : set.shapes_) {
    double tolerance = measuringTolerance(shape.calls.data);
    for (auto& piece : outlineOf(shape.calls.data, tolerance))
      if (piece.kind == OutlinePiece::Kind::Closed && piece.points.size() >= 3) shape.rings.push_back(std::move(piece.points));
  }
  return set;
}

std::optional<CommandList> ShapeSet::shapeAt(Vector2 p) const {
  for (size_t i = shapes_.size(); i-- > 0;)
    if (evenOddInside(p, shapes_[i].rings)) return shapes_[i].calls;
  return std::nullopt;
}

}  // namespace deco
