#include "models/tree_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "models/leaf_shapes.h"
#include "models/model_random.h"

namespace deco {
namespace {

constexpr double kDegrees = std::numbers::pi / 180;

// How a species is built: a branching tree (the parameters of Species below), or a form of its own.
enum class Form { Branching, Palm, Bamboo, Foliage, Lollipop, Cone, Cloud, Fractal };
// Where the laterals of an axis go: alternating sides, in pairs, or spiralling round it (seen
// from the side: foreshortened, nearer the axis).
enum class Phyllotaxis { Alternate, Opposite, Spiral };
// How long the trunk's laterals are along it (0 at the first, 1 at the top): the crown's outline.
enum class Envelope { Round, Conical, Columnar, Umbrella, Vase };

struct Species {
  const char* name;
  Form form;
  double trunk;      // Branching: where along the trunk the laterals begin (0…1)
  double axis;       // the trunk's length, in tree heights
  double width;      // the trunk's width at the base, in tree heights
  int depth;         // branching orders (Branching); the fractal's depth
  int laterals;      // laterals on the trunk; fronds, nodes, leaves of the other forms
  int sublaterals;   // laterals on each branch
  double angle;      // branching angle, degrees
  Phyllotaxis phyllotaxis;
  double ratio;      // a lateral's length to its parent's (Palm, Foliage: a frond's or petiole's, in tree heights)
  Envelope envelope;
  double tropism;    // how far branches turn over their length towards up (> 0) or down (< 0: weeping)
  double wiggle;     // random turn per segment, degrees (Palm: the trunk's curve)
  double fork;       // the chance that an axis forks at its end: low apical dominance
  int stems;         // trunks from the base
  int leafShape;     // models/leaf_shapes.h
  double leafSize;   // leaf length, in tree heights
  double leafDensity;
  double leafAngle;  // leaves' angle to their stem, degrees
  double droop;      // 0…1: how far leaves hang down
  Color leaf, stem;
};

constexpr Color kBark{0.33, 0.24, 0.16, 1};
using F = Form;
using P = Phyllotaxis;
using E = Envelope;

// Photoshop's 34 base tree types, in the order of its list.
constexpr Species kSpecies[kTreeTypeCount] = {
    {"Oak Tree 1", F::Branching, 0.35, 0.55, 0.065, 3, 5, 4, 55, P::Alternate, 0.66, E::Round, 0.2, 9, 0.7, 1, 0, 0.040, 1.0, 50, 0.1, {0.27, 0.45, 0.15, 1}, kBark},
    {"Oak Tree 2", F::Branching, 0.30, 0.50, 0.070, 3, 6, 4, 65, P::Alternate, 0.72, E::Umbrella, 0.05, 12, 0.8, 1, 0, 0.040, 1.0, 50, 0.1, {0.33, 0.50, 0.18, 1}, {0.30, 0.22, 0.16, 1}},
    {"Oak Tree 3", F::Branching, 0.30, 0.62, 0.060, 3, 5, 4, 45, P::Alternate, 0.60, E::Vase, 0.3, 8, 0.6, 1, 0, 0.038, 1.1, 50, 0.1, {0.22, 0.38, 0.14, 1}, kBark},
    {"Maple Tree 1", F::Branching, 0.30, 0.60, 0.055, 3, 5, 4, 45, P::Opposite, 0.62, E::Round, 0.35, 6, 0.5, 1, 1, 0.050, 0.9, 45, 0.0, {0.35, 0.55, 0.18, 1}, {0.36, 0.28, 0.20, 1}},
    {"Maple Tree 2", F::Branching, 0.28, 0.55, 0.055, 3, 5, 4, 60, P::Opposite, 0.66, E::Umbrella, 0.25, 7, 0.5, 1, 1, 0.050, 0.9, 45, 0.0, {0.86, 0.47, 0.12, 1}, {0.34, 0.26, 0.20, 1}},
    {"Maple Tree 3", F::Branching, 0.30, 0.58, 0.055, 3, 6, 4, 50, P::Opposite, 0.64, E::Round, 0.3, 7, 0.5, 1, 1, 0.048, 1.0, 45, 0.0, {0.76, 0.18, 0.12, 1}, {0.32, 0.24, 0.20, 1}},
    {"Poplar Tree", F::Branching, 0.08, 0.95, 0.040, 2, 16, 3, 24, P::Spiral, 0.46, E::Columnar, 0.8, 4, 0.0, 1, 2, 0.030, 1.4, 35, 0.0, {0.40, 0.58, 0.20, 1}, {0.42, 0.38, 0.30, 1}},
    {"Pepper Tree", F::Branching, 0.35, 0.50, 0.065, 3, 5, 4, 60, P::Alternate, 0.72, E::Umbrella, -0.35, 8, 0.6, 1, 3, 0.032, 1.6, 30, 0.6, {0.30, 0.50, 0.22, 1}, {0.38, 0.28, 0.20, 1}},
    {"Ash Tree 1", F::Branching, 0.30, 0.60, 0.055, 3, 5, 4, 50, P::Opposite, 0.62, E::Round, 0.3, 6, 0.5, 1, 4, 0.036, 1.3, 40, 0.2, {0.30, 0.48, 0.16, 1}, {0.40, 0.36, 0.30, 1}},
    {"Ash Tree 2", F::Branching, 0.30, 0.62, 0.050, 3, 5, 4, 38, P::Opposite, 0.64, E::Vase, 0.45, 5, 0.6, 1, 4, 0.036, 1.3, 40, 0.2, {0.45, 0.56, 0.20, 1}, {0.40, 0.36, 0.30, 1}},
    {"Willow Tree 1", F::Branching, 0.30, 0.50, 0.070, 3, 6, 5, 55, P::Alternate, 0.86, E::Round, -1.6, 4, 0.5, 1, 5, 0.045, 1.6, 22, 0.85, {0.48, 0.60, 0.22, 1}, {0.34, 0.28, 0.20, 1}},
    {"Willow Tree 2", F::Branching, 0.28, 0.48, 0.065, 3, 7, 4, 70, P::Alternate, 0.82, E::Umbrella, -1.2, 5, 0.5, 1, 5, 0.042, 1.5, 22, 0.75, {0.56, 0.66, 0.30, 1}, {0.36, 0.30, 0.22, 1}},
    {"Robinia Tree", F::Branching, 0.40, 0.55, 0.060, 3, 5, 4, 55, P::Alternate, 0.68, E::Umbrella, 0.1, 14, 0.8, 1, 6, 0.030, 1.4, 50, 0.2, {0.42, 0.58, 0.18, 1}, {0.35, 0.32, 0.28, 1}},
    {"Sakura Tree 1", F::Branching, 0.25, 0.45, 0.070, 3, 5, 4, 65, P::Alternate, 0.74, E::Umbrella, 0.1, 10, 0.8, 1, 7, 0.034, 1.6, 60, 0.0, {0.98, 0.74, 0.82, 1}, {0.30, 0.18, 0.16, 1}},
    {"Sakura Tree 2", F::Branching, 0.28, 0.50, 0.065, 3, 5, 4, 55, P::Alternate, 0.70, E::Round, 0.2, 10, 0.7, 1, 7, 0.034, 1.6, 60, 0.0, {1.00, 0.88, 0.92, 1}, {0.32, 0.20, 0.18, 1}},
    {"Ficus Tree", F::Branching, 0.30, 0.50, 0.060, 3, 6, 5, 60, P::Alternate, 0.64, E::Round, 0.1, 8, 0.7, 1, 8, 0.034, 1.8, 50, 0.1, {0.16, 0.38, 0.12, 1}, {0.45, 0.40, 0.33, 1}},
    {"Shrub 1", F::Branching, 0.05, 0.45, 0.030, 2, 5, 4, 45, P::Alternate, 0.60, E::Round, 0.3, 10, 0.4, 4, 9, 0.050, 1.6, 50, 0.1, {0.30, 0.50, 0.16, 1}, {0.36, 0.28, 0.20, 1}},
    {"Shrub 2", F::Branching, 0.05, 0.40, 0.028, 2, 5, 4, 55, P::Alternate, 0.62, E::Umbrella, 0.2, 10, 0.4, 5, 20, 0.045, 1.7, 50, 0.1, {0.22, 0.42, 0.15, 1}, {0.34, 0.26, 0.20, 1}},
    {"Shrub 3", F::Branching, 0.05, 0.50, 0.026, 2, 6, 3, 35, P::Alternate, 0.55, E::Vase, 0.5, 8, 0.3, 3, 19, 0.050, 1.5, 35, 0.3, {0.45, 0.60, 0.20, 1}, {0.38, 0.32, 0.22, 1}},
    {"Palm Tree 1", F::Palm, 0, 0.80, 0.045, 0, 12, 0, 0, P::Alternate, 0.38, E::Round, -1.2, 8, 0, 1, 10, 0, 1.0, 55, 0.35, {0.28, 0.52, 0.18, 1}, {0.55, 0.45, 0.32, 1}},
    {"Palm Tree 2", F::Palm, 0, 0.90, 0.035, 0, 10, 0, 0, P::Alternate, 0.33, E::Round, -1.7, 20, 0, 1, 10, 0, 1.0, 50, 0.5, {0.36, 0.56, 0.20, 1}, {0.50, 0.42, 0.32, 1}},
    {"Cedar Tree", F::Branching, 0.08, 1.00, 0.050, 2, 16, 5, 75, P::Alternate, 0.45, E::Conical, -0.25, 4, 0.0, 1, 11, 0.075, 1.6, 30, 0.2, {0.16, 0.33, 0.18, 1}, {0.32, 0.22, 0.15, 1}},
    {"Bamboo 1", F::Bamboo, 0, 0.95, 0.020, 0, 11, 0, 50, P::Alternate, 0, E::Round, 0.1, 2, 0, 5, 12, 0.060, 1.0, 35, 0.5, {0.40, 0.58, 0.20, 1}, {0.52, 0.60, 0.25, 1}},
    {"Bamboo 2", F::Bamboo, 0, 0.85, 0.015, 0, 9, 0, 55, P::Alternate, 0, E::Round, 0.1, 3, 0, 8, 12, 0.055, 1.0, 35, 0.5, {0.50, 0.65, 0.25, 1}, {0.62, 0.62, 0.30, 1}},
    {"Cypress Tree 1", F::Branching, 0.04, 1.00, 0.035, 2, 18, 3, 25, P::Spiral, 0.30, E::Columnar, 0.9, 3, 0.0, 1, 13, 0.050, 2.0, 20, 0.0, {0.15, 0.30, 0.16, 1}, {0.30, 0.22, 0.16, 1}},
    {"Cypress Tree 2", F::Branching, 0.05, 0.95, 0.040, 2, 16, 3, 35, P::Spiral, 0.38, E::Conical, 0.7, 4, 0.0, 1, 13, 0.050, 1.8, 25, 0.0, {0.22, 0.38, 0.18, 1}, {0.30, 0.22, 0.16, 1}},
    {"Elm Tree", F::Branching, 0.35, 0.50, 0.060, 3, 4, 4, 35, P::Alternate, 0.80, E::Vase, 0.35, 6, 0.9, 1, 14, 0.040, 1.2, 45, 0.2, {0.30, 0.48, 0.15, 1}, {0.34, 0.27, 0.20, 1}},
    {"Foliage Plant", F::Foliage, 0, 0, 0.010, 0, 10, 0, 0, P::Alternate, 0.45, E::Round, -0.8, 0, 0, 1, 15, 0.18, 1.0, 0, 0.3, {0.20, 0.45, 0.16, 1}, {0.30, 0.45, 0.18, 1}},
    {"Zelkova Tree 1", F::Branching, 0.25, 0.50, 0.060, 3, 5, 4, 30, P::Alternate, 0.80, E::Vase, 0.5, 5, 0.9, 1, 16, 0.036, 1.3, 45, 0.1, {0.35, 0.52, 0.18, 1}, {0.40, 0.34, 0.26, 1}},
    {"Zelkova Tree 2", F::Branching, 0.22, 0.48, 0.065, 3, 5, 4, 40, P::Alternate, 0.80, E::Vase, 0.4, 6, 0.9, 1, 16, 0.036, 1.3, 45, 0.1, {0.62, 0.55, 0.20, 1}, {0.40, 0.34, 0.26, 1}},
    {"Stylized Tree 1", F::Lollipop, 0, 0.50, 0.050, 0, 0, 0, 0, P::Alternate, 0, E::Round, 0, 0, 0, 1, 9, 0.040, 1.0, 0, 0, {0.35, 0.62, 0.25, 1}, {0.45, 0.30, 0.20, 1}},
    {"Stylized Tree 2", F::Cone, 0, 0.18, 0.050, 0, 0, 0, 0, P::Alternate, 0, E::Conical, 0, 0, 0, 1, 9, 0.030, 1.0, 0, 0, {0.15, 0.45, 0.25, 1}, {0.40, 0.28, 0.18, 1}},
    {"Stylized Tree 3", F::Cloud, 0, 0.45, 0.060, 0, 0, 0, 35, P::Alternate, 0, E::Round, 0, 0, 0, 1, 9, 0.035, 1.0, 0, 0, {0.45, 0.68, 0.30, 1}, {0.42, 0.30, 0.22, 1}},
    {"Stylized Tree 4", F::Fractal, 0, 0.30, 0.050, 7, 0, 0, 24, P::Alternate, 0.74, E::Round, 0, 0, 0, 1, 9, 0.030, 1.0, 0, 0, {0.30, 0.55, 0.25, 1}, {0.36, 0.26, 0.18, 1}},
};

// The panel's values (TreeModel::run's parameter list).
struct Settings {
  int type;
  double light, tilt, amount, size, height, thickness;
  bool defaultLeaves;
  int leavesType;
  Color leaf, stem;
  bool flatLeaves, noiseLeaves, flatStems, leavesLock;
  int seed;
  double arrange;
};

Settings read(const ModelParameters& p) {
  Settings s;
  s.type = integerParameter(p, "mTreeType", 0, 0, kTreeTypeCount - 1);
  const Species& species = kSpecies[s.type];
  s.light = numberParameter(p, "lightDirection", 45, 0, 180);
  s.tilt = numberParameter(p, "tilt", 0, 0, 24);
  s.amount = numberParameter(p, "leavesAmount", 50, 0, 100);
  s.size = numberParameter(p, "leavesSize", 100, 0, 200);
  s.height = numberParameter(p, "leavesHeight", 100, 70, 300);
  s.thickness = numberParameter(p, "trunkWidth", 100, 0, 200);
  s.defaultLeaves = flagParameter(p, "defaultLeaves", true);
  s.leavesType = integerParameter(p, "leavesType", 0, 0, kLeafShapeCount - 1);
  s.leaf = colorParameter(p, spelling(p, {"leavesColor", "leafColor"}), species.leaf);
  s.stem = colorParameter(p, spelling(p, {"stemsColor", "stemColor"}), species.stem);
  s.flatLeaves = flagParameter(p, "flatLeaves", false);
  s.noiseLeaves = flagParameter(p, "noiseLeaves", false);
  s.flatStems = flagParameter(p, "flatStems", false);
  s.leavesLock = flagParameter(p, "leavesLock", false);
  s.seed = integerParameter(p, "randShape", 0, 0, 1000000);
  s.arrange = numberParameter(p, "arrange", 50, 1, 100);
  return s;
}

using Random = ModelRandom;

uint32_t mix(uint32_t a, uint32_t b) {
  uint32_t h = a * 0x9e3779b9u ^ (b + 0x7f4a7c15u + (a << 6) + (a >> 2));
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  return h;
}

Vector2 heading(double degrees) { return {std::cos(degrees * kDegrees), std::sin(degrees * kDegrees)}; }
double angleOf(Vector2 v) { return std::atan2(v.y, v.x) / kDegrees; }
// `a` turned by `fraction` of the way towards `b` (degrees, the short way round).
double turnTowards(double a, double b, double fraction) {
  double d = std::remainder(b - a, 360.0);
  return a + d * fraction;
}
Vector2 perpendicular(Vector2 v) { return {-v.y, v.x}; }

Color shade(Color c, double factor) {
  if (factor <= 1) return {c.r * factor, c.g * factor, c.b * factor, c.a};
  double t = std::min(factor - 1, 1.0);
  return {c.r + (1 - c.r) * t, c.g + (1 - c.g) * t, c.b + (1 - c.b) * t, c.a};
}

// A stem: its midline from base to tip, with the width at each point.
struct Stem {
  std::vector<Vector2> points;
  std::vector<double> widths;
};
struct Leaf {
  Vector2 base;
  double angle, length;
  int shape;
};
// A round mass of a stylised crown.
struct Blob {
  Vector2 centre;
  double radius;
};

// One tree, in its own coordinates: the base at (0, 0), up is -y.
struct Tree {
  std::vector<Stem> stems;
  std::vector<std::vector<Vector2>> bands;  // darker rings across stems: a palm's leaf scars, bamboo nodes
  std::vector<Blob> blobs;
  std::vector<std::vector<Vector2>> tiers;  // a stylised conifer's triangles
  std::vector<Leaf> leaves;
};

class Grower {
 public:
  // `height` is the tree's at leavesHeight 100; `limit` the most it may be (the area's height).
  Grower(const Species& species, const Settings& settings, double height, double limit, uint32_t shapeSeed,
         uint32_t leafSeed, bool preview)
      : sp_(species), set_(settings), h_(height), limit_(limit), shape_(shapeSeed), leafRandom_(leafSeed), preview_(preview) {
    leafShape_ = settings.defaultLeaves ? species.leafShape : settings.leavesType;
    leafLength_ = h_ * species.leafSize * settings.size / 100;
    branchScale_ = settings.height / 100;
    widthScale_ = settings.thickness / 100;
  }

