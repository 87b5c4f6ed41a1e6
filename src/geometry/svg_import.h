// SVG import: the drawable elements of an SVG file as shapes, for the Geometry object (paper
// Appendix E, Geometry.load and Engine.loadGeometry).
//
// Read: path (every command, absolute and relative, implicit repeats, the S/T shorthands,
// elliptical arcs), rect (also rounded), circle, ellipse, line, polyline, polygon, nested g
// (and nested svg, treated as a group: their viewport is not applied), the transform attribute
// with all its functions, fill / stroke (colours by name, #rgb, #rrggbb, rgb(); none),
// opacity, fill-opacity, stroke-opacity and stroke-width, as attributes or in style="…",
// inherited from the enclosing groups as SVG says (currentColor counts as black: the color
// property is not read; group opacity is multiplied into the shapes' alphas). Ignored: defs and what they hold, use,
// text, image, gradients and patterns (a paint that is not a colour counts as none), markers,
// clipping, and attributes of other namespaces (Inkscape's, Sodipodi's).
//
// Coordinates: SVG user units of the root element, y down as in the file, every transform of
// the element and its groups applied. The root's viewBox and width/height are reported but not
// applied, so a shape drawn in a viewBox "0 0 1920 1080" has coordinates in 0…1920 × 0…1080
// whatever the document's width and height say; the caller maps viewBox to its own scene.
//
// Shapes: a circle element stays a circle when its transform is a similarity; everything else
// is a list of subpaths of line, cubic Bézier (quadratics are raised to cubics, exactly) and
// elliptical arc segments (an arc is kept exact, as the image of a unit-circle arc). An ellipse
// and a circle under a non-similar transform are one closed subpath of a full arc. A subpath is
// closed when its path closed it (Z) or the element is a closed shape (rect, polygon, ellipse).
// A subpath has at least one segment (a lone moveto draws nothing and is left out).
//
// Errors: an unreadable file, one that is not XML, or whose root is not <svg> in the SVG
// namespace throws SvgError naming the file; a malformed attribute names the file, the line and the element.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/vector.h"

namespace deco {

struct SvgError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An arc of the ellipse  center + axisU cos θ + axisV sin θ,  θ from startAngle to
// startAngle + sweep (radians; a negative sweep runs backwards).
struct SvgArc {
  Vector2 center, axisU, axisV;
  double startAngle = 0, sweep = 0;

  Vector2 pointAt(double theta) const;
};

struct SvgSegment {
  enum class Type { Line, Cubic, Arc };
  Type type = Type::Line;
  // Line: points[0] is the end. Cubic: the control points [0], [1] and the end [2].
  std::array<Vector2, 3> points{};
  SvgArc arc;  // Arc

  Vector2 end() const;
};

struct SvgSubpath {
  Vector2 start;
  std::vector<SvgSegment> segments;
  bool closed = false;
};

// A colour with components in 0…1; alpha 0 when the paint is none.
struct SvgPaint {
  double r = 0, g = 0, b = 0, a = 0;
  bool operator==(const SvgPaint&) const = default;
};

struct SvgShape {
  std::string element;  // "path", "rect", "circle", …
  // A circle: isCircle, center, radius; otherwise subpaths.
  bool isCircle = false;
  Vector2 center;
  double radius = 0;
  std::vector<SvgSubpath> subpaths;
  SvgPaint fill, stroke;
  double strokeWidth = 1;  // in user units, scaled by the transform
};

struct SvgViewBox {
  double x = 0, y = 0, width = 0, height = 0;
};

struct SvgDocument {
  std::vector<SvgShape> shapes;  // in document order
  std::optional<SvgViewBox> viewBox;
  // The root's width and height in user units when given as plain numbers or px.
  std::optional<double> width, height;
};

SvgDocument importSvg(const std::filesystem::path& file);
// The same for SVG text; `name` stands for the file in error messages.
SvgDocument importSvgText(std::string_view text, const std::string& name);

}  // namespace deco
