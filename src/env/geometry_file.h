// Geometry files: an SVG or OBJ file as the RenderAPI calls a Geometry records (CommandList
// encoding, render/command_list.h), for Geometry.load and Engine.loadGeometry (paper
// Appendix E) and for a host that hands the scriptal a shape (deco run --boundary).
//
// SVG (geometry/svg_import.h says what is read and in which coordinates: user units, y down):
// each element becomes setParameter(kGeometryID, its 1-based index among the shapes), then
// Color(kStrokeColor, …) and Color(kFillColor, …) with its paint (alpha 0 for none), then
// - a circle: Circle(centre, r);
// - each closed subpath: one Polygon; its curves (Béziers, arcs) are flattened into the
//   polygon within svgPolygonTolerance(document) user units, so the polygon keeps the fill;
// - each open subpath: its segments as Line, Bezier and Arc calls, exactly (an elliptical arc
//   is Arc(1, angle) under a pushMatrix / multMatrix(frame) / popMatrix that maps the unit
//   circle to the ellipse).
// Stroke widths are not carried over: RenderAPI line widths are output pixels.
// OBJ (geometry/obj_mesh.h, with its checks): each face is a Polygon of its 3D vertices and each line element
// ("l") a run of Line calls, in file order; materials are not read.
//
// Errors: GeometryFileError naming the file (and for SVG the line and element); an extension
// other than .svg or .obj (any case) is refused by name.
#pragma once

#include <filesystem>
#include <stdexcept>

#include "geometry/svg_import.h"
#include "render/command_list.h"

namespace deco {

struct GeometryFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

CommandList loadGeometryFile(const std::filesystem::path& file);
// SVG text (a shape the studio's user dropped); `name` stands for the file in errors.
CommandList svgTextGeometry(std::string_view text, const std::string& name);

// The calls of an imported SVG document, as described above.
CommandList svgGeometryCalls(const SvgDocument& doc);
// 1e-4 of the document's extent: its viewBox's larger side, else width/height, else 1.
double svgPolygonTolerance(const SvgDocument& doc);

}  // namespace deco
