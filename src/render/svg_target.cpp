#include "core/base64.h"
#include "render/svg_target.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <map>
#include <memory>
#include <string_view>
#include <vector>

#include "render/path_canvas.h"
#include "render/tinted_images.h"

namespace deco {
namespace {

constexpr int kPixelDecimals = 3;
constexpr int kUnitlessDecimals = 6;

// --- Numbers -------------------------------------------------------------------------------
// The format is std::to_chars's fixed notation with `decimals` digits (exact: it rounds the
// binary value, exact ties to even), trailing zeros and a bare point trimmed, "-0" written "0".
// That is also the reference the fast path below is tested against.

void appendNumberByToChars(std::string& out, double v, int decimals) {
  char buffer[400];  // the longest finite double in fixed notation with 6 decimals fits
  auto result = std::to_chars(buffer, std::end(buffer), v, std::chars_format::fixed, decimals);
  std::string_view s(buffer, static_cast<size_t>(result.ptr - buffer));
  if (s.find('.') != std::string_view::npos) {
    s.remove_suffix(s.size() - 1 - s.find_last_not_of('0'));
    if (s.back() == '.') s.remove_suffix(1);
  }
  out += s == "-0" ? "0" : s;
}

// The fast path works on integers: digits are copied from tables in groups of three.
//
// kGroups: for each group 000 to 999 its three digits at 4 × group (and a fourth byte, so that
// every 4-byte copy stays inside the table).
constexpr auto kGroups = [] {
  std::array<char, 4 * 1000 + 4> t{};
  for (int i = 0; i < 1000; ++i) {
    t[4 * i] = static_cast<char>('0' + i / 100);
    t[4 * i + 1] = static_cast<char>('0' + i / 10 % 10);
    t[4 * i + 2] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

// For each group of three decimals 000 to 999: ".ddd" and the length of that text without
// trailing zeros (2 for ".5" from 500; 0 for 000, which writes no point).
struct Decimals3 {
  char text[4];
  uint8_t trimmed;
};
constexpr auto kDecimals3 = [] {
  std::array<Decimals3, 1000> t{};
  for (int i = 0; i < 1000; ++i) {
    t[i].text[0] = '.';
    t[i].text[1] = static_cast<char>('0' + i / 100);
    t[i].text[2] = static_cast<char>('0' + i / 10 % 10);
    t[i].text[3] = static_cast<char>('0' + i % 10);
    int length = 4;
    while (length > 1 && t[i].text[length - 1] == '0') --length;
    t[i].trimmed = static_cast<uint8_t>(length == 1 ? 0 : length);
  }
  return t;
}();

// The write* functions below write at p, may write up to 4 chars past the end they return,
// and return that end.

// x < 1000 without leading zeros.
inline char* writeLeadingGroup(char* p, uint32_t x) {
  uint32_t length = 1 + (x >= 10) + (x >= 100);
  std::memcpy(p, &kGroups[4 * x + 3 - length], 4);
  return p + length;
}

// x < 1000 as three digits.
inline char* writeFullGroup(char* p, uint32_t x) {
  std::memcpy(p, &kGroups[4 * x], 4);
  return p + 3;
}

// At most 10 digits (14 chars touched).
inline char* writeUnsigned(char* p, uint32_t x) {
  if (x < 1000) return writeLeadingGroup(p, x);
  if (x < 1000000) {
    uint32_t high = x / 1000;
    return writeFullGroup(writeLeadingGroup(p, high), x - high * 1000);
  }
  uint32_t high = x / 1000000, rest = x - high * 1000000, middle = rest / 1000;
  p = high < 1000 ? writeLeadingGroup(p, high)
                  : writeFullGroup(writeLeadingGroup(p, high / 1000), high % 1000);
  return writeFullGroup(writeFullGroup(p, middle), rest - middle * 1000);
}

// The most chars writeFixed touches: sign, 9 integer digits (|v| × 10^Decimals < 1e12), point,
// 6 decimals, and slack.
constexpr size_t kMaxFixedLength = 24;

// Writes v as appendNumberByToChars(v, Decimals) would, or returns nullptr (having written
// nothing that counts) when only std::to_chars can tell. |v| × 10^Decimals is rounded to an
// integer n, printed with its last Decimals digits as the fraction, trailing zeros trimmed.
// The product is rounded to a double first, but below 1e12 every k + 0.5 is a double too, and
// rounding is monotonic: the rounded product lies on the same side of each tie as the exact
// one, or on the tie itself. Only then (and for larger or non-finite values) std::to_chars
// decides, from the exact binary value. A value that rounds to 0 prints "0" whatever its sign,
// as the trimmed "-0" did.
template <int Decimals>
inline char* writeFixed(char* p, double v) {
  static_assert(Decimals == 3 || Decimals == 6);
  constexpr double kScale = Decimals == 3 ? 1e3 : 1e6;
  constexpr uint64_t kUnit = Decimals == 3 ? 1000 : 1000000;
  double scaled = std::abs(v) * kScale;
  if (!(scaled < 1e12)) return nullptr;  // also NaN
  auto n = static_cast<uint64_t>(static_cast<int64_t>(scaled));  // floor, as scaled >= 0
  double fraction = scaled - static_cast<double>(n);                // exact
  if (fraction > 0.5) ++n;
  else if (fraction == 0.5) return nullptr;
  if (n == 0) {
    *p = '0';
    return p + 1;
  }
  if (std::signbit(v)) *p++ = '-';
  uint32_t integer, decimals;
  if (n < 1000 * kUnit) {  // the usual case: 32-bit arithmetic, one group of integer digits
    auto m = static_cast<uint32_t>(n);
    integer = m / static_cast<uint32_t>(kUnit);
    decimals = m - integer * static_cast<uint32_t>(kUnit);
    p = writeLeadingGroup(p, integer);
  } else {
    integer = static_cast<uint32_t>(n / kUnit);  // < 1e9
    decimals = static_cast<uint32_t>(n - integer * kUnit);
    p = writeUnsigned(p, integer);
  }
  if constexpr (Decimals == 3) {
    const Decimals3& d = kDecimals3[decimals];
    std::memcpy(p, d.text, 4);
    return p + d.trimmed;
  } else {
    uint32_t highGroup = decimals / 1000;
    const Decimals3& high = kDecimals3[highGroup];
    const Decimals3& low = kDecimals3[decimals - highGroup * 1000];
    std::memcpy(p, high.text, 4);
    if (low.trimmed == 0) return p + high.trimmed;
    std::memcpy(p + 4, low.text + 1, 3);
    return p + 3 + low.trimmed;
  }
}

void appendNumber(std::string& out, double v, int decimals) {
  char buffer[kMaxFixedLength];
  char* end = nullptr;
  if (decimals == kPixelDecimals) end = writeFixed<kPixelDecimals>(buffer, v);
  else if (decimals == kUnitlessDecimals) end = writeFixed<kUnitlessDecimals>(buffer, v);
  if (end) out.append(buffer, static_cast<size_t>(end - buffer));
  else appendNumberByToChars(out, v, decimals);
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

// --- Output --------------------------------------------------------------------------------

// Writes text to an SvgSink through a raw pointer into a staging buffer, to keep the cost per
// character low:
//   char* p = writer.reserve(n);   // n <= kMaxReserve chars writable at p
//   ... write at p, advancing it, at most n chars ...
//   writer.commit(p);
// A number written with number<D>() counts kMaxFixedLength. The buffer goes to the sink when
// full and at finish(), in pieces of at most kBufferSize chars: a file sink writes each piece
// as it comes, so a large document never lies in memory whole.
class TailWriter {
 public:
  static constexpr size_t kMaxReserve = 1024;

  explicit TailWriter(const SvgSink& sink) : sink_(sink), buffer_(new char[kBufferSize]), at_(buffer_.get()) {}
  TailWriter(const TailWriter&) = delete;
  TailWriter& operator=(const TailWriter&) = delete;

  char* reserve(size_t n) {
    if (static_cast<size_t>(end() - at_) < n) flush();
    return at_;
  }
  void commit(char* p) { at_ = p; }

  // Fixed-size text (a string literal) at p.
  template <size_t N>
  static char* put(char* p, const char (&literal)[N]) {
    std::memcpy(p, literal, N - 1);
    return p + N - 1;
  }
  // v at p, in the reserved room; the rare long number keeps at least kMaxReserve chars of room
  // after it (and flushes, so p moves).
  template <int Decimals>
  char* number(char* p, double v) {
    if (char* end = writeFixed<Decimals>(p, v)) return end;
    return putLong(p, v, Decimals);
  }
  static char* number(char* p, uint64_t n) {
    if (n <= UINT32_MAX) return writeUnsigned(p, static_cast<uint32_t>(n));
    return std::to_chars(p, p + 20, n).ptr;
  }
  // Text of any length.
  void putText(std::string_view text) {
    if (text.size() > kMaxReserve) {
      flush();
      sink_(text);
      return;
    }
    char* p = reserve(text.size());
    std::memcpy(p, text.data(), text.size());
    commit(p + text.size());
  }

  void finish() { flush(); }

 private:
  // A piece for the sink: large enough that a file gets few write calls, small enough to stay
  // in the processor's cache between them.
  static constexpr size_t kBufferSize = 64 * 1024;
  static_assert(kBufferSize >= 400 + kMaxReserve);  // a long number and a reservation after it

  char* end() const { return buffer_.get() + kBufferSize; }
  [[gnu::noinline]] void flush() {
    if (at_ != buffer_.get()) sink_(std::string_view(buffer_.get(), static_cast<size_t>(at_ - buffer_.get())));
    at_ = buffer_.get();
  }
  [[gnu::noinline]] char* putLong(char* p, double v, int decimals) {
    std::string text;
    appendNumberByToChars(text, v, decimals);  // at most 400 chars
    commit(p);
    flush();
    std::memcpy(at_, text.data(), text.size());
    return at_ + text.size();
  }

  const SvgSink& sink_;
  std::unique_ptr<char[]> buffer_;
  char* at_;
};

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

// The images drawn so far: each distinct tinted image once, as the text of its <image> in <defs>
// ("image-N", numbered from 1 in order of first use).
struct ImageTable {
  TintedImages tinted;
  std::vector<std::string> definitions;
};

// How many times each module id has begun a group so far. Ids mostly arrive in increasing order
// (the frame lists modules in creation order), so those are kept in a sorted vector, appended
// to; only ids that arrive out of order, and repeats, need the map.
class ModuleRepeats {
 public:
  // Counts one more group for `id`; returns the count, this one included.
  uint64_t count(ModuleId id) {
    if (ascending_.empty() || id > ascending_.back()) {
      ascending_.push_back(id);
      return 1;
    }
    bool inAscending = std::binary_search(ascending_.begin(), ascending_.end(), id);
    return ++others_[id] + (inAscending ? 1 : 0);
  }

 private:
  std::vector<ModuleId> ascending_;      // ids first seen above every id before them
  std::map<ModuleId, uint64_t> others_;  // their repeats; every sighting of the other ids
};

// Document: the frame, in output pixels, with module groups and <use> for instances.
// Symbol: an instance's content in its local coordinates; instances inside it drawn in place.
enum class SvgPart { Document, Symbol };

class SvgCanvas final : public PathCanvas {
 public:
  SvgCanvas(const Scene& scene, const Frame& toOutput, SvgPart part, TailWriter& out,
            SymbolTable& symbols, ImageTable& images)
      : PathCanvas(scene.instances, toOutput, scene.images.get()), part_(part), out_(out), symbols_(symbols),
        images_(images) {}

  void drawInstance(const std::string& id) override;
  void beginModule(ModuleId id) override;
  void endModule() override;
  // Closes the groups a frame left open.
  void finish() {
    while (openGroups_ > 0) endModule();
  }

 protected:
  void emitPath(const Path& path, const Style& style, PathKind kind) override;
  void emitLine(Vector2 a, Vector2 b, const Style& style) override;
  void emitCircle(Vector2 center, double radius, const Style& style) override;
  void emitImage(uint32_t id, const Image& image, const Affine2& m, const Style& style,
                 const ImageBlending& blending) override;

 private:
  template <int Decimals>
  void putPathData(const Path& path);
  template <int Decimals>
  void putLineData(Vector2 a, Vector2 b);
  template <int Decimals>
  void putCircle(Vector2 center, double radius);
  // Closes the d (or r) attribute's quote, then writes the paint attributes and "/>\n".
  void putPaintAndEnd(const Style& style, PathKind kind);
  void formatPaint(std::string& text, const Style& style, PathKind kind) const;
  struct PaintCache;
  [[gnu::noinline]] void refreshPaint(PaintCache& cache, const Style& style, PathKind kind);

  // The closing text putPaintAndEnd last wrote for each PathKind, reused while the style stays
  // the same (most primitives of a frame share one).
  static constexpr size_t kShortPaint = 64;
  struct PaintCache {
    bool valid = false;
    Style style;
    uint64_t styleVersion = ~uint64_t{0};  // of the current style when `text` was checked
    std::string text;
    std::array<char, kShortPaint> head{};  // its first kShortPaint chars
  };

  SvgPart part_;
  TailWriter& out_;
  SymbolTable& symbols_;
  ImageTable& images_;
  ModuleRepeats moduleRepeats_;
  PaintCache paint_[2];
  int openGroups_ = 0;
};

void SvgCanvas::formatPaint(std::string& text, const Style& style, PathKind kind) const {
  text = '"';
  if (strokes(style)) {
    text += " stroke=\"";
    appendColor(text, style.stroke);
    text += '"';
    appendAttribute(text, "stroke-width", style.lineWidth, kPixelDecimals);
    if (style.stroke.a < 1) appendAttribute(text, "stroke-opacity", style.stroke.a, kPixelDecimals);
    if (part_ == SvgPart::Symbol) text += " vector-effect=\"non-scaling-stroke\"";
  }
  if (!fills(style, kind)) {
    text += " fill=\"none\"";
  } else {
    text += " fill=\"";
    appendColor(text, style.fill);
    text += '"';
    if (style.fill.a < 1) appendAttribute(text, "fill-opacity", style.fill.a, kPixelDecimals);
  }
  text += "/>\n";
}

void SvgCanvas::refreshPaint(PaintCache& cache, const Style& style, PathKind kind) {
  // A style equal to the cached one (a NaN component never is) keeps the text.
  if (!cache.valid || !(cache.style == style)) {
    formatPaint(cache.text, style, kind);
    std::memcpy(cache.head.data(), cache.text.data(), std::min(cache.text.size(), kShortPaint));
    cache.style = style;
    cache.valid = true;
  }
  // Only a version of the current style vouches for the text.
  cache.styleVersion = &style == &currentStyle() ? styleVersion() : ~uint64_t{0};
}

void SvgCanvas::putPaintAndEnd(const Style& style, PathKind kind) {
  PaintCache& cache = paint_[kind == PathKind::Stroke ? 0 : 1];
  // The text is still right when the current style has not changed since.
  if (!cache.valid || &style != &currentStyle() || cache.styleVersion != styleVersion())
    refreshPaint(cache, style, kind);
  size_t length = cache.text.size();
  if (length > kShortPaint) [[unlikely]] {
    out_.putText(cache.text);
    return;
  }
  // The usual short text is copied as a block of fixed size, which needs no call.
  char* p = out_.reserve(kShortPaint);
  std::memcpy(p, cache.head.data(), kShortPaint);
  out_.commit(p + length);
}

template <int Decimals>
void SvgCanvas::putPathData(const Path& path) {
  // Per segment: a letter and up to 3 pairs, each number followed by a space or the quote.
  constexpr size_t kSegmentRoom = 1 + 6 * (kMaxFixedLength + 1);
  char* p = out_.reserve(16);
  p = TailWriter::put(p, "<path d=\"");
  char previous = 0;
  for (const PathSegment& s : path.segments) {
    out_.commit(p);
    p = out_.reserve(kSegmentRoom);
    int count = 0;
    char command = 'Z';
    switch (s.type) {
      case PathSegment::Type::Move: command = 'M', count = 1; break;
      case PathSegment::Type::Line: command = 'L', count = 1; break;
      case PathSegment::Type::Cubic: command = 'C', count = 3; break;
      case PathSegment::Type::Close: break;
    }
    // A repeated L or C may leave out its letter; after M, bare pairs would mean L.
    *p++ = command != previous || command == 'M' || command == 'Z' ? command : ' ';
    previous = command;
    for (int i = 0; i < count; ++i) {
      if (i > 0) *p++ = ' ';
      p = out_.number<Decimals>(p, s.points[i].x);
      *p++ = ' ';
      p = out_.number<Decimals>(p, s.points[i].y);
    }
  }
  out_.commit(p);
}

void SvgCanvas::emitPath(const Path& path, const Style& style, PathKind kind) {
  if (part_ == SvgPart::Document) putPathData<kPixelDecimals>(path);
  else putPathData<kUnitlessDecimals>(path);
  putPaintAndEnd(style, kind);
}

// The d attribute emitPath writes for Move a, Line b.
template <int Decimals>
void SvgCanvas::putLineData(Vector2 a, Vector2 b) {
  char* p = out_.reserve(16 + 4 * (kMaxFixedLength + 1));
  p = TailWriter::put(p, "<path d=\"M");
  p = out_.number<Decimals>(p, a.x);
  *p++ = ' ';
  p = out_.number<Decimals>(p, a.y);
  *p++ = 'L';
  p = out_.number<Decimals>(p, b.x);
  *p++ = ' ';
  p = out_.number<Decimals>(p, b.y);
  out_.commit(p);
}

void SvgCanvas::emitLine(Vector2 a, Vector2 b, const Style& style) {
  if (part_ == SvgPart::Document) putLineData<kPixelDecimals>(a, b);
  else putLineData<kUnitlessDecimals>(a, b);
  putPaintAndEnd(style, PathKind::Stroke);
}

template <int Decimals>
void SvgCanvas::putCircle(Vector2 center, double radius) {
  char* p = out_.reserve(16 + 3 * (kMaxFixedLength + 8));
  p = TailWriter::put(p, "<circle cx=\"");
  p = out_.number<Decimals>(p, center.x);
  p = TailWriter::put(p, "\" cy=\"");
  p = out_.number<Decimals>(p, center.y);
  p = TailWriter::put(p, "\" r=\"");
  p = out_.number<Decimals>(p, radius);
  out_.commit(p);
}

void SvgCanvas::emitCircle(Vector2 center, double radius, const Style& style) {
  if (part_ == SvgPart::Document) putCircle<kPixelDecimals>(center, radius);
  else putCircle<kUnitlessDecimals>(center, radius);
  putPaintAndEnd(style, PathKind::FillStroke);
}

void SvgCanvas::emitImage(uint32_t id, const Image& image, const Affine2& m, const Style& style,
                          const ImageBlending& blending) {
  TintedImages::Entry entry = images_.tinted.get(id, image, tintOf(style, blending));
  if (entry.isNew) {
    std::string text = "<image id=\"image-" + std::to_string(entry.index + 1) + "\" width=\"" +
                       std::to_string(entry.image->width()) + "\" height=\"" + std::to_string(entry.image->height()) +
                       "\" href=\"data:image/png;base64,";
    appendBase64(text, entry.image->encode(ImageFileFormat::kPng));
    text += "\"/>\n";
    images_.definitions.push_back(std::move(text));
  }
  std::string text = "<use href=\"#image-" + std::to_string(entry.index + 1) + "\" transform=\"matrix(";
  for (double v : {m.xx, m.yx, m.xy, m.yy}) {
    appendNumber(text, v, kUnitlessDecimals);
    text += ' ';
  }
  int decimals = part_ == SvgPart::Document ? kPixelDecimals : kUnitlessDecimals;
  appendNumber(text, m.x0, decimals);
  text += ' ';
  appendNumber(text, m.y0, decimals);
  text += ")\"";
  // CSS has the W3C modes; the others (and Dissolve) are drawn as Normal.
  BlendMode mode = blending.pattern;
  bool css = mode != BlendMode::kNormal && mode != BlendMode::kDissolve &&
             static_cast<int>(mode) <= static_cast<int>(BlendMode::kColorBurn);  // Appendix F's order
  if (css) text += " style=\"mix-blend-mode:" + std::string(blendModeName(mode)) + "\"";
  text += "/>\n";
  out_.putText(text);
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
  size_t number = symbols_.numberOf(id);
  char* p = out_.reserve(64 + 7 * kMaxFixedLength);
  p = TailWriter::put(p, "<use href=\"#instance-");
  p = TailWriter::number(p, static_cast<uint64_t>(number));
  p = TailWriter::put(p, "\" transform=\"matrix(");
  for (double v : {m.right.x, m.right.y, m.heading.x, m.heading.y}) {
    p = out_.number<kUnitlessDecimals>(p, v);
    *p++ = ' ';
  }
  p = out_.number<kPixelDecimals>(p, m.position.x);
  *p++ = ' ';
  p = out_.number<kPixelDecimals>(p, m.position.y);
  p = TailWriter::put(p, ")\"/>\n");
  out_.commit(p);
}

void SvgCanvas::beginModule(ModuleId id) {
  if (part_ == SvgPart::Symbol) return;
  uint64_t repeat = moduleRepeats_.count(id);
  char* p = out_.reserve(32 + 2 * kMaxFixedLength);
  p = TailWriter::put(p, "<g id=\"module-");
  p = TailWriter::number(p, id);
  if (repeat > 1) {
    *p++ = '-';
    p = TailWriter::number(p, repeat);
  }
  p = TailWriter::put(p, "\">\n");
  out_.commit(p);
  ++openGroups_;
}

void SvgCanvas::endModule() {
  if (openGroups_ == 0) return;
  out_.commit(TailWriter::put(out_.reserve(8), "</g>\n"));
  --openGroups_;
}

// Roughly 5 bytes of SVG per command stream double for typical frames (a module group with a
// transform and a line: 25 doubles, 120 bytes); reserving saves regrowing a large string.
size_t svgSizeGuess(const Scene& scene) { return scene.frame.data.size() * 5 + 4096; }

}  // namespace

void writeSvg(const Scene& scene, const OutputOptions& options, const SvgSink& sink) {
  DisplayList shown(scene);
  View view = View::fit(shown, options);
  std::string head = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  std::string width = std::to_string(view.width()), height = std::to_string(view.height());
  head += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + width + "\" height=\"" + height +
          "\" viewBox=\"0 0 " + width + " " + height + "\" stroke-linecap=\"round\">\n";
  if (options.background) {
    head += "<rect width=\"" + width + "\" height=\"" + height + "\" fill=\"";
    appendColor(head, *options.background);
    head += '"';
    if (options.background->a < 1)
      appendAttribute(head, "fill-opacity", options.background->a, kPixelDecimals);
    head += "/>\n";
  }
  SymbolTable symbols;
  ImageTable images;
  auto drawFrame = [&](TailWriter& out) {
    SvgCanvas document(scene, view.toOutput(), SvgPart::Document, out, symbols, images);
    shown.draw(document, {.handles = options.handles});
    document.finish();
    out.putText("</svg>\n");
    out.finish();
  };
  // A frame without instances and images has no <defs>: it goes to the sink as it is drawn.
  if (!shown.drawsFromLibraries()) {
    sink(head);
    TailWriter out(sink);
    drawFrame(out);
    return;
  }
  // The symbols and images the frame uses, known only once it is drawn, go before it.
  std::string frame;
  frame.reserve(svgSizeGuess(scene));
  SvgSink toFrame = [&frame](std::string_view text) { frame += text; };
  TailWriter frameOut(toFrame);
  drawFrame(frameOut);
  sink(head);
  if (!symbols.ids.empty() || !images.definitions.empty()) {
    TailWriter defs(sink);
    defs.putText("<defs>\n");
    for (size_t i = 0; i < symbols.ids.size(); ++i) {
      defs.putText("<symbol id=\"instance-" + std::to_string(i + 1) + "\" overflow=\"visible\">\n");
      SvgCanvas symbol(scene, Frame::identity(), SvgPart::Symbol, defs, symbols, images);
      symbol.drawInstanceInPlace(symbols.ids[i]);
      symbol.finish();
      defs.putText("</symbol>\n");
    }
    for (const std::string& definition : images.definitions) defs.putText(definition);
    defs.putText("</defs>\n");
    defs.finish();
  }
  sink(frame);
}

std::string renderSvg(const Scene& scene, const OutputOptions& options) {
  std::string svg;
  svg.reserve(svgSizeGuess(scene));
  writeSvg(scene, options, [&svg](std::string_view text) { svg += text; });
  return svg;
}

std::string formatSvgNumber(double v, int decimals) {
  std::string text;
  appendNumber(text, v, decimals);
  return text;
}

}  // namespace deco
