#include "models/flame_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "models/model_random.h"

namespace deco {
namespace {

constexpr double kDegrees = std::numbers::pi / 180;

enum class FlameType { OneAlongPath = 1, AlongPath, OneDirection, PathDirected, VariousAngles, Candle };
enum class FlameStyle { Normal = 1, Violent, Flat };
enum class FlameShape { Parallel = 1, ToCentre, Spread, Oval, Pointing };

// The panel's values (FlameModel::run's parameter list), sizes in scene units.
struct Settings {
  FlameType type;
  double length, width, angle, interval;
  bool randHeight, adjustInterval;
  bool customColor;
  Color color;
  int quality;
  double turbulent, jag, opacity;
  int lines;
  double alignment;
  FlameStyle style;
  FlameShape shape;
  int seed;
  double arrange;
};

Settings read(const ModelParameters& p, double scale) {
  Settings s;
  s.type = static_cast<FlameType>(integerParameter(p, "mFlameType", 1, 1, kFlameTypeCount));
  s.length = numberParameter(p, spelling(p, {"length", "height"}), 200, 10, 1000) * scale;
  s.randHeight = flagParameter(p, "randHeight", false);
  s.width = numberParameter(p, "width", 60, 5, 1000) * scale;
  s.angle = numberParameter(p, "angle", 0, 0, 360);
  s.interval = numberParameter(p, "interval", 80, 10, 200);
  s.adjustInterval = flagParameter(p, "adjustInterval", true);
  s.customColor = flagParameter(p, "customFlameColor", false);
  s.color = colorParameter(p, spelling(p, {"flameColor", "color"}), {1, 0.5, 0.1, 1});
  s.quality = integerParameter(p, "quality", 3, 1, 5);
  s.turbulent = numberParameter(p, "turbulent", 30, 0, 100) / 100;
  s.jag = numberParameter(p, "jag", 20, 0, 100) / 100;
  s.opacity = numberParameter(p, "opacity", 100, 0, 100) / 100;
  s.lines = integerParameter(p, "lines", 12, 2, 30);
  s.alignment = numberParameter(p, "alignment", 50, 0, 100) / 100;
  s.style = static_cast<FlameStyle>(integerParameter(p, "style", 1, 1, 3));
  s.shape = static_cast<FlameShape>(integerParameter(p, "shape", 2, 1, 5));
  s.seed = integerParameter(p, "randShape", 0, 0, 1000000);
  s.arrange = numberParameter(p, "arrange", 50, 0, 100) / 100;
  return s;
}

using Random = ModelRandom;

// The seed of stream `index` of a run: the run's draw of context.random() and randShape.
uint32_t streamSeed(uint32_t run, int shapeSeed, uint32_t index) {
  return run + 0x9e3779b9u * (static_cast<uint32_t>(shapeSeed) + 1) + 0x85ebca6bu * (index + 1);
}

// Up (0°) turned clockwise on screen by `degrees`, in the y-down scene.
Vector2 heading(double degrees) { return {std::sin(degrees * kDegrees), -std::cos(degrees * kDegrees)}; }
// `v` turned a quarter clockwise on screen: the right-hand side of a flame rising along v.
Vector2 across(Vector2 v) { return {-v.y, v.x}; }
Vector2 lerp(Vector2 a, Vector2 b, double t) { return a + (b - a) * t; }
double lerp(double a, double b, double t) { return a + (b - a) * t; }

// A polyline walked by arc length: a selected path, or a flame's base.
class Polyline {
 public:
  explicit Polyline(const std::vector<Vector2>& points) {
    for (Vector2 p : points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      if (!points_.empty() && (p - points_.back()).length() == 0) continue;
      cumulative_.push_back(points_.empty() ? 0 : cumulative_.back() + (p - points_.back()).length());
      points_.push_back(p);
    }
  }
  bool empty() const { return points_.empty(); }
  double length() const { return cumulative_.empty() ? 0 : cumulative_.back(); }
  // Ends where it starts (within half a pixel).
  bool closed() const { return points_.size() > 2 && (points_.front() - points_.back()).length() <= 0.5; }

