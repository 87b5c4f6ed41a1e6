#include "render/svg_target.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <map>
#include <string_view>
#include <vector>

#include "core/atomic_file.h"
#include "render/path_canvas.h"

namespace deco {
namespace {

constexpr int kPixelDecimals = 3;
constexpr int kUnitlessDecimals = 6;

void appendNumber(std::string& out, double v, int decimals) {
  char buffer[400];  // the longest finite double in fixed notation with 6 decimals fits
  auto result = std::to_chars(buffer, std::end(buffer), v, std::chars_format::fixed, decimals);
  std::string_view s(buffer, static_cast<size_t>(result.ptr - buffer));
  if (s.find('.') != std::string_view::npos) {
    s.remove_suffix(s.size() - 1 - s.find_last_not_of('0'));
    if (s.back() == '.') s.remove_suffix(1);
  }
  out += s == "-0" ? "0" : s;
}

void appendAttribute(std::string& out, std::string_view name, double v, int decimals) {
  out += ' ';
  out += name;
  out += "=\"";
  appendNumber(out, v, decimals);
  out += '"';
}

// Components are clamped to [0, 1], NaN to 0.
void appendColor(std::string& out, const Color& c) {
  constexpr char kHex[] = "0123456789abcdef";
  out += '#';
  for (double v : {c.r, c.g, c.b}) {
    auto byte = static_cast<unsigned>(std::lround((v > 0 ? std::min(v, 1.0) : 0.0) * 255));
    out += kHex[byte >> 4];
    out += kHex[byte & 15];
  }
}

// The instances the frame draws with <use>, numbered from 1 in order of first use.
struct SymbolTable {
  std::vector<std::string> ids;
  std::map<std::string, size_t> numbers;

  size_t numberOf(const std::string& id) {
    auto [it, added] = numbers.try_emplace(id, ids.size() + 1);
    if (added) ids.push_back(id);
    return it->second;
  }
};

// Document: the frame, in output pixels, with module groups and <use> for instances.
// Symbol: an instance's content in its local coordinates; instances inside it drawn in place.
enum class SvgPart { Document, Symbol };

class SvgCanvas final : public PathCanvas {
 public:
  SvgCanvas(const Scene& scene, const Frame& toOutput, SvgPart part, std::string& out,
            SymbolTable& symbols)
      : PathCanvas(scene.instances, toOutput), part_(part), out_(out), symbols_(symbols) {}

  void drawInstance(const std::string& id) override;
  void beginModule(ModuleId id) override;
  void endModule() override;
  // Closes the groups a frame left open.
  void closeGroups() {
    while (openGroups_ > 0) endModule();
  }

 protected:
  void emitPath(const Path& path, const Style& style, PathKind kind) override;
  void emitCircle(Vector2 center, double radius, const Style& style) override;

 private:
  int coordinateDecimals() const {
    return part_ == SvgPart::Document ? kPixelDecimals : kUnitlessDecimals;
  }
  void appendCoordinate(double v) { appendNumber(out_, v, coordinateDecimals()); }
  void appendPaint(const Style& style, PathKind kind);

