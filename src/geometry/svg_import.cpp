// SVG import with svg++ over libxml2: svg++ parses the path grammar, transforms, colours,
// lengths and style="…" and turns basic shapes into path events; this file keeps the
// transform and style stacks and builds the shapes. (Debian's svg++ ships XML adapters for
// libxml2, RapidXML, MSXML and Xerces, not pugixml; libxml2 also gives line numbers.)
#include "geometry/svg_import.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <boost/exception/all.hpp>
#include <boost/mpl/insert.hpp>
#include <boost/mpl/set.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <sstream>
#include <svgpp/policy/xml/libxml2.hpp>
#include <svgpp/svgpp.hpp>

#include "core/regular_file.h"
#include "core/similarity.h"

namespace deco {

namespace {

using namespace svgpp;
using std::numbers::pi;

// A 2D affine map as SVG writes it: x' = a x + c y + e, y' = b x + d y + f.
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Vector2 point(Vector2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  Vector2 vector(Vector2 v) const { return {a * v.x + c * v.y, b * v.x + d * v.y}; }
  Affine operator*(const Affine& m) const {
    return {a * m.a + c * m.b, b * m.a + d * m.b, a * m.c + c * m.d,
            b * m.c + d * m.d, a * m.e + c * m.f + e, b * m.e + d * m.f + f};
  }
  // Rotation and uniform scale, perhaps with a reflection: circles stay circles.
  bool isSimilarity() const { return deco::isSimilarity({a, b}, {c, d}); }
  double scale() const { return std::sqrt(std::abs(a * d - b * c)); }
};

// Paint and opacity as inherited down the tree.
struct Style {
  SvgPaint fill{0, 0, 0, 1};  // SVG's initial fill is black, its initial stroke none
  SvgPaint stroke{0, 0, 0, 0};
  bool fillNone = false, strokeNone = true;
  double fillOpacity = 1, strokeOpacity = 1, opacity = 1, strokeWidth = 1;
};

SvgPaint colorOf(int rgb) {
  return {((rgb >> 16) & 255) / 255.0, ((rgb >> 8) & 255) / 255.0, (rgb & 255) / 255.0, 1};
}

bool finite(Vector2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }


// The centre parameterisation of an SVG arc (SVG 1.1 implementation notes F.6.5–F.6.6); false
// when the arc is a straight line (a zero radius).
bool arcToCenter(Vector2 p0, double rx, double ry, double degrees, bool largeArc, bool sweepFlag, Vector2 p1,
                 SvgArc& out) {
  rx = std::abs(rx), ry = std::abs(ry);
  if (rx == 0 || ry == 0) return false;
  double phi = degrees * pi / 180, cs = std::cos(phi), sn = std::sin(phi);
  double dx = (p0.x - p1.x) / 2, dy = (p0.y - p1.y) / 2;
  double x1 = cs * dx + sn * dy, y1 = -sn * dx + cs * dy;
  double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
  if (lambda > 1) rx *= std::sqrt(lambda), ry *= std::sqrt(lambda);
  double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
  double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
  double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
  if (largeArc == sweepFlag) k = -k;
  double cx1 = k * rx * y1 / ry, cy1 = -k * ry * x1 / rx;
  Vector2 center{cs * cx1 - sn * cy1 + (p0.x + p1.x) / 2, sn * cx1 + cs * cy1 + (p0.y + p1.y) / 2};
  double theta1 = std::atan2((y1 - cy1) / ry, (x1 - cx1) / rx);
  double theta2 = std::atan2((-y1 - cy1) / ry, (-x1 - cx1) / rx);
  double sweep = theta2 - theta1;
  if (sweepFlag && sweep < 0) sweep += 2 * pi;
  if (!sweepFlag && sweep > 0) sweep -= 2 * pi;
  out = {center, {rx * cs, rx * sn}, {-ry * sn, ry * cs}, theta1, sweep};
  return true;
}

class Context {
 public:
  explicit Context(SvgDocument& doc) : doc_(doc) {
    matrices_.push_back({});
    styles_.push_back({});
  }

#define DECO_SVG_ELEMENT(tagName, text) \
  void on_enter_element(tag::element::tagName) { enter(text); }
  DECO_SVG_ELEMENT(svg, "svg")
  DECO_SVG_ELEMENT(g, "g")
  DECO_SVG_ELEMENT(path, "path")
  DECO_SVG_ELEMENT(rect, "rect")
  DECO_SVG_ELEMENT(circle, "circle")
  DECO_SVG_ELEMENT(ellipse, "ellipse")
  DECO_SVG_ELEMENT(line, "line")
  DECO_SVG_ELEMENT(polyline, "polyline")
  DECO_SVG_ELEMENT(polygon, "polygon")
#undef DECO_SVG_ELEMENT