  // The point `d` along; a closed polyline wraps round, an open one stops at its ends.
  Vector2 at(double d) const {
    if (points_.size() == 1) return points_[0];
    size_t i = segment(d);
    double t = (wrap(d) - cumulative_[i]) / (cumulative_[i + 1] - cumulative_[i]);
    return lerp(points_[i], points_[i + 1], std::clamp(t, 0.0, 1.0));
  }
  Vector2 direction(double d) const {
    if (points_.size() == 1) return {1, 0};
    size_t i = segment(d);
    return (points_[i + 1] - points_[i]).normalized();
  }
  // +1 when the left of the direction on screen, (t.y, -t.x), points outwards (closed) or
  // upwards on average (open); else -1.
  double normalSide() const {
    double area = 0, rise = 0;  // twice the signed area (> 0: clockwise on screen); -Σ n.y · length
    for (size_t i = 0; i + 1 < points_.size(); ++i) {
      Vector2 a = points_[i], b = points_[i + 1];
      area += a.x * b.y - b.x * a.y;
      rise += b.x - a.x;
    }
    return (closed() ? area : rise) >= 0 ? 1 : -1;
  }

 private:
  double wrap(double d) const {
    double total = length();
    if (closed() && total > 0) return d - std::floor(d / total) * total;
    return std::clamp(d, 0.0, total);
  }
  size_t segment(double d) const {
    auto found = std::upper_bound(cumulative_.begin(), cumulative_.end(), wrap(d));
    size_t i = found == cumulative_.begin() ? 0 : static_cast<size_t>(found - cumulative_.begin()) - 1;
    return std::min(i, points_.size() - 2);
  }