  Tree grow() {
    switch (sp_.form) {
      case Form::Branching: growBranching(); break;
      case Form::Palm: growPalm(); break;
      case Form::Bamboo: growBamboo(); break;
      case Form::Foliage: growFoliage(); break;
      case Form::Lollipop: growLollipop(); break;
      case Form::Cone: growCone(); break;
      case Form::Cloud: growCloud(); break;
      case Form::Fractal: growFractal(); break;
    }
    fitHeight();
    return std::move(tree_);
  }

 private:
  // Scales the grown tree to its height: the tree height at leavesHeight 100, growing more slowly
  // than the branches with leavesHeight (but within the area's height); lower for shrubs and the
  // foliage plant.
  void fitHeight() {
    double top = 0;
    for (const Stem& s : tree_.stems)
      for (Vector2 p : s.points) top = std::max(top, -p.y);
    for (const Leaf& l : tree_.leaves) top = std::max(top, -l.base.y + l.length * 0.8);
    for (const Blob& b : tree_.blobs) top = std::max(top, -b.centre.y + b.radius);
    for (const auto& t : tree_.tiers) top = std::max(top, -t[2].y);
    if (top <= 0) return;
    double stature = sp_.form == Form::Foliage ? 0.55 : sp_.form == Form::Branching && sp_.stems > 1 ? 0.65 : 1;
    double f = std::min(h_ * stature * std::pow(branchScale_, 0.35), limit_) / top;
    for (Stem& s : tree_.stems) {
      for (Vector2& p : s.points) p = p * f;
      for (double& w : s.widths) w *= f;
    }
    for (auto& b : tree_.bands)
      for (Vector2& p : b) p = p * f;
    for (auto& t : tree_.tiers)
      for (Vector2& p : t) p = p * f;
    for (Blob& b : tree_.blobs) b.centre = b.centre * f, b.radius *= f;
    for (Leaf& l : tree_.leaves) l.base = l.base * f, l.length *= f;
  }