  void on_exit_element() {
    finishShape();
    matrices_.pop_back();
    styles_.pop_back();
    elements_.pop_back();
  }

  // Transforms compose in the order written: transform="translate(…) rotate(…)".
  void transform_matrix(const boost::array<double, 6>& m) {
    matrices_.back() = matrices_.back() * Affine{m[0], m[1], m[2], m[3], m[4], m[5]};
  }

  // Path events, absolute coordinates (svg++'s minimal path policy).
  void path_move_to(double x, double y, tag::coordinate::absolute) {
    shape_.subpaths.push_back({{x, y}, {}, false});
    current_ = {x, y};
    pathStart_ = current_;
  }
  void path_line_to(double x, double y, tag::coordinate::absolute) {
    SvgSegment s;
    s.points[0] = {x, y};
    add(s);
  }
  void path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y,
                            tag::coordinate::absolute) {
    SvgSegment s;
    s.type = SvgSegment::Type::Cubic;
    s.points = {Vector2{x1, y1}, Vector2{x2, y2}, Vector2{x, y}};
    add(s);
  }
  void path_quadratic_bezier_to(double x1, double y1, double x, double y, tag::coordinate::absolute) {
    Vector2 q{x1, y1}, end{x, y};
    path_cubic_bezier_to(current_.x + 2.0 / 3 * (q.x - current_.x), current_.y + 2.0 / 3 * (q.y - current_.y),
                         end.x + 2.0 / 3 * (q.x - end.x), end.y + 2.0 / 3 * (q.y - end.y), x, y,
                         tag::coordinate::absolute());
  }
  void path_elliptical_arc_to(double rx, double ry, double rotation, bool largeArc, bool sweep, double x, double y,
                              tag::coordinate::absolute) {
    Vector2 end{x, y};
    if (end == current_) return;  // SVG omits an arc whose ends coincide
    SvgSegment s;
    if (!arcToCenter(current_, rx, ry, rotation, largeArc, sweep, end, s.arc)) return path_line_to(x, y, {});
    s.type = SvgSegment::Type::Arc;
    add(s);
    current_ = end;  // exactly, not the rounded pointAt
  }
  void path_close_subpath() {
    if (shape_.subpaths.empty()) return;
    shape_.subpaths.back().closed = true;
    current_ = pathStart_;
  }
  void path_exit() {}

  // Basic shapes that stay shapes.
  void set_circle(double cx, double cy, double r) {
    circle_ = true;
    shape_.center = {cx, cy};
    shape_.radius = r;
  }

  // Paint.
  void set(tag::attribute::fill, tag::value::none) { styles_.back().fillNone = true; }
  void set(tag::attribute::stroke, tag::value::none) { styles_.back().strokeNone = true; }
  void set(tag::attribute::fill, tag::value::currentColor) { setFill({0, 0, 0, 1}); }
  void set(tag::attribute::stroke, tag::value::currentColor) { setStroke({0, 0, 0, 1}); }
  void set(tag::attribute::fill, int rgb) { setFill(colorOf(rgb)); }
  void set(tag::attribute::stroke, int rgb) { setStroke(colorOf(rgb)); }
  template <class Icc>
  void set(tag::attribute::fill, int rgb, const Icc&) { setFill(colorOf(rgb)); }
  template <class Icc>
  void set(tag::attribute::stroke, int rgb, const Icc&) { setStroke(colorOf(rgb)); }
  void set(tag::attribute::opacity, double v) { styles_.back().opacity *= std::clamp(v, 0.0, 1.0); }
  void set(tag::attribute::fill_opacity, double v) { styles_.back().fillOpacity = std::clamp(v, 0.0, 1.0); }
  void set(tag::attribute::stroke_opacity, double v) { styles_.back().strokeOpacity = std::clamp(v, 0.0, 1.0); }
  void set(tag::attribute::stroke_width, double v) { styles_.back().strokeWidth = v; }
  // Anything else — a paint server (gradient, pattern: counted as none), inherit, the values of
  // attributes read only for their side — is passed over.
  template <class... Ignored>
  void set(Ignored&&...) {}
  template <class Tag>
  void set(Tag, tag::value::inherit) {}
  template <class Iri>
  void set(tag::attribute::fill, tag::iri_fragment, const Iri&) { styles_.back().fillNone = true; }
  template <class Iri>
  void set(tag::attribute::stroke, tag::iri_fragment, const Iri&) { styles_.back().strokeNone = true; }