  std::vector<Vector2> points_;
  std::vector<double> cumulative_;
};

// One tongue of fire: a teardrop from `base` to `tip`, its midline leaving the base along
// `rise` and bending to the tip, waving across.
struct Tongue {
  Vector2 base, tip, rise;
  double width;                        // at the widest
  double wave;                         // the wave's amplitude, scene units
  std::array<double, 3> frequency{}, phase{};
  bool pinnedTip = false;              // the wave vanishes at the tip (tips that meet)
  std::vector<double> jagLeft, jagRight, jagMid;  // knots in [-1, 1] along the tongue
  double jag = 0;                      // how far the knots move the edges, relative
  bool lick = false;                   // a detached flicker: drawn in the outer layers only
};

// A drawing layer: each tongue's outline narrowed to `width` and running from `start` to `end`
// of its length, in one colour.
struct Layer {
  double width, start, end;
  Color color;
  bool licks;  // the violent style's flickers are drawn in this layer too
};

double knot(const std::vector<double>& knots, double s) {
  if (knots.empty()) return 0;
  double x = std::clamp(s, 0.0, 1.0) * static_cast<double>(knots.size() - 1);
  size_t i = std::min(static_cast<size_t>(x), knots.size() - 2);
  return lerp(knots[i], knots[i + 1], x - static_cast<double>(i));
}

// The teardrop: a rounded bottom, widest at 0.3, a long taper to the point; a lick is pointed
// at both ends.
double profile(double x, bool lick) {
  if (lick) return std::pow(std::sin(std::numbers::pi * x), 1.3) * (1 - 0.4 * x);
  double r = std::min(x / 0.3, 1.0);
  return std::sqrt(r * (2 - r)) * std::min(1.0, std::pow(std::max(1 - x, 0.0) / 0.7, 1.25));
}

Vector2 midline(const Tongue& t, double s) {
  Vector2 axis = t.tip - t.base;
  Vector2 side = across(axis.normalized());
  double envelope = t.pinnedTip ? 6.75 * s * s * (1 - s) : std::pow(s, 1.5);  // calm at the base
  double wave = 0;
  static constexpr std::array<double, 3> kWeights = {1, 0.45, 0.2};
  for (size_t j = 0; j < 3; ++j) wave += kWeights[j] * std::sin(2 * std::numbers::pi * t.frequency[j] * s + t.phase[j]);
  double jagged = t.jag * 0.07 * axis.length() * s * knot(t.jagMid, s);
  double up = std::max(axis.dot(t.rise), 0.3 * axis.length());
  Vector2 control = t.base + t.rise * (0.5 * up);
  Vector2 bent = t.base * ((1 - s) * (1 - s)) + control * (2 * s * (1 - s)) + t.tip * (s * s);
  return bent + side * (t.wave * envelope * wave + jagged);
}

// The outline of `t` in `layer`, `samples` points a side, into `out`.
void outline(const Tongue& t, const Layer& layer, int samples, std::vector<Vector3>& out) {
  out.clear();
  std::vector<Vector3> right;
  for (int k = 0; k <= samples; ++k) {
    double x = static_cast<double>(k) / samples;
    double s = lerp(layer.start, layer.end, x);
    Vector2 c = midline(t, s);
    Vector2 tangent = midline(t, std::min(s + 1e-3, 1.0)) - midline(t, std::max(s - 1e-3, 0.0));
    Vector2 normal = across(tangent.normalized());
    double half = 0.5 * t.width * layer.width * profile(x, t.lick);
    Vector2 l = c + normal * (half * std::max(0.15, 1 + 0.6 * t.jag * knot(t.jagLeft, s)));
    Vector2 r = c - normal * (half * std::max(0.15, 1 + 0.6 * t.jag * knot(t.jagRight, s)));
    out.push_back({l.x, l.y, 0});
    if (k > 0 && k < samples) right.push_back({r.x, r.y, 0});
  }
  out.insert(out.end(), right.rbegin(), right.rend());
}

// A flame before its tongues are grown: its base (tongues start along it), the way it rises
// and its length.
struct FlameBase {
  Polyline foot;
  Vector2 up;
  double length;
};

std::vector<double> knots(Random& random, double jag) {
  std::vector<double> out(static_cast<size_t>(4 + std::lround(jag * 12)));
  for (double& v : out) v = random.around(1);
  return out;
}

// The shape's outline across the flame (c in -1…1 from one side to the other: the tongue's
// length, relative) and how far the tips stay out from the middle (1 parallel, 0 all together).
double envelope(FlameShape shape, double c) {
  switch (shape) {
    case FlameShape::Parallel: return 1 - 0.15 * c * c;
    case FlameShape::ToCentre: return 1 - 0.45 * c * c;
    case FlameShape::Spread: return 0.9 - 0.2 * c * c;
    case FlameShape::Oval: return std::sqrt(std::max(1 - 0.85 * c * c, 0.05));
    case FlameShape::Pointing: return 1;
  }
  return 1;
}
double tipSpread(FlameShape shape) {
  switch (shape) {
    case FlameShape::Parallel: return 1;
    case FlameShape::ToCentre: return 0.3;
    case FlameShape::Spread: return 1.7;
    case FlameShape::Oval: return 0.75;
    case FlameShape::Pointing: return 0;
  }
  return 1;
}

// The tongues (and, in the violent style, the licks above them) of one flame.
std::vector<Tongue> grow(const FlameBase& flame, const Settings& set, Random& random) {
  int n = set.lines;
  double footLength = flame.foot.length();
  double tongueWidth = set.type == FlameType::OneAlongPath ? std::max(set.width, 2.5 * footLength / n)
                                                           : set.width * (0.35 + 1.2 / n);
  double calm = set.style == FlameStyle::Violent ? 1.8 : set.style == FlameStyle::Flat ? 0.5 : 1;
  std::array<double, 3> flamePhase;
  for (double& p : flamePhase) p = random.between(0, 2 * std::numbers::pi);

  struct Start {
    Vector2 foot;
    double c;
  };
  std::vector<Start> starts;
  Vector2 middle{0, 0};
  for (int i = 0; i < n; ++i) {
    double t = std::clamp((i + 0.5 + random.around(set.arrange)) / n, 0.0, 1.0);  // jittered by up to a place
    double c = 2 * t - 1;
    if (set.shape == FlameShape::Spread) t = 0.5 + (t - 0.5) * 0.45;
    starts.push_back({flame.foot.at(t * footLength), c});
    middle = middle + starts.back().foot / n;
  }

  std::vector<Tongue> out;
  for (const Start& start : starts) {
    Tongue t;
    t.rise = flame.up;
    double scatter = (1 - set.alignment) * flame.length / 5 * random.uniform();
    t.base = start.foot + flame.up * scatter;
    double length = flame.length * lerp(envelope(set.shape, start.c), random.between(0.5, 1), set.arrange * 0.7);
    if (set.style == FlameStyle::Violent) length *= random.between(0.75, 1.3);
    if (set.shape == FlameShape::Pointing) {
      length = flame.length * random.between(0.96, 1);
      t.pinnedTip = true;
    }
    // Towards the middle (or away from it), but never leaning a tongue by more than about 22°.
    Vector2 pull = (middle - start.foot) * (1 - tipSpread(set.shape));
    double most = 0.4 * length;
    if (pull.length() > most) pull = pull * (most / pull.length());
    t.tip = start.foot + flame.up * length + pull;
    if (set.style == FlameStyle::Violent) {  // a tongue leans out of line
      Vector2 axis = t.tip - t.base;
      double a = random.around(20) * kDegrees;
      t.tip = t.base + Vector2{axis.x * std::cos(a) - axis.y * std::sin(a), axis.x * std::sin(a) + axis.y * std::cos(a)};
    }
    double reach = (t.tip - t.base).length() / flame.length;
    t.width = tongueWidth * random.between(0.75, 1.15) * (0.6 + 0.4 * std::sqrt(std::min(reach, 1.5)));
    t.wave = (t.tip - t.base).length() * (0.03 + 0.25 * set.turbulent) * calm;
    t.frequency = {random.between(0.6, 0.9), random.between(1.3, 1.9), random.between(2.4, 3.6)};
    for (size_t j = 0; j < 3; ++j) t.phase[j] = flamePhase[j] + random.around(1.2);
    t.jag = set.jag;
    t.jagLeft = knots(random, set.jag);
    t.jagRight = knots(random, set.jag);
    t.jagMid = knots(random, set.jag);
    out.push_back(t);
    if (set.style == FlameStyle::Violent && random.uniform() < 0.55) {
      Vector2 axis = t.tip - t.base;
      Vector2 rise = axis.normalized();
      Tongue lick;
      lick.lick = true;
      lick.base = t.tip + rise * (axis.length() * random.between(0.05, 0.18)) +
                  across(rise) * random.around(0.08 * axis.length());
      lick.tip = lick.base + rise * (axis.length() * random.between(0.15, 0.3));
      lick.rise = rise;
      lick.width = t.width * 0.22;
      lick.wave = lick.width * 0.6;
      lick.frequency = {random.between(0.4, 0.8), 1, 2};
      lick.phase = {random.between(0, 6.3), 0, 0};
      out.push_back(lick);
    }
  }
  return out;
}

Color scaled(Color c, double factor, double alpha) { return {c.r * factor, c.g * factor, c.b * factor, alpha}; }
Color whiter(Color c, double t, double alpha) {
  return {c.r + (1 - c.r) * t, c.g + (1 - c.g) * t, c.b + (1 - c.b) * t, alpha};
}

// A layer's colour: the fire's own, or with customFlameColor the one tinted from flameColor; the
// opacity applied.
Color layerColour(const Settings& set, Color fire, Color tinted) {
  Color out = set.customColor ? tinted : fire;
  out.a *= set.opacity;
  return out;
}

// The colour `t` (0…1) of the way through `stops`, evenly spaced.
Color ramp(const std::array<Color, 4>& stops, double t) {
  double x = std::clamp(t, 0.0, 1.0) * 3;
  size_t i = std::min(static_cast<size_t>(x), size_t{2});
  double f = x - static_cast<double>(i);
  const Color &a = stops[i], &b = stops[i + 1];
  return {lerp(a.r, b.r, f), lerp(a.g, b.g, f), lerp(a.b, b.b, f), lerp(a.a, b.a, f)};
}

// The layers of the flames, bottom first: the glow, then a ramp from the outer red through
// orange and yellow to the core, each layer narrower and shorter (more layers at higher quality:
// a smoother ramp).
std::vector<Layer> flameLayers(const Settings& set) {
  Color c = set.color;
  auto colour = [&](Color fire, Color tinted) { return layerColour(set, fire, tinted); };
  std::vector<Layer> layers;
  if (set.style == FlameStyle::Flat) {
    layers.push_back({1, 0, 1, colour({0.93, 0.3, 0.05, 0.92}, scaled(c, 0.85, 0.92)), false});
    layers.push_back({0.55, 0, 0.72, colour({1, 0.78, 0.2, 0.95}, whiter(c, 0.5, 0.95)), false});
    return layers;
  }
  if (set.quality >= 3) layers.push_back({2.5, 0, 1, colour({0.55, 0.05, 0.02, 0.035}, scaled(c, 0.55, 0.035)), true});
  layers.push_back({1.6, 0, 1, colour({0.72, 0.1, 0.02, set.quality >= 3 ? 0.07 : 0.1}, scaled(c, 0.7, 0.08)), true});
  static constexpr std::array<int, 5> kBands = {3, 4, 5, 7, 9};
  int bands = kBands[static_cast<size_t>(set.quality - 1)];
  const std::array<Color, 4> fire = {{{0.86, 0.2, 0.03, 0.55}, {1, 0.48, 0.06, 0.55}, {1, 0.78, 0.25, 0.6}, {1, 0.96, 0.82, 0.62}}};
  const std::array<Color, 4> tinted = {{scaled(c, 0.85, 0.55), scaled(c, 1, 0.55), whiter(c, 0.45, 0.6), whiter(c, 0.85, 0.62)}};
  double thinner = std::sqrt(4.0 / bands);  // more bands, each more translucent
  for (int k = 0; k < bands; ++k) {
    double t = static_cast<double>(k) / (bands - 1);
    Color fireColour = ramp(fire, t), tintedColour = ramp(tinted, t);
    fireColour.a *= thinner;
    tintedColour.a *= thinner;
    layers.push_back({lerp(1, 0.2, t), 0, lerp(1, 0.42, t), colour(fireColour, tintedColour), k == 0});
  }
  return layers;
}

int samplesOf(int quality) {
  static constexpr std::array<int, 5> kSamples = {8, 12, 18, 26, 36};
  return kSamples[static_cast<size_t>(quality - 1)];
}

// Where the flames of the multiple types stand on `path` (distances along it).
std::vector<double> stations(const Polyline& path, double spacing, bool adjust) {
  double length = path.length();
  std::vector<double> out;
  if (length <= 0) return {0};
  spacing = std::max(spacing, length / kMaxFlamesPerPath);
  if (path.closed()) {
    int count = adjust ? std::max(1, static_cast<int>(std::lround(length / spacing))) : 0;
    double step = adjust ? length / count : spacing;
    for (double d = 0; d < length - 1e-9 && static_cast<int>(out.size()) < kMaxFlamesPerPath; d += step) out.push_back(d);
    return out;
  }
  if (adjust) {
    int gaps = static_cast<int>(std::lround(length / spacing));
    if (gaps == 0) return {length / 2};
    for (int k = 0; k <= gaps && k < kMaxFlamesPerPath; ++k) out.push_back(length * k / gaps);
    return out;
  }
  for (double d = spacing / 2; d <= length && static_cast<int>(out.size()) < kMaxFlamesPerPath; d += spacing)
    out.push_back(d);
  if (out.empty()) out.push_back(length / 2);
  return out;
}

Polyline straightFoot(Vector2 at, Vector2 up, double width) {
  Vector2 side = across(up) * (width / 2);
  return Polyline({at - side, at + side});
}

// The flames of types 1–5 on every path.
// The distance between the flames of types 2–5: the interval, widened evenly over every path
// when their flames would have more than kMaxTongues tongues.
double spacingOf(const std::vector<Polyline>& paths, const Settings& set) {
  double spacing = set.width * set.interval / 100;
  for (int attempt = 0; attempt < 8; ++attempt) {
    double tongues = 0;
    for (const Polyline& path : paths) tongues += static_cast<double>(stations(path, spacing, set.adjustInterval).size()) * set.lines;
    if (tongues <= kMaxTongues) break;
    spacing *= 1.05 * tongues / kMaxTongues;
  }
  return spacing;
}

std::vector<FlameBase> place(const std::vector<Polyline>& paths, const Settings& set, Random& layout) {
  std::vector<FlameBase> out;
  auto length = [&] { return set.randHeight ? set.length * layout.between(0.45, 1) : set.length; };
  double spacing = spacingOf(paths, set);
  for (const Polyline& path : paths) {
    if (static_cast<int>(out.size() + 1) * set.lines > kMaxTongues) break;  // more paths than tongues
    if (set.type == FlameType::OneAlongPath) {
      Polyline foot = path.length() > 0 ? path : straightFoot(path.at(0), {0, -1}, set.width);
      out.push_back({foot, {0, -1}, length()});
      continue;
    }
    double side = path.normalSide();
    for (double d : stations(path, spacing, set.adjustInterval)) {
      if (static_cast<int>(out.size() + 1) * set.lines > kMaxTongues) break;
      Vector2 at = path.at(d);
      Vector2 up{0, -1};
      if (set.type == FlameType::OneDirection) up = heading(set.angle);
      if (set.type == FlameType::VariousAngles) up = heading(set.angle + layout.around(50));
      if (set.type == FlameType::PathDirected) {
        Vector2 t = path.direction(d);
        up = Vector2{t.y, -t.x} * side;
      }
      if (set.type == FlameType::AlongPath && path.length() > 0) {
        std::vector<Vector2> foot;
        double from = path.closed() ? d - set.width / 2 : std::max(d - set.width / 2, 0.0);
        double to = path.closed() ? d + set.width / 2 : std::min(d + set.width / 2, path.length());
        for (int k = 0; k <= 8; ++k) foot.push_back(path.at(lerp(from, to, k / 8.0)));
        Polyline curved(foot);
        out.push_back({curved.length() > 0 ? curved : straightFoot(at, up, set.width), up, length()});
      } else {
        out.push_back({straightFoot(at, up, set.width), up, length()});
      }
    }
  }
  return out;
}

void drawFlames(const std::vector<Polyline>& paths, const Settings& set, int samples, uint32_t run, RenderAPI& api) {
  Random layout(streamSeed(run, set.seed, 0));
  std::vector<FlameBase> flames = place(paths, set, layout);
  std::vector<std::vector<Tongue>> tongues;
  for (size_t k = 0; k < flames.size(); ++k) {
    Random random(streamSeed(run, set.seed, static_cast<uint32_t>(k + 1)));
    tongues.push_back(grow(flames[k], set, random));
  }
  std::vector<Vector3> points;
  for (const Layer& layer : flameLayers(set)) {
    api.color(ColorKind::Fill, layer.color);
    for (const auto& flame : tongues)
      for (const Tongue& t : flame) {
        if (t.lick && !layer.licks) continue;
        outline(t, layer, t.lick ? std::max(samples / 2, 6) : samples, points);
        api.polygon(points);
      }
  }
}

// Candle light: one still teardrop with a halo, a blue foot and a wick, on each path's middle.
void drawCandles(const std::vector<Polyline>& paths, const Settings& set, int samples, uint32_t run, RenderAPI& api) {
  Random random(streamSeed(run, set.seed, 0));
  double length = set.length, width = std::min(set.width, 0.5 * set.length);
  Color c = set.color;
  auto colour = [&](Color fire, Color tinted) { return layerColour(set, fire, tinted); };
  std::vector<Tongue> candles;
  for (const Polyline& path : paths) {
    Tongue t;
    t.base = path.at(path.length() / 2);
    double height = set.randHeight ? length * random.between(0.45, 1) : length;
    t.tip = t.base + Vector2{0, -height};
    t.rise = {0, -1};
    t.width = width;
    t.wave = height * (0.01 + 0.08 * set.turbulent);
    t.frequency = {random.between(0.35, 0.5), 0, 0};
    t.phase = {random.between(0, 2 * std::numbers::pi), 0, 0};
    candles.push_back(t);
  }
  // The halo: rings, each faint, piling up to a warm light round the flame.
  int rings = set.quality >= 3 ? 12 : 6;
  api.color(ColorKind::Fill, colour({1, 0.75, 0.3, 0.045 * 12 / rings}, whiter(c, 0.3, 0.045 * 12 / rings)));
  for (const Tongue& t : candles)
    for (int k = 0; k < rings; ++k) {
      double height = (t.tip - t.base).length();
      api.circle({t.base.x, t.base.y - 0.4 * height, 0}, height * 0.95 * (k + 1) / rings);
    }
  const std::array<Layer, 4> body = {{
      {1, 0, 1, colour({1, 0.55, 0.12, 0.6}, scaled(c, 0.9, 0.6)), false},
      {0.8, 0.04, 0.92, colour({1, 0.8, 0.3, 0.85}, whiter(c, 0.4, 0.85)), false},
      {0.52, 0.08, 0.72, colour({1, 0.93, 0.6, 0.9}, whiter(c, 0.7, 0.9)), false},
      {0.3, 0.12, 0.52, colour({1, 0.99, 0.92, 0.95}, whiter(c, 0.92, 0.95)), false},
  }};
  std::vector<Vector3> points;
  for (size_t i = 0; i < body.size(); ++i) {
    api.color(ColorKind::Fill, body[i].color);
    for (const Tongue& t : candles) {
      outline(t, body[i], samples, points);
      api.polygon(points);
    }
    if (i != 1) continue;
    // The blue foot of the flame, under its bright part.
    api.color(ColorKind::Fill, colour({0.25, 0.4, 1, 0.45}, {0.25, 0.4, 1, 0.45}));
    for (const Tongue& t : candles) {
      double height = (t.tip - t.base).length();
      Tongue foot = t;
      foot.base = t.base + Vector2{0, 0.01 * height};
      foot.tip = t.base + Vector2{0, -0.2 * height};
      foot.wave = 0;
      outline(foot, {0.55, 0, 1, {}, false}, samples / 2, points);
      api.polygon(points);
    }
  }
  api.color(ColorKind::Fill, colour({0.12, 0.07, 0.04, 0.85}, {0.12, 0.07, 0.04, 0.85}));
  for (const Tongue& t : candles) {
    double height = (t.tip - t.base).length();
    Vector2 foot = t.base + Vector2{0, 0.02 * height}, top = t.base + Vector2{0.02 * height, -0.11 * height};
    Vector2 side = across((top - foot).normalized()) * std::max(0.025 * width, 0.5);
    std::vector<Vector3> wick = {{foot.x - side.x, foot.y - side.y, 0}, {top.x - side.x * 0.6, top.y - side.y * 0.6, 0},
                                 {top.x + side.x * 0.6, top.y + side.y * 0.6, 0}, {foot.x + side.x, foot.y + side.y, 0}};
    api.polygon(wick);
  }
}

}  // namespace

void FlameModel::run(const ModelParameters& parameters, const ModelContext& context, RenderAPI& api) {
  Settings set = read(parameters, context.scale);
  if (context.isPreview) set.quality = 1;  // coarser, same layout
  int samples = samplesOf(set.quality);
  uint32_t run = context.random ? static_cast<uint32_t>(context.random() * 4294967296.0) : 0;
  // A path's pieces (a flattened SVG path comes as one polyline a segment) are chained where one
  // starts at the end of the one before, so that a path is one line of fire.
  std::vector<std::vector<Vector2>> chains;
  for (const auto& points : context.paths) {
    if (points.empty()) continue;
    Vector2 first{points.front().x, points.front().y};
    bool continues = !chains.empty() && (chains.back().back() - first).length() <= 0.5 &&
                     !Polyline(chains.back()).closed();
    if (!continues) chains.emplace_back();
    for (Vector3 p : points) chains.back().push_back({p.x, p.y});
  }
  std::vector<Polyline> paths;
  for (const auto& chain : chains) {
    Polyline path(chain);
    if (!path.empty()) paths.push_back(path);
  }
  if (context.paths.empty())
    paths.push_back(Polyline({{0, 0.9 * context.size.y}, {context.size.x, 0.9 * context.size.y}}));
  api.color(ColorKind::Stroke, {0, 0, 0, 0});
  if (set.type == FlameType::Candle) drawCandles(paths, set, samples, run, api);
  else drawFlames(paths, set, samples, run, api);
}

}  // namespace deco