  double stemWidth(double fraction) const { return std::max(h_ * fraction * widthScale_, 0.6); }
  double leafDensity() const { return sp_.leafDensity * set_.amount / 50; }

  // Walks an axis from `start` along `angle` (degrees; -90 is up), bending by `tropism` over its
  // length and by random turns of `wiggle`, tapering from `width` to `tipWidth`.
  Stem axis(Vector2 start, double angle, double length, double width, double tipWidth, double tropism, double wiggle) {
    int n = std::clamp(int(length / (h_ / (preview_ ? 20 : 34))), 3, preview_ ? 12 : 22);
    Stem s;
    Vector2 p = start;
    double a = angle;
    for (int i = 0; i <= n; ++i) {
      s.points.push_back(p);
      s.widths.push_back(width + (tipWidth - width) * i / n);
      if (i == n) break;
      a = turnTowards(a, tropism >= 0 ? -90 : 90, std::min(std::abs(tropism) / n, 1.0));
      a += shape_.around(wiggle);
      p = p + heading(a) * (length / n);
    }
    return s;
  }

  // The point, direction (degrees) and width at `t` (0…1) along a stem.
  struct Along {
    Vector2 point;
    double angle, width;
  };
  static Along along(const Stem& s, double t) {
    double x = std::clamp(t, 0.0, 1.0) * (s.points.size() - 1);
    size_t i = std::min(static_cast<size_t>(x), s.points.size() - 2);
    double f = x - i;
    Vector2 d = s.points[i + 1] - s.points[i];
    return {s.points[i] + d * f, angleOf(d), s.widths[i] + (s.widths[i + 1] - s.widths[i]) * f};
  }

