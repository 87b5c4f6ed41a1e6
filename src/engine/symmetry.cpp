#include "engine/symmetry.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <string_view>

#include "core/constants.h"

namespace deco {
namespace {

// A 2D affine map x' = m00 x + m01 y + tx, y' = m10 x + m11 y + ty as a Frame (z unchanged).
Frame affine2(double m00, double m01, double m10, double m11, double tx, double ty) {
  Frame f;
  f.right = {m00, m10, 0};
  f.heading = {m01, m11, 0};
  f.position = {tx, ty, 0};
  return f;
}

// One coordinate of a symmetry operation as the International Tables write it, e.g. "-x+1/2"
// or "x-y": the coefficients of x and y and the constant.
std::array<double, 3> parseCoordinate(std::string_view s) {
  std::array<double, 3> c{0, 0, 0};
  double sign = 1;
  for (size_t i = 0; i < s.size(); ++i) {
    char ch = s[i];
    if (ch == '+') sign = 1;
    else if (ch == '-') sign = -1;
    else if (ch == 'x') c[0] += sign;
    else if (ch == 'y') c[1] += sign;
    else {  // p/q
      double p = ch - '0', q = s[i + 2] - '0';
      c[2] += sign * p / q;
      i += 2;
    }
  }
  return c;
}

// "x',y'" in lattice (fractional) coordinates.
Frame parseOperation(std::string_view op) {
  size_t comma = op.find(',');
  auto x = parseCoordinate(op.substr(0, comma)), y = parseCoordinate(op.substr(comma + 1));
  return affine2(x[0], x[1], y[0], y[1], x[2], y[2]);
}

enum class Lattice { Free, Square, Hexagonal };

struct LatticeGroup {
  int type;
  bool twoDimensional;
  Lattice lattice;
  bool centred;
  std::vector<std::string_view> operations;  // coset representatives, identity first
};

const std::vector<LatticeGroup>& latticeGroups() {
  static const std::vector<LatticeGroup> groups = {
      {k::SymmetryFriezeTranslation, false, Lattice::Free, false, {"x,y"}},
      {k::SymmetryFriezeTranslationLineReflection, false, Lattice::Free, false, {"x,y", "x,-y"}},
      {k::SymmetryFriezeTranslationMirrorReflection, false, Lattice::Free, false, {"x,y", "-x,y"}},
      {k::SymmetryFriezeTranslationPointReflection, false, Lattice::Free, false, {"x,y", "-x,-y"}},
      {k::SymmetryFriezeTranslationDoubleReflection, false, Lattice::Free, false, {"x,y", "-x,y", "x,-y", "-x,-y"}},
      {k::SymmetryFriezeGlideReflection, false, Lattice::Free, false, {"x,y", "x+1/2,-y"}},
      {k::SymmetryFriezeGlideReflectionRotation, false, Lattice::Free, false,
       {"x,y", "-x,y", "-x+1/2,-y", "x+1/2,-y"}},
      {k::SymmetryWallpaperP1, true, Lattice::Free, false, {"x,y"}},
      {k::SymmetryWallpaperP2, true, Lattice::Free, false, {"x,y", "-x,-y"}},
      {k::SymmetryWallpaperPM, true, Lattice::Free, false, {"x,y", "-x,y"}},
      {k::SymmetryWallpaperPG, true, Lattice::Free, false, {"x,y", "-x,y+1/2"}},
      {k::SymmetryWallpaperCM, true, Lattice::Free, true, {"x,y", "-x,y"}},
      {k::SymmetryWallpaperPMM, true, Lattice::Free, false, {"x,y", "-x,-y", "-x,y", "x,-y"}},
      {k::SymmetryWallpaperPMG, true, Lattice::Free, false, {"x,y", "-x,-y", "-x+1/2,y", "x+1/2,-y"}},
      {k::SymmetryWallpaperPGG, true, Lattice::Free, false, {"x,y", "-x,-y", "-x+1/2,y+1/2", "x+1/2,-y+1/2"}},
      {k::SymmetryWallpaperCMM, true, Lattice::Free, true, {"x,y", "-x,-y", "-x,y", "x,-y"}},
      {k::SymmetryWallpaperP4, true, Lattice::Square, false, {"x,y", "-x,-y", "-y,x", "y,-x"}},
      {k::SymmetryWallpaperP4M, true, Lattice::Square, false,
       {"x,y", "-x,-y", "-y,x", "y,-x", "-x,y", "x,-y", "y,x", "-y,-x"}},
      {k::SymmetryWallpaperP4G, true, Lattice::Square, false,
       {"x,y", "-x,-y", "-y,x", "y,-x", "-x+1/2,y+1/2", "x+1/2,-y+1/2", "y+1/2,x+1/2", "-y+1/2,-x+1/2"}},
      {k::SymmetryWallpaperP3, true, Lattice::Hexagonal, false, {"x,y", "-y,x-y", "-x+y,-x"}},
      {k::SymmetryWallpaperP3M1, true, Lattice::Hexagonal, false,
       {"x,y", "-y,x-y", "-x+y,-x", "-y,-x", "-x+y,y", "x,x-y"}},
      {k::SymmetryWallpaperP31M, true, Lattice::Hexagonal, false,
       {"x,y", "-y,x-y", "-x+y,-x", "y,x", "x-y,-y", "-x,-x+y"}},
      {k::SymmetryWallpaperP6, true, Lattice::Hexagonal, false,
       {"x,y", "-y,x-y", "-x+y,-x", "-x,-y", "y,-x+y", "x-y,x"}},
      {k::SymmetryWallpaperP6M, true, Lattice::Hexagonal, false,
       {"x,y", "-y,x-y", "-x+y,-x", "-x,-y", "y,-x+y", "x-y,x", "-y,-x", "-x+y,y", "x,x-y", "y,x", "x-y,-y",
        "-x,-x+y"}},
  };
  return groups;
}

const LatticeGroup* latticeGroup(int type) {
  for (const auto& g : latticeGroups())
    if (g.type == type) return &g;
  return nullptr;
}

std::string nameOf(int type) {
  for (const auto& c : namedConstants())
    if (c.value == type && c.name.starts_with("kSymmetry")) return std::string(c.name);
  return {};
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Frame mirror() { return affine2(-1, 0, 0, 1, 0, 0); }
Frame rotation(double degrees) { return Frame::turn(degrees); }  // rotateDeg's sign
Frame scaling(double s) { return Frame::scaling({s, s, s}); }

std::array<Vector2, 4> corners(const Bounds2& b) {
  return {Vector2{b.min.x, b.min.y}, Vector2{b.max.x, b.min.y}, Vector2{b.max.x, b.max.y}, Vector2{b.min.x, b.max.y}};
}

Vector2 apply(const Frame& m, Vector2 p) { return m.applyToPoint({p.x, p.y, 0}).xy(); }

// The box around the image of `box` under m.
Bounds2 imageBox(const Frame& m, const Bounds2& box) {
  Bounds2 out;
  for (Vector2 c : corners(box)) out.add(apply(m, c));
  return out;
}

}  // namespace

bool imageTouches(const Frame& m, const Bounds2& box, const Bounds2& window) {
  if (box.empty() || window.empty()) return false;
  std::array<Vector2, 4> p;
  auto c = corners(box);
  for (int i = 0; i < 4; ++i) p[i] = apply(m, c[i]);
  auto w = corners(window);
  // Separating axes of two convex quadrilaterals: x, y (the window's) and the image's edges.
  std::array<Vector2, 4> axes{Vector2{1, 0}, Vector2{0, 1}, Vector2{p[0].y - p[1].y, p[1].x - p[0].x},
                              Vector2{p[0].y - p[3].y, p[3].x - p[0].x}};
  for (Vector2 axis : axes) {
    if (axis.x == 0 && axis.y == 0) continue;  // a degenerate image: no edge there
    double pmin = INFINITY, pmax = -INFINITY, wmin = INFINITY, wmax = -INFINITY;
    for (int i = 0; i < 4; ++i) {
      double a = axis.dot(p[i]), b = axis.dot(w[i]);
      if (!std::isfinite(a)) return false;
      pmin = std::min(pmin, a), pmax = std::max(pmax, a);
      wmin = std::min(wmin, b), wmax = std::max(wmax, b);
    }
    if (pmax < wmin || wmax < pmin) return false;
  }
  return true;
}

Symmetry::Symmetry() : Symmetry(k::SymmetryNone, {}) {}

Symmetry::Symmetry(int type, std::vector<double> numbers, const Frame& frame,
                   std::optional<SymmetryPlacement> placement)
    : type_(type), name_(nameOf(type)), frame_(frame) {
  if (name_.empty())
    throw SymmetryError("unknown symmetry type " + number(type) + " (expected a kSymmetry… constant)");
  auto fail = [&](const std::string& what) { throw SymmetryError(name_ + ": " + what); };
  const LatticeGroup* lattice = latticeGroup(type);
  // Parameter counts: at least `least`, at most `most`, plus the placement as a number.
  size_t least = 0, most = 0;
  switch (type) {
    case k::SymmetryNone:
    case k::SymmetryLineReflection:
    case k::SymmetryPointReflection: break;
    case k::SymmetryRotation:
    case k::SymmetryDihedral: least = most = 1; break;
    case k::SymmetryTranslation:
    case k::SymmetryGlideReflection: least = most = 2; break;
    case k::SymmetryDilatation: least = most = 3; break;
    case k::SymmetryDilativeRotation: least = most = 5; break;
    case k::SymmetryInfiniteDilativeRotation: least = 4, most = 5; break;
    default: least = 1, most = lattice && lattice->twoDimensional ? 2 : 1;
  }
  auto isPlacement = [](double v) { return v == k::TransformToLocal || v == k::FirstMatrixIsIdentity; };
  if (!numbers.empty() && isPlacement(numbers.back()) && numbers.size() > least) {
    if (placement) fail("the placement is given twice");
    placement = numbers.back() == k::TransformToLocal ? SymmetryPlacement::TransformToLocal
                                                      : SymmetryPlacement::FirstMatrixIsIdentity;
    numbers.pop_back();
  }
  if (numbers.size() < least || numbers.size() > most)
    fail("expected " + (least == most ? std::to_string(least) : std::to_string(least) + " or " + std::to_string(most)) +
         " numeric parameter" + (most == 1 ? "" : "s") + ", got " + std::to_string(numbers.size()));
  for (size_t i = 0; i < numbers.size(); ++i)
    if (!std::isfinite(numbers[i])) fail("parameter " + std::to_string(i + 1) + " is not a finite number");
  if (std::abs(frame.determinant()) < 1e-300 || !std::isfinite(frame.determinant()))
    fail("the frame is singular");
  frameInverse_ = frame.inverse();
  auto count = [&](size_t i) {
    double n = numbers[i];
    if (n < 1 || n != std::floor(n) || n > 100000) fail("n must be a whole number from 1 to 100000, got " + number(n));
    return static_cast<size_t>(n);
  };
  auto positive = [&](size_t i, const char* what) {
    if (!(numbers[i] > 0)) fail(std::string(what) + " must be positive, got " + number(numbers[i]));
    return numbers[i];
  };

  switch (type) {
    case k::SymmetryNone: elements_ = {Frame::identity()}; break;
    case k::SymmetryLineReflection: elements_ = {Frame::identity(), mirror()}; break;
    case k::SymmetryPointReflection: elements_ = {Frame::identity(), rotation(180)}; break;
    case k::SymmetryRotation:
    case k::SymmetryDihedral: {
      size_t n = count(0);
      for (size_t i = 0; i < n; ++i) elements_.push_back(rotation(360.0 * i / n));
      if (type == k::SymmetryDihedral)
        for (size_t i = 0; i < n; ++i) elements_.push_back(rotation(360.0 * i / n) * mirror());
      break;
    }
    case k::SymmetryTranslation:
    case k::SymmetryGlideReflection: {
      size_t n = count(0);
      for (size_t i = 0; i < n; ++i) {
        Frame t = Frame::translation({numbers[1] * i, 0, 0});
        elements_.push_back(type == k::SymmetryGlideReflection && i % 2 ? t * affine2(1, 0, 0, -1, 0, 0) : t);
      }
      break;
    }
    case k::SymmetryDilatation:
    case k::SymmetryDilativeRotation: {
      bool turning = type == k::SymmetryDilativeRotation;
      size_t n = count(0);
      double angle0 = turning ? numbers[1] : 0, step = turning ? numbers[2] : 0;
      double scale0 = positive(turning ? 3 : 1, "scale0"), ratio = positive(turning ? 4 : 2, "ratio");
      for (size_t i = 0; i < n; ++i)
        elements_.push_back(rotation(angle0 + step * i) * scaling(scale0 * std::pow(ratio, i)));
      break;
    }
    case k::SymmetryInfiniteDilativeRotation: {
      tiling_ = true;
      size_t at = numbers.size() == 5 ? 1 : 0;
      if (at) maxCopies_ = std::min(count(0), kMaxInfiniteCopies);
      angle0_ = numbers[at], angleStep_ = numbers[at + 1];
      scale0_ = positive(at + 2, "scale0"), ratio_ = positive(at + 3, "ratio");
      elements_ = {rotation(angle0_) * scaling(scale0_)};
      break;
    }
    default: {
      if (!lattice) fail("not a symmetry type");
      tiling_ = true;
      twoDimensional_ = lattice->twoDimensional;
      double u = positive(0, "uStep"), v = numbers.size() > 1 ? positive(1, "vStep") : u;
      if (lattice->lattice != Lattice::Free && numbers.size() > 1 && v != u)
        fail(std::string(lattice->lattice == Lattice::Square ? "a square" : "a hexagonal") +
             " lattice has vStep = uStep, got uStep " + number(u) + " and vStep " + number(v));
      if (!twoDimensional_) v = 1;  // friezes: fractional y is scene y
      a_ = {u, 0};
      b_ = lattice->lattice == Lattice::Hexagonal ? Vector2{-u / 2, u * std::sqrt(3.0) / 2} : Vector2{0, v};
      Frame basis = affine2(a_.x, b_.x, a_.y, b_.y, 0, 0), basisInverse = basis.inverse();
      std::vector<Vector2> centring{{0, 0}};
      if (lattice->centred) centring.push_back({0.5, 0.5});
      for (Vector2 c : centring)
        for (std::string_view op : lattice->operations)
          elements_.push_back(basis * Frame::translation({c.x, c.y, 0}) * parseOperation(op) * basisInverse);
    }
  }
  switch (placement.value_or(SymmetryPlacement::Placed)) {
    case SymmetryPlacement::Placed: after_ = frameInverse_; break;
    case SymmetryPlacement::TransformToLocal: after_ = Frame::identity(); break;
    case SymmetryPlacement::FirstMatrixIsIdentity: after_ = elements_.front().inverse() * frameInverse_; break;
  }
}

Frame Symmetry::world(const Frame& local) const { return frame_ * local * after_; }

std::vector<Frame> Symmetry::matrices() const {
  if (tiling_) throw SymmetryError(name_ + " is a tiling: its matrices depend on the motif and the window");
  std::vector<Frame> out;
  out.reserve(elements_.size());
  for (const Frame& g : elements_) out.push_back(world(g));
  return out;
}

std::vector<Frame> Symmetry::matrices(const Bounds2& motif, const Bounds2& window) const {
  if (!tiling_) return matrices();
  std::vector<Frame> out;
  if (motif.empty() || window.empty()) return out;
  if (type_ == k::SymmetryInfiniteDilativeRotation)
    tileDilativeRotation(motif, window, out);
  else
    tileLattice(motif, window, out);
  return out;
}

void Symmetry::tileLattice(const Bounds2& motif, const Bounds2& window, std::vector<Frame>& out) const {
  // In local coordinates, a copy T(t) R of the motif can only touch the window if t lies in
  // the window less the box of R(motif): a box of lattice indices to try.
  Bounds2 motifLocal = imageBox(after_, motif), windowLocal = imageBox(frameInverse_, window);
  double det = a_.x * b_.y - a_.y * b_.x;
  auto index = [&](Vector2 t) {  // lattice coordinates of t
    return Vector2{(t.x * b_.y - t.y * b_.x) / det, (a_.x * t.y - a_.y * t.x) / det};
  };
  Bounds2 indices;
  for (const Frame& r : elements_) {
    Bounds2 image = imageBox(r, motifLocal);
    Bounds2 t;
    t.add(windowLocal.min - image.max);
    t.add(windowLocal.max - image.min);
    for (Vector2 c : corners(t)) indices.add(index(c));
  }
  double i0 = std::floor(indices.min.x), i1 = std::ceil(indices.max.x);
  double j0 = twoDimensional_ ? std::floor(indices.min.y) : 0, j1 = twoDimensional_ ? std::ceil(indices.max.y) : 0;
  constexpr double kMaxTries = 4e6;
  double tries = (i1 - i0 + 1) * (j1 - j0 + 1) * static_cast<double>(elements_.size());
  if (!(tries <= kMaxTries))
    throw SymmetryError(name_ + ": the window holds too many copies of the motif (about " + number(tries) +
                        "); use a larger step or a smaller window");
  for (double j = j0; j <= j1; ++j)
    for (double i = i0; i <= i1; ++i)
      for (size_t r = 0; r < elements_.size(); ++r) {
        Vector2 t = a_ * i + b_ * j;
        Frame m = world(Frame::translation({t.x, t.y, 0}) * elements_[r]);
        if (!imageTouches(m, motif, window)) continue;
        out.push_back(m);
        if (i == 0 && j == 0 && r == 0) std::rotate(out.begin(), out.end() - 1, out.end());  // first
      }
}

void Symmetry::tileDilativeRotation(const Bounds2& motif, const Bounds2& window, std::vector<Frame>& out) const {
  // The copies are scaled about the local origin: distances from it bound where they can be.
  Bounds2 motifLocal = imageBox(after_, motif), windowLocal = imageBox(frameInverse_, window);
  double nearest = std::hypot(std::max({motifLocal.min.x, -motifLocal.max.x, 0.0}),
                              std::max({motifLocal.min.y, -motifLocal.max.y, 0.0}));
  double farthest = 0, reach = 0;
  for (Vector2 c : corners(motifLocal)) farthest = std::max(farthest, c.length());
  for (Vector2 c : corners(windowLocal)) reach = std::max(reach, c.length());
  double visible = 1e-4 * std::max(windowLocal.max.x - windowLocal.min.x, windowLocal.max.y - windowLocal.min.y);
  for (size_t i = 0; i < maxCopies_; ++i) {
    double s = scale0_ * std::pow(ratio_, static_cast<double>(i));
    if (!std::isfinite(s) || s == 0) break;
    if (ratio_ < 1 && s * farthest < visible) break;
    if (ratio_ > 1 && s * nearest > reach) break;
    Frame m = world(rotation(angle0_ + angleStep_ * i) * scaling(s));
    if (imageTouches(m, motif, window)) out.push_back(m);
  }
}

}  // namespace deco
