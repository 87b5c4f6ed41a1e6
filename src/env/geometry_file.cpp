#include "env/geometry_file.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "engine/constants.h"
#include "env/flatten.h"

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
  if (sub.segments.empty()) out.point(lift(at));  // a lone moveto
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
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.mtl_search_path = "";
  tinyobj::ObjReader reader;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw GeometryFileError(file.string() + ": cannot read: no such file");
  if (!reader.ParseFromFile(file.string(), config)) {
    std::string why = reader.Error();
    while (!why.empty() && why.back() == '\n') why.pop_back();
    throw GeometryFileError(file.string() + ": not a readable OBJ file: " + (why.empty() ? "parse error" : why));
  }
  const auto& v = reader.GetAttrib().vertices;
  CommandList calls;
  Recorder out(calls);
  auto vertex = [&](int index) -> Vector3 {
    size_t i = static_cast<size_t>(index);
    if (index < 0 || 3 * i + 2 >= v.size()) throw GeometryFileError(file.string() + ": a face names a missing vertex");
    Vector3 p{v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    if (!std::isfinite(p.x + p.y + p.z))
      throw GeometryFileError(file.string() + ": vertex " + std::to_string(index + 1) + " is not finite");
    return p;
  };
  for (const auto& shape : reader.GetShapes()) {
    size_t at = 0;
    for (unsigned char n : shape.mesh.num_face_vertices) {
      std::vector<Vector3> face;
      for (size_t k = 0; k < n; ++k) face.push_back(vertex(shape.mesh.indices[at + k].vertex_index));
      at += n;
      out.polygon(face);
    }
    at = 0;
    for (int n : shape.lines.num_line_vertices) {
      for (int k = 1; k < n; ++k)
        out.line(vertex(shape.lines.indices[at + k - 1].vertex_index), vertex(shape.lines.indices[at + k].vertex_index));
      at += static_cast<size_t>(n);
    }
  }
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