  double envelope(double t, int level) const {
    if (level > 0) return 1 - 0.45 * t;
    switch (sp_.envelope) {
      case Envelope::Round: return 0.45 + 2.2 * t * (1 - t);
      case Envelope::Conical: return 1.05 - 0.9 * t;
      case Envelope::Columnar: return 0.75 + 0.5 * t * (1 - t) - 0.35 * t;
      case Envelope::Umbrella: return 0.55 + 0.55 * t;
      case Envelope::Vase: return 0.7 + 0.4 * t;
    }
    return 1;
  }

  // Leaves along a stem from `from` (0…1) to its tip, alternating sides, and one at the tip.
  void leavesAlong(const Stem& s, double from) {
    double density = leafDensity();
    if (density <= 0 || leafLength_ <= 0) return;
    double length = 0;
    for (size_t i = 1; i < s.points.size(); ++i) length += (s.points[i] - s.points[i - 1]).length();
    // Spaced by the species' own leaf length (or the larger one asked for): smaller leaves are
    // not more leaves.
    double spacing = std::max(leafLength_, h_ * sp_.leafSize) * 0.55 / density;
    int count = static_cast<int>(length * (1 - from) / spacing);
    for (int k = 0; k <= count; ++k) {
      double t = count == 0 ? 1 : from + (1 - from) * (k + leafRandom_.around(0.3)) / count;
      Along a = along(s, t);
      double side = (k % 2 == 0) ? 1 : -1;
      double angle = k == count ? a.angle + leafRandom_.around(15) : a.angle + side * (sp_.leafAngle + leafRandom_.around(15));
      addLeaf(a.point, angle, leafLength_ * leafRandom_.between(0.8, 1.2));
    }
  }
  void addLeaf(Vector2 base, double angle, double length) {
    angle = turnTowards(angle, 90, sp_.droop);
    tree_.leaves.push_back({base, angle, length, leafShape_});
  }