 private:
  void enter(const char* name) {
    elements_.push_back(name);
    matrices_.push_back(matrices_.back());
    styles_.push_back(styles_.back());
    styles_.back().opacity = styles_[styles_.size() - 2].opacity;
    shape_ = {};
    shape_.element = name;
    circle_ = false;
    current_ = pathStart_ = {};
  }
  void setFill(SvgPaint p) { styles_.back().fill = p, styles_.back().fillNone = false; }
  void setStroke(SvgPaint p) { styles_.back().stroke = p, styles_.back().strokeNone = false; }

  void add(const SvgSegment& s) {
    // No leading moveto, or a segment after Z without one: a new subpath from where the pen is.
    if (shape_.subpaths.empty() || shape_.subpaths.back().closed) shape_.subpaths.push_back({current_, {}, false});
    shape_.subpaths.back().segments.push_back(s);
    current_ = s.end();
  }

  void finishShape() {
    const std::string& name = elements_.back();
    if (name == "svg" || name == "g") return;
    // A lone moveto draws nothing.
    std::erase_if(shape_.subpaths, [](const SvgSubpath& sub) { return sub.segments.empty(); });
    if (!circle_ && shape_.subpaths.empty()) return;  // e.g. a path without d, a rect of width 0
    if (circle_ && !(shape_.radius > 0)) return;      // r = 0 disables rendering
    const Affine& m = matrices_.back();
    const Style& st = styles_.back();
    SvgShape s = std::move(shape_);
    shape_ = {};
    s.fill = st.fillNone ? SvgPaint{} : st.fill;
    s.fill.a *= st.fillOpacity * st.opacity;
    s.stroke = st.strokeNone ? SvgPaint{} : st.stroke;
    s.stroke.a *= st.strokeOpacity * st.opacity;
    s.strokeWidth = st.strokeWidth * m.scale();
    if (circle_ && m.isSimilarity()) {
      s.isCircle = true;
      s.center = m.point(s.center);
      s.radius *= m.scale();
    } else if (circle_) {  // an ellipse in the output: one full arc
      SvgArc arc{m.point(s.center), m.vector({s.radius, 0}), m.vector({0, s.radius}), 0, 2 * pi};
      SvgSegment seg;
      seg.type = SvgSegment::Type::Arc;
      seg.arc = arc;
      s.subpaths = {{arc.pointAt(0), {seg}, true}};
      s.radius = 0;
    } else {
      for (auto& sub : s.subpaths) {
        sub.start = m.point(sub.start);
        for (auto& seg : sub.segments) {
          for (auto& p : seg.points) p = m.point(p);
          seg.arc.center = m.point(seg.arc.center);
          seg.arc.axisU = m.vector(seg.arc.axisU);
          seg.arc.axisV = m.vector(seg.arc.axisV);
        }
      }
    }
    bool ok = finite(s.center) && std::isfinite(s.radius);
    for (const auto& sub : s.subpaths) {
      ok = ok && finite(sub.start);
      for (const auto& seg : sub.segments)
        ok = ok && finite(seg.points[0]) && finite(seg.points[1]) && finite(seg.points[2]) &&
             finite(seg.arc.center) && finite(seg.arc.axisU) && finite(seg.arc.axisV);
    }
    if (!ok)  // svg++ would name the enclosing element here, so this names the shape itself
      throw SvgError("<" + name + ">, shape " + std::to_string(doc_.shapes.size() + 1) +
                     ": a coordinate is not finite after its transform");
    doc_.shapes.push_back(std::move(s));
  }

