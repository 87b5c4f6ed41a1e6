#include "env/geometry_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "env/flatten.h"
#include "geometry/obj_mesh.h"

namespace deco {

namespace {

Vector3 lift(Vector2 p) { return {p.x, p.y, 0}; }

// The frame under which Arc(1, -sweep in degrees) traces `arc` (see the header): it maps the
// arc's local start (the origin) to the ellipse at startAngle, and its local centre (1, 0) to
// the ellipse's centre.
Frame arcFrame(const SvgArc& arc) {
  double a = arc.startAngle - std::numbers::pi, c = std::cos(a), s = std::sin(a);
  Frame f;
  f.right = lift(arc.axisU * c + arc.axisV * s);
  f.heading = lift(arc.axisV * c - arc.axisU * s);
  f.position = lift(arc.pointAt(arc.startAngle));
  return f;
}

double arcDegrees(const SvgArc& arc) { return -arc.sweep * 180 / std::numbers::pi; }

void polygonOf(const SvgSubpath& sub, double tolerance, Recorder& out) {
  std::vector<Vector3> ring{lift(sub.start)};
  Vector2 at = sub.start;
  auto append = [&](const std::vector<Vector2>& points) {
    for (size_t i = 1; i < points.size(); ++i) ring.push_back(lift(points[i]));
  };
  for (const auto& seg : sub.segments) {
    switch (seg.type) {
      case SvgSegment::Type::Line: ring.push_back(lift(seg.points[0])); break;
      case SvgSegment::Type::Cubic:
        append(flattenBezier(lift(at), lift(seg.points[0]), lift(seg.points[1]), lift(seg.points[2]), 0, 1,
                             tolerance));
        break;
      case SvgSegment::Type::Arc: append(flattenArc(1, arcDegrees(seg.arc), tolerance, arcFrame(seg.arc))); break;
    }
    at = seg.end();
  }
  if (ring.size() > 1 && ring.back().xy() == ring.front().xy()) ring.pop_back();
  out.polygon(ring);
}

void openPathOf(const SvgSubpath& sub, Recorder& out) {
  Vector2 at = sub.start;
  for (const auto& seg : sub.segments) {
    switch (seg.type) {
      case SvgSegment::Type::Line: out.line(lift(at), lift(seg.points[0])); break;
      case SvgSegment::Type::Cubic:
        out.bezier(lift(at), lift(seg.points[0]), lift(seg.points[1]), lift(seg.points[2]), 0, 1);
        break;
      case SvgSegment::Type::Arc:
        out.pushMatrix();
        out.multMatrix(arcFrame(seg.arc));
        out.arc(1, arcDegrees(seg.arc));
        out.popMatrix();
        break;
    }
    at = seg.end();
  }
}

Color colorOf(const SvgPaint& p) { return {p.r, p.g, p.b, p.a}; }

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

CommandList objGeometryCalls(const std::filesystem::path& file) {
  ObjMesh mesh;
  try {
    mesh = readObj(file);
  } catch (const MeshError& e) {
    throw GeometryFileError(e.what());
  }
  CommandList calls;
  Recorder out(calls);
  std::vector<Vector3> face;
  for (const ObjFace& f : mesh.faces) {
    face.clear();
    for (uint32_t v : f.vertices) face.push_back(mesh.positions[v]);
    out.polygon(face);
  }
  for (const auto& polyline : mesh.polylines)
    for (size_t k = 1; k < polyline.size(); ++k) out.line(mesh.positions[polyline[k - 1]], mesh.positions[polyline[k]]);
  return calls;
}

}  // namespace

double svgPolygonTolerance(const SvgDocument& doc) {
  double extent = 1;
  if (doc.viewBox && std::max(doc.viewBox->width, doc.viewBox->height) > 0)
    extent = std::max(doc.viewBox->width, doc.viewBox->height);
  else if (doc.width && doc.height && std::max(*doc.width, *doc.height) > 0)
    extent = std::max(*doc.width, *doc.height);
  return 1e-4 * extent;
}

CommandList svgGeometryCalls(const SvgDocument& doc) {
  CommandList calls;
  Recorder out(calls);
  double tolerance = svgPolygonTolerance(doc);
  int id = 0;
  for (const auto& shape : doc.shapes) {
    out.setParameter(k::GeometryID, ++id);
    out.color(ColorKind::Stroke, colorOf(shape.stroke));
    out.color(ColorKind::Fill, colorOf(shape.fill));
    if (shape.isCircle) out.circle(lift(shape.center), shape.radius);
    for (const auto& sub : shape.subpaths) {
      if (sub.closed)
        polygonOf(sub, tolerance, out);
      else
        openPathOf(sub, out);
    }
  }
  return calls;
}

CommandList svgTextGeometry(std::string_view text, const std::string& name) {
  try {
    return svgGeometryCalls(importSvgText(text, name));
  } catch (const SvgError& e) {
    throw GeometryFileError(e.what());
  }
}

CommandList loadGeometryFile(const std::filesystem::path& file) {
  std::string ext = lowerExtension(file);
  if (ext == ".svg") {
    try {
      return svgGeometryCalls(importSvg(file));
    } catch (const SvgError& e) {
      throw GeometryFileError(e.what());
    }
  }
  if (ext == ".obj") return objGeometryCalls(file);
  throw GeometryFileError(file.string() + ": cannot load geometry from a " + (ext.empty() ? "file without extension" : ext + " file") +
                          " (use .svg or .obj)");
}

}  // namespace deco