  void branch(Vector2 start, double angle, double length, double width, int level) {
    bool forks = level < sp_.depth && shape_.uniform() < sp_.fork;
    bool terminal = level == sp_.depth;
    double tipWidth = width * (terminal ? 0.3 : forks ? 0.72 : 0.45);
    // Weeping species (tropism < 0) hang their twigs, not their limbs.
    double tropism = level == 0                                ? 0.4
                     : sp_.tropism >= 0 || level == sp_.depth ? sp_.tropism
                     : level == sp_.depth - 1                 ? 0.4 * sp_.tropism
                                                              : 0.15;
    size_t index = tree_.stems.size();
    tree_.stems.push_back(axis(start, angle, length, width, tipWidth, tropism, sp_.wiggle));
    if (level >= std::max(sp_.depth - 1, 1)) leavesAlong(tree_.stems[index], terminal ? 0.1 : 0.35);
    if (terminal) return;
    int count = level == 0 ? sp_.laterals : std::max(2, sp_.sublaterals - (level - 1));
    double from = level == 0 ? sp_.trunk : 0.2;
    double firstSide = shape_.uniform() < 0.5 ? 1 : -1;
    double phase = shape_.between(0, 360);
    int sides = sp_.phyllotaxis == Phyllotaxis::Opposite ? 2 : 1;
    if (sides == 2) count = (count + 1) / 2;  // pairs: as many laterals as alternate ones
    for (int k = 0; k < count; ++k) {
      double t = from + (1 - from) * std::clamp((k + 0.5 + shape_.around(0.3)) / count, 0.0, 0.97);
      Along a = along(tree_.stems[index], t);
      for (int j = 0; j < sides; ++j) {
        double side = (k + j) % 2 == 0 ? firstSide : -firstSide, spread = 1, reach = 1;
        if (sp_.phyllotaxis == Phyllotaxis::Spiral) {
          double c = std::cos((phase + 137.5 * k) * kDegrees);
          side = c >= 0 ? 1 : -1;
          spread = 0.45 + 0.55 * std::abs(c);
          reach = 0.6 + 0.4 * std::abs(c);
        }
        double childAngle = a.angle + side * (sp_.angle * spread + shape_.around(10));
        double childLength = length * sp_.ratio * envelope(t, level) * reach * shape_.between(0.85, 1.15) *
                             (level == 0 ? branchScale_ : 1);
        branch(a.point, childAngle, childLength, a.width * shape_.between(0.55, 0.7), level + 1);
      }
    }
    if (forks) {
      Along tip = along(tree_.stems[index], 1);
      double scale = level == 0 ? branchScale_ : 1;
      for (double side : {-1.0, 1.0})
        branch(tip.point, tip.angle + side * sp_.angle * 0.55 + shape_.around(8), length * sp_.ratio * 0.9 * scale,
               tipWidth * 0.85, level + 1);
    }
  }

  void growBranching() {
    double width = stemWidth(sp_.width);
    for (int i = 0; i < sp_.stems; ++i) {
      double offset = sp_.stems == 1 ? 0 : (i - (sp_.stems - 1) / 2.0);
      double angle = -90 + offset * 18 + shape_.around(sp_.stems == 1 ? 3 : 8);
      Vector2 base{offset * width * 0.8, 0};
      branch(base, angle, h_ * sp_.axis * (sp_.stems == 1 ? 1 : shape_.between(0.8, 1.0)), width, 0);
    }
  }

  // A band across stem `s` at `t`, `depth` of its width long.
  void band(const Stem& s, double t, double depth) {
    Along a = along(s, t);
    Vector2 d = heading(a.angle), n = perpendicular(d);
    double w = a.width * 0.55, l = a.width * depth;
    tree_.bands.push_back({a.point + n * w, a.point + n * w + d * l, a.point - n * w + d * l, a.point - n * w});
  }

  void growPalm() {
    double side = shape_.uniform() < 0.5 ? -1 : 1, width = stemWidth(sp_.width);
    Stem trunk = axis({0, 0}, -90 + side * sp_.wiggle * 0.5, h_ * sp_.axis, width, width * 0.7, 0, 0);
    // The curve: each segment turned a little more away from the lean.
    for (size_t i = 1; i < trunk.points.size(); ++i) {
      double t = double(i) / (trunk.points.size() - 1);
      trunk.points[i].x -= side * h_ * sp_.axis * sp_.wiggle / 90 * t * t;
    }
    tree_.stems.push_back(trunk);
    int rings = static_cast<int>(h_ * sp_.axis / (width * 0.9));
    for (int k = 1; k < rings; ++k) band(trunk, double(k) / rings, 0.14);
    Vector2 top = trunk.points.back();
    int fronds = std::max(3, static_cast<int>(sp_.laterals * (0.5 + set_.amount / 100)));
    for (int k = 0; k < fronds; ++k) {
      double angle = -172 + 164 * (k + 0.5 + shape_.around(0.3)) / fronds;
      double length = h_ * sp_.ratio * branchScale_ * shape_.between(0.75, 1.1);
      double droop = sp_.tropism * (0.6 + 0.8 * std::abs(std::cos(angle * kDegrees)));
      Stem frond = axis(top, angle, length, stemWidth(0.009), stemWidth(0.002), droop, 1.5);
      tree_.stems.push_back(frond);
      int leaflets = std::max(2, static_cast<int>(26 * (0.4 + set_.amount / 80)));
      for (int j = 1; j <= leaflets; ++j) {
        double t = 0.08 + 0.92 * j / leaflets;
        Along a = along(frond, t);
        for (double s : {-1.0, 1.0}) {
          double l = length * 0.24 * (1 - 0.55 * t) * set_.size / 100;
          if (l > 0) addLeaf(a.point, a.angle + s * (sp_.leafAngle + leafRandom_.around(8)), l * leafRandom_.between(0.85, 1.1));
        }
      }
    }
  }