  SvgDocument& doc_;
  std::vector<Affine> matrices_;
  std::vector<Style> styles_;
  std::vector<std::string> elements_;
  SvgShape shape_;
  bool circle_ = false;
  Vector2 current_, pathStart_;
};

// Unknown attributes and CSS properties (other tools' extensions, text properties) are
// passed over rather than fatal; every other error is raised as svg++ raises it.
struct LenientErrors : policy::error::raise_exception<Context> {
  template <class... A>
  static bool unknown_attribute(A&&...) {
    return true;
  }
  template <class XMLElement, class ElementName>
  static bool unknown_element(Context const&, XMLElement const&, ElementName const&) {
    return true;
  }
};

// Circles keep their own event; the other basic shapes become paths.
struct ShapesPolicy {
  typedef boost::mpl::set5<tag::element::rect, tag::element::line, tag::element::ellipse, tag::element::polyline,
                           tag::element::polygon>
      convert_to_path;
  typedef boost::mpl::set1<tag::element::circle> collect_attributes;
  static const bool convert_only_rounded_rect_to_path = false;
};

typedef boost::mpl::set<tag::element::svg, tag::element::g, tag::element::path, tag::element::rect,
                        tag::element::circle, tag::element::ellipse, tag::element::line, tag::element::polyline,
                        tag::element::polygon>::type Elements;

typedef boost::mpl::insert<traits::shapes_attributes_by_element, tag::attribute::transform>::type A1;
typedef boost::mpl::insert<A1, tag::attribute::fill>::type A2;
typedef boost::mpl::insert<A2, tag::attribute::stroke>::type A3;
typedef boost::mpl::insert<A3, tag::attribute::opacity>::type A4;
typedef boost::mpl::insert<A4, tag::attribute::fill_opacity>::type A5;
typedef boost::mpl::insert<A5, tag::attribute::stroke_opacity>::type A6;
typedef boost::mpl::insert<A6, tag::attribute::stroke_width>::type A7;
typedef boost::mpl::insert<A7, tag::attribute::style>::type A8;
typedef A8 Attributes;

std::string describeNode(const xmlNode* node) {
  if (!node) return "";
  std::string out = std::to_string(xmlGetLineNo(node)) + ": <" + reinterpret_cast<const char*>(node->name) + ">";
  return out;
}

// The root's viewBox, width and height, read from the XML (svg++ hands them to its viewport
// machinery, which applies them; here they are only reported). width and height count when
// they are plain numbers or px.
void readViewport(xmlNode* root, SvgDocument& doc) {
  auto attribute = [&](const char* name) -> std::optional<std::string> {
    xmlChar* v = xmlGetProp(root, reinterpret_cast<const xmlChar*>(name));
    if (!v) return std::nullopt;
    std::string text(reinterpret_cast<const char*>(v));
    xmlFree(v);
    return text;
  };
  if (auto v = attribute("viewBox")) {
    std::string text = *v;
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream in(text);
    SvgViewBox box;
    if (in >> box.x >> box.y >> box.width >> box.height) doc.viewBox = box;
  }
  auto length = [&](const char* name) -> std::optional<double> {
    auto v = attribute(name);
    if (!v) return std::nullopt;
    char* end = nullptr;
    double x = std::strtod(v->c_str(), &end);
    std::string unit(end);
    if (end == v->c_str() || !(unit.empty() || unit == "px") || !std::isfinite(x)) return std::nullopt;
    return x;
  };
  doc.width = length("width");
  doc.height = length("height");
}

struct XmlDocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};

}  // namespace

Vector2 SvgArc::pointAt(double theta) const {
  return center + axisU * std::cos(theta) + axisV * std::sin(theta);
}

Vector2 SvgSegment::end() const {
  switch (type) {
    case Type::Line: return points[0];
    case Type::Cubic: return points[2];
    case Type::Arc: return arc.pointAt(arc.startAngle + arc.sweep);
  }
  return points[0];
}

SvgDocument importSvgText(std::string_view text, const std::string& name) {
  int options = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;
  std::unique_ptr<xmlDoc, XmlDocFree> doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), name.c_str(), nullptr, options));
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    std::string why = e && e->message ? e->message : "not XML";
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    throw SvgError(name + (e && e->line > 0 ? ":" + std::to_string(e->line) : "") + ": not an SVG file: " + why);
  }
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!root || std::strcmp(reinterpret_cast<const char*>(root->name), "svg") != 0)
    throw SvgError(name + ": not an SVG file: the root element is <" +
                   (root ? reinterpret_cast<const char*>(root->name) : "") + ">, not <svg>");
  if (!root->ns || std::strcmp(reinterpret_cast<const char*>(root->ns->href), "http://www.w3.org/2000/svg") != 0)
    throw SvgError(name + ":" + std::to_string(xmlGetLineNo(root)) +
                   ": not an SVG file: <svg> is not in the SVG namespace (xmlns=\"http://www.w3.org/2000/svg\")");
  SvgDocument out;
  readViewport(root, out);
  Context context(out);
  try {
    document_traversal<processed_elements<Elements>, processed_attributes<Attributes>,
                       basic_shapes_policy<ShapesPolicy>, error_policy<LenientErrors>>::load_document(root, context);
  } catch (const boost::exception& e) {
    std::string where;
    if (auto node = boost::get_error_info<boost::error_info<tag::error_info::xml_element, xmlNode*>>(e))
      where = describeNode(*node);
    else if (auto attr = boost::get_error_info<boost::error_info<tag::error_info::xml_attribute, xmlAttr*>>(e))
      where = describeNode((*attr)->parent);
    auto* std = dynamic_cast<const std::exception*>(&e);
    throw SvgError(name + ":" + (where.empty() ? " " : where + ": ") + (std ? std->what() : "invalid SVG"));
  } catch (const std::exception& e) {
    throw SvgError(name + ": " + e.what());
  }
  return out;
}

SvgDocument importSvg(const std::filesystem::path& file) {
  return importSvgText(readRegularFile<SvgError>(file, kSvgFile), file.string());
}

}  // namespace deco