  SvgPart part_;
  std::string& out_;
  SymbolTable& symbols_;
  std::map<ModuleId, int> moduleRepeats_;
  int openGroups_ = 0;
};

void SvgCanvas::appendPaint(const Style& style, PathKind kind) {
  if (strokes(style)) {
    out_ += " stroke=\"";
    appendColor(out_, style.stroke);
    out_ += '"';
    appendAttribute(out_, "stroke-width", style.lineWidth, kPixelDecimals);
    if (style.stroke.a < 1) appendAttribute(out_, "stroke-opacity", style.stroke.a, kPixelDecimals);
    if (part_ == SvgPart::Symbol) out_ += " vector-effect=\"non-scaling-stroke\"";
  }
  if (!fills(style, kind)) {
    out_ += " fill=\"none\"";
    return;
  }
  out_ += " fill=\"";
  appendColor(out_, style.fill);
  out_ += '"';
  if (style.fill.a < 1) appendAttribute(out_, "fill-opacity", style.fill.a, kPixelDecimals);
}

void SvgCanvas::emitPath(const Path& path, const Style& style, PathKind kind) {
  out_ += "<path d=\"";
  char previous = 0;
  for (const PathSegment& s : path.segments) {
    int count = 0;
    char command = 'Z';
    switch (s.type) {
      case PathSegment::Type::Move: command = 'M', count = 1; break;
      case PathSegment::Type::Line: command = 'L', count = 1; break;
      case PathSegment::Type::Cubic: command = 'C', count = 3; break;
      case PathSegment::Type::Close: break;
    }
    // A repeated L or C may leave out its letter; after M, bare pairs would mean L.
    if (command != previous || command == 'M' || command == 'Z') out_ += command;
    else out_ += ' ';
    previous = command;
    for (int i = 0; i < count; ++i) {
      if (i > 0) out_ += ' ';
      appendCoordinate(s.points[i].x);
      out_ += ' ';
      appendCoordinate(s.points[i].y);
    }
  }
  out_ += '"';
  appendPaint(style, kind);
  out_ += "/>\n";
}

void SvgCanvas::emitCircle(Vector2 center, double radius, const Style& style) {
  out_ += "<circle cx=\"";
  appendCoordinate(center.x);
  out_ += "\" cy=\"";
  appendCoordinate(center.y);
  out_ += "\" r=\"";
  appendCoordinate(radius);
  out_ += '"';
  appendPaint(style, PathKind::FillStroke);
  out_ += "/>\n";
}

void SvgCanvas::drawInstance(const std::string& id) {
  Frame m = localToOutput();
  // A 2D matrix places the symbol exactly when local z contributes nothing to x and y.
  double linear = std::abs(m.right.x) + std::abs(m.right.y) + std::abs(m.heading.x) +
                  std::abs(m.heading.y);
  bool flat = std::abs(m.up.x) + std::abs(m.up.y) <= 1e-12 * linear;
  bool finite = std::isfinite(linear) && std::isfinite(m.position.x) && std::isfinite(m.position.y);
  if (part_ == SvgPart::Symbol || !flat || !finite || instances().count(id) == 0) {
    drawInstanceInPlace(id);
    return;
  }
  out_ += "<use href=\"#instance-";
  out_ += std::to_string(symbols_.numberOf(id));
  out_ += "\" transform=\"matrix(";
  for (double v : {m.right.x, m.right.y, m.heading.x, m.heading.y}) {
    appendNumber(out_, v, kUnitlessDecimals);
    out_ += ' ';
  }
  appendNumber(out_, m.position.x, kPixelDecimals);
  out_ += ' ';
  appendNumber(out_, m.position.y, kPixelDecimals);
  out_ += ")\"/>\n";
}

void SvgCanvas::beginModule(ModuleId id) {
  if (part_ == SvgPart::Symbol) return;
  int repeat = ++moduleRepeats_[id];
  out_ += "<g id=\"module-";
  out_ += std::to_string(id);
  if (repeat > 1) {
    out_ += '-';
    out_ += std::to_string(repeat);
  }
  out_ += "\">\n";
  ++openGroups_;
}

void SvgCanvas::endModule() {
  if (openGroups_ == 0) return;
  out_ += "</g>\n";
  --openGroups_;
}

}  // namespace

std::string renderSvg(const Scene& scene, const OutputOptions& options) {
  View view = View::fit(scene, options);
  SymbolTable symbols;
  std::string body;
  SvgCanvas document(scene, view.toOutput(), SvgPart::Document, body, symbols);
  replay(scene.frame, document);
  document.closeGroups();

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  std::string width = std::to_string(view.width()), height = std::to_string(view.height());
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + width + "\" height=\"" + height +
         "\" viewBox=\"0 0 " + width + " " + height + "\" stroke-linecap=\"round\">\n";
  if (options.background) {
    svg += "<rect width=\"" + width + "\" height=\"" + height + "\" fill=\"";
    appendColor(svg, *options.background);
    svg += '"';
    if (options.background->a < 1)
      appendAttribute(svg, "fill-opacity", options.background->a, kPixelDecimals);
    svg += "/>\n";
  }
  if (!symbols.ids.empty()) {
    svg += "<defs>\n";
    for (size_t i = 0; i < symbols.ids.size(); ++i) {
      svg += "<symbol id=\"instance-" + std::to_string(i + 1) + "\" overflow=\"visible\">\n";
      SvgCanvas symbol(scene, Frame::identity(), SvgPart::Symbol, svg, symbols);
      symbol.drawInstanceInPlace(symbols.ids[i]);
      svg += "</symbol>\n";
    }
    svg += "</defs>\n";
  }
  svg += body;
  svg += "</svg>\n";
  return svg;
}

void writeSvg(const Scene& scene, const OutputOptions& options, const std::filesystem::path& path) {
  writeFileAtomically(path, renderSvg(scene, options));
}

}  // namespace deco