  void growBamboo() {
    double width = stemWidth(sp_.width);
    for (int i = 0; i < sp_.stems; ++i) {
      double offset = i - (sp_.stems - 1) / 2.0;
      double length = h_ * sp_.axis * shape_.between(0.7, 1.05);
      Stem culm = axis({offset * h_ * 0.035 + shape_.around(h_ * 0.01), 0}, -90 + offset * 4 + shape_.around(3), length,
                       width, width * 0.7, sp_.tropism, sp_.wiggle * 0.3);
      tree_.stems.push_back(culm);
      for (int k = 1; k < sp_.laterals; ++k) {
        double t = double(k) / sp_.laterals;
        band(culm, t, 0.35);
        if (t < 0.35) continue;
        Along a = along(culm, t);
        double side = k % 2 == 0 ? 1 : -1;
        double twigLength = h_ * 0.11 * branchScale_ * shape_.between(0.7, 1.2);
        Stem twig = axis(a.point, a.angle + side * (sp_.angle + shape_.around(10)), twigLength, a.width * 0.35,
                         a.width * 0.15, -0.3, 4);
        tree_.stems.push_back(twig);
        int leaves = static_cast<int>(1 + set_.amount / 20);
        for (int j = 0; j < leaves && leafLength_ > 0; ++j) {
          Along b = along(twig, leafRandom_.between(0.5, 1));
          addLeaf(b.point, b.angle + leafRandom_.around(sp_.leafAngle * 1.4), leafLength_ * leafRandom_.between(0.8, 1.2));
        }
      }
      if (leafLength_ > 0) addLeaf(culm.points.back(), angleOf(culm.points.back() - culm.points[culm.points.size() - 2]), leafLength_);
    }
  }

  void growFoliage() {
    int count = std::max(3, static_cast<int>(sp_.laterals * (0.6 + set_.amount / 100)));
    for (int k = 0; k < count; ++k) {
      double u = (k + 0.5 + shape_.around(0.3)) / count;
      double angle = -165 + 150 * u;
      double length = h_ * sp_.ratio * branchScale_ * (0.6 + 0.5 * std::sin(u * std::numbers::pi)) * shape_.between(0.9, 1.1);
      Stem petiole = axis({shape_.around(h_ * 0.02), 0}, angle, length, stemWidth(sp_.width), stemWidth(sp_.width * 0.5),
                          sp_.tropism * std::abs(std::cos(angle * kDegrees)), 2);
      tree_.stems.push_back(petiole);
      Along tip = along(petiole, 1);
      if (leafLength_ > 0) addLeaf(tip.point, tip.angle, leafLength_ * leafRandom_.between(0.8, 1.15));
    }
  }

  // Small leaves scattered over a blob: the texture of a stylised crown.
  void dress(const Blob& b) {
    int count = static_cast<int>(set_.amount * 0.4);
    for (int k = 0; k < count && leafLength_ > 0; ++k) {
      double r = b.radius * 0.85 * std::sqrt(leafRandom_.uniform()), a = leafRandom_.between(0, 360);
      tree_.leaves.push_back({b.centre + heading(a) * r, leafRandom_.between(0, 360), leafLength_, leafShape_});
    }
  }
  void blob(Vector2 centre, double radius) {
    tree_.blobs.push_back({centre, radius});
    dress(tree_.blobs.back());
  }

  void growLollipop() {
    double width = stemWidth(sp_.width), radius = h_ * 0.26 * branchScale_;
    Stem trunk = axis({0, 0}, -90, h_ * sp_.axis, width, width * 0.75, 0, 0);
    tree_.stems.push_back(trunk);
    blob(trunk.points.back() + Vector2{0, -radius * 0.7}, radius);
  }

  void growCone() {
    double width = stemWidth(sp_.width);
    Stem trunk = axis({0, 0}, -90, h_ * sp_.axis, width, width * 0.9, 0, 0);
    tree_.stems.push_back(trunk);
    int tiers = 3 + static_cast<int>(set_.amount / 34);
    double y = -h_ * sp_.axis * 0.8, step = h_ * 0.72 / (tiers + 1), tierHeight = step * 1.9;
    for (int i = 0; i < tiers; ++i) {
      double half = h_ * 0.24 * branchScale_ * (1 - double(i) / (tiers + 0.6));
      tree_.tiers.push_back({{-half, y}, {half, y}, {0, y - tierHeight}});
      int count = static_cast<int>(set_.amount * 0.15);
      for (int k = 0; k < count && leafLength_ > 0; ++k) {
        double v = leafRandom_.uniform(), u = leafRandom_.around(1) * (1 - v);
        tree_.leaves.push_back({{u * half * 0.85, y - v * tierHeight * 0.85}, leafRandom_.between(0, 360), leafLength_, leafShape_});
      }
      y -= step;
    }
  }

  void growCloud() {
    double width = stemWidth(sp_.width), radius = h_ * 0.13 * branchScale_;
    Stem trunk = axis({0, 0}, -90, h_ * sp_.axis, width, width * 0.7, 0, 0);
    tree_.stems.push_back(trunk);
    Vector2 top = trunk.points.back();
    blob(top + Vector2{0, -radius}, radius * 1.2);
    for (double side : {-1.0, 1.0}) {
      Stem limb = axis(top, -90 + side * sp_.angle, h_ * 0.2, width * 0.6, width * 0.35, 0, 0);
      tree_.stems.push_back(limb);
      Vector2 end = limb.points.back();
      for (int k = 0; k < 3; ++k)
        blob(end + heading(-90 + side * 40 * (k - 1) + shape_.around(15)) * radius * 0.7, radius * shape_.between(0.8, 1.05));
    }
  }

  void fractal(Vector2 start, double angle, double length, double width, int level) {
    Vector2 end = start + heading(angle) * length;
    tree_.stems.push_back({{start, end}, {width, width * 0.75}});
    if (level == sp_.depth) {
      if (leafLength_ > 0 && set_.amount > 0) tree_.leaves.push_back({end, angle, leafLength_ * (0.5 + set_.amount / 100), leafShape_});
      return;
    }
    for (double side : {-1.0, 1.0}) fractal(end, angle + side * sp_.angle, length * sp_.ratio, width * 0.72, level + 1);
  }
  void growFractal() { fractal({0, 0}, -90, h_ * sp_.axis * branchScale_, stemWidth(sp_.width), 1); }

  const Species& sp_;
  const Settings& set_;
  double h_, limit_;
  Random shape_, leafRandom_;
  bool preview_;
  int leafShape_;
  double leafLength_, branchScale_, widthScale_;
  Tree tree_;
};

// Draws a grown tree at `base`, leaning by `tilt` degrees, lit from `light` (a unit vector
// towards the light).
class Painter {
 public:
  Painter(const Settings& set, Vector2 base, Vector2 light, Random& noise, bool preview, RenderAPI& api)
      : set_(set), light_(light), noise_(noise), api_(api), preview_(preview) {
    double t = set.tilt * kDegrees;
    cos_ = std::cos(t), sin_ = std::sin(t);
    base_ = base;
  }

  void paint(const Tree& tree) {
    // The crown's centre and reach, for the leaves' light.
    Vector2 centre{0, 0};
    for (const Leaf& l : tree.leaves) centre = centre + l.base;
    if (!tree.leaves.empty()) centre = centre / double(tree.leaves.size());
    double reach = 1e-9;
    for (const Leaf& l : tree.leaves) reach = std::max(reach, (l.base - centre).length());
    std::vector<std::pair<double, const Leaf*>> lit;
    for (const Leaf& l : tree.leaves) lit.push_back({(l.base - centre).dot(lightInTree()) / reach, &l});
    std::stable_sort(lit.begin(), lit.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    size_t back = 0;
    while (back < lit.size() && lit[back].first < -0.5) ++back;  // the far side: behind the stems

    for (size_t i = 0; i < back; ++i) leaf(*lit[i].second, lit[i].first);
    for (const Stem& s : tree.stems) stem(s);
    if (!tree.bands.empty()) api_.color(ColorKind::Fill, shade(set_.stem, set_.flatStems ? 0.8 : 0.6));
    for (const auto& b : tree.bands) polygon(b);
    for (const auto& t : tree.tiers) tier(t);
    for (const Blob& b : tree.blobs) blob(b);
    for (size_t i = back; i < lit.size(); ++i) leaf(*lit[i].second, lit[i].first);
  }

 private:
  // The light's direction in the tree's own (unleaned) coordinates.
  Vector2 lightInTree() const { return {light_.x * cos_ + light_.y * sin_, -light_.x * sin_ + light_.y * cos_}; }
  Vector2 place(Vector2 p) const { return base_ + Vector2{p.x * cos_ - p.y * sin_, p.x * sin_ + p.y * cos_}; }
  void polygon(const std::vector<Vector2>& points) {
    points3_.clear();
    for (Vector2 p : points) {
      Vector2 q = place(p);
      points3_.push_back({q.x, q.y, 0});
    }
    api_.polygon(points3_);
  }

  // A stem as a tapered polygon, with its far side darker and a highlight on the lit side.
  void stem(const Stem& s) {
    size_t n = s.points.size();
    std::vector<Vector2> normals(n);
    for (size_t i = 0; i < n; ++i) {
      Vector2 d = s.points[std::min(i + 1, n - 1)] - s.points[i > 0 ? i - 1 : 0];
      normals[i] = perpendicular(d.normalized());
    }
    auto strip = [&](double from, double to) {
      std::vector<Vector2> out;
      for (size_t i = 0; i < n; ++i) out.push_back(s.points[i] + normals[i] * (s.widths[i] * from));
      for (size_t i = n; i-- > 0;) out.push_back(s.points[i] + normals[i] * (s.widths[i] * to));
      return out;
    };
    api_.color(ColorKind::Fill, set_.stem);
    polygon(strip(-0.5, 0.5));
    if (set_.flatStems || s.widths.front() < 1.2) return;
    Vector2 d = (s.points.back() - s.points.front()).normalized();
    double facing = perpendicular(d).dot(lightInTree());  // > 0: the +normal side is lit
    double side = facing >= 0 ? -1 : 1;
    api_.color(ColorKind::Fill, shade(set_.stem, 0.82 - 0.32 * std::abs(facing)));
    polygon(strip(side * 0.06, side * 0.5));
    api_.color(ColorKind::Fill, shade(set_.stem, 1.12 + 0.12 * std::abs(facing)));
    polygon(strip(-side * 0.22, -side * 0.42));
  }

  void leaf(const Leaf& l, double towardsLight) {
    auto& outline = outline_[l.shape];
    if (outline.empty()) outline = leafOutline(l.shape, preview_ ? 3 : 6);
    double factor = set_.flatLeaves ? 1 : 0.8 + 0.32 * towardsLight;
    Color c = set_.leaf;
    if (set_.noiseLeaves) {
      factor *= noise_.between(0.78, 1.2);
      c.g = std::clamp(c.g + noise_.around(0.08), 0.0, 1.0);
      c.r = std::clamp(c.r + noise_.around(0.05), 0.0, 1.0);
    }
    api_.color(ColorKind::Fill, shade(c, factor));
    Vector2 u = Vector2{std::cos(l.angle * kDegrees), std::sin(l.angle * kDegrees)} * l.length;
    Vector2 v = perpendicular(u);
    std::vector<Vector2> points;
    for (Vector2 p : outline) points.push_back(l.base + u * p.x + v * p.y);
    polygon(points);
  }

  void blob(const Blob& b) {
    Vector2 l = lightInTree();
    auto disc = [&](Vector2 centre, double radius, Color c) {
      api_.color(ColorKind::Fill, c);
      Vector2 q = place(centre);
      api_.circle({q.x, q.y, 0}, radius);
    };
    if (set_.flatLeaves) return disc(b.centre, b.radius, set_.leaf);
    disc(b.centre, b.radius, shade(set_.leaf, 0.68));
    disc(b.centre + l * (b.radius * 0.16), b.radius * 0.82, set_.leaf);
    disc(b.centre + l * (b.radius * 0.42), b.radius * 0.34, shade(set_.leaf, 1.22));
  }

  void tier(const std::vector<Vector2>& t) {
    api_.color(ColorKind::Fill, set_.leaf);
    polygon(t);
    if (set_.flatLeaves) return;
    Vector2 l = lightInTree();
    double side = l.x > 0 ? -1 : 1;  // the half away from the light
    Vector2 mid{(t[0].x + t[1].x) / 2, t[0].y};
    api_.color(ColorKind::Fill, shade(set_.leaf, 0.84 - 0.22 * std::abs(l.x)));
    polygon({mid, side > 0 ? t[1] : t[0], t[2]});
  }

  const Settings& set_;
  Vector2 light_, base_;
  Random& noise_;
  RenderAPI& api_;
  bool preview_;
  double cos_, sin_;
  std::array<std::vector<Vector2>, kLeafShapeCount> outline_;
  std::vector<Vector3> points3_;
};

struct Placement {
  Vector2 base;
  double heightFactor;
};

// The trees' bases: along each path from its start, `spacing` apart — wider when the paths
// would hold more than kMaxTrees trees in all (one a path at least) — or the bottom centre of
// the area.
std::vector<Placement> placements(const ModelContext& context, double spacing, Random& random) {
  std::vector<double> lengths;
  for (const auto& path : context.paths) {
    double length = 0;
    for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).length();
    lengths.push_back(length);
  }
  auto trees = [&](double apart) {
    int n = 0;
    for (double length : lengths) n += static_cast<int>(length / apart) + 1;
    return n;
  };
  while (trees(spacing) > std::max<int>(kMaxTrees, static_cast<int>(lengths.size()))) spacing *= 1.1;
  std::vector<Placement> out;
  for (size_t k = 0; k < context.paths.size(); ++k) {
    const auto& path = context.paths[k];
    if (path.empty()) continue;
    int count = static_cast<int>(lengths[k] / spacing) + 1;
    double walked = 0;
    size_t i = 1;
    for (int t = 0; t < count; ++t) {
      double at = t * spacing;
      while (i < path.size() && walked + (path[i] - path[i - 1]).length() < at) walked += (path[i] - path[i - 1]).length(), ++i;
      Vector3 p = path.back();
      if (i < path.size()) {
        double segment = (path[i] - path[i - 1]).length();
        p = segment > 0 ? path[i - 1] + (path[i] - path[i - 1]) * ((at - walked) / segment) : path[i - 1];
      }
      if (t == 0) p = path.front();
      out.push_back({{p.x, p.y}, count == 1 ? 1 : random.between(0.88, 1.12)});
    }
  }
  if (context.paths.empty()) out.push_back({{context.size.x / 2, context.size.y}, 1});
  return out;
}

}  // namespace

const char* treeTypeName(int type) { return kSpecies[std::clamp(type, 0, kTreeTypeCount - 1)].name; }

void TreeModel::run(const ModelParameters& parameters, const ModelContext& context, RenderAPI& api) {
  Settings set = read(parameters);
  const Species& species = kSpecies[set.type];
  uint32_t runSeed = context.random ? static_cast<uint32_t>(context.random() * 4294967296.0) : 0;
  double height = std::min(300 * context.scale, 0.8 * context.size.y);
  Random layout(mix(runSeed, static_cast<uint32_t>(set.seed)));
  std::vector<Placement> trees = placements(context, height * (0.25 + set.arrange / 40), layout);
  Vector2 light = heading(180 + set.light);  // 0: from the left, 90: from above, 180: from the right
  api.color(ColorKind::Stroke, {0, 0, 0, 0});
  for (size_t k = 0; k < trees.size(); ++k) {
    uint32_t tree = static_cast<uint32_t>(k);
    uint32_t shapeSeed = mix(mix(runSeed, static_cast<uint32_t>(set.seed)), tree);
    // Locked leaves keep their randomness whatever randShape says.
    uint32_t leafSeed = mix(mix(runSeed ^ 0x1eaf5eedu, set.leavesLock ? 0x10c4edu : static_cast<uint32_t>(set.seed) + 1), tree);
    Grower grower(species, set, height * trees[k].heightFactor, 0.95 * context.size.y, shapeSeed, leafSeed,
                  context.isPreview);
    Random noise(mix(leafSeed, 0x9015e));
    Painter(set, trees[k].base, light, noise, context.isPreview, api).paint(grower.grow());
  }
}

}  // namespace deco
