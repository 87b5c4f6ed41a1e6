#include "models/leaf_shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deco {
namespace {

// A blade as a half-width profile along its midrib (t from 0 at the stalk to 1 at the tip), or
// as a radius around a centre on the midrib (palmate, fan and petal shapes).
enum class Outline { Profile, Polar };

struct LeafShape {
  const char* name;
  Outline outline;
  double width;      // the blade's largest half-width (Profile), or its radius (Polar), in lengths
  double widest;     // where along the midrib the blade is widest (Profile: 0…1)
  double sharpness;  // >1 narrows the tip and the base (Profile); the depth of the sinuses (Polar)
  int lobes;         // rounded lobes on each side (Profile) or around (Polar)
  double lobeDepth;  // 0…1
  int teeth;         // saw teeth along each edge (Profile)
  double spread;     // Polar: the angle the blade covers, degrees (360: all round)
};

// Photoshop's 26 entries, in the order of its list.
constexpr LeafShape kShapes[kLeafShapeCount] = {
    {"oak", Outline::Profile, 0.30, 0.55, 1.0, 4, 0.45, 0, 0},
    {"maple", Outline::Polar, 0.50, 0, 0.55, 5, 0.60, 0, 300},
    {"poplar", Outline::Profile, 0.42, 0.30, 1.1, 0, 0, 14, 0},
    {"pepper", Outline::Profile, 0.14, 0.45, 1.2, 0, 0, 0, 0},
    {"ash", Outline::Profile, 0.20, 0.45, 1.3, 0, 0, 10, 0},
    {"willow", Outline::Profile, 0.08, 0.40, 1.2, 0, 0, 0, 0},
    {"robinia", Outline::Profile, 0.26, 0.50, 0.7, 0, 0, 0, 0},
    {"sakura", Outline::Polar, 0.50, 0, 0.35, 5, 0.35, 0, 360},
    {"ficus", Outline::Profile, 0.28, 0.55, 0.9, 0, 0, 0, 0},
    {"round", Outline::Profile, 0.46, 0.50, 0.6, 0, 0, 0, 0},
    {"palm leaflet", Outline::Profile, 0.06, 0.30, 1.0, 0, 0, 0, 0},
    {"cedar needles", Outline::Polar, 0.50, 0, 0.55, 9, 0.60, 0, 170},
    {"bamboo", Outline::Profile, 0.11, 0.30, 1.4, 0, 0, 0, 0},
    {"cypress scales", Outline::Profile, 0.30, 0.45, 0.6, 4, 0.30, 0, 0},
    {"elm", Outline::Profile, 0.30, 0.40, 1.1, 0, 0, 18, 0},
    {"heart", Outline::Polar, 0.50, 0, 0.0, 1, 0.0, 0, 360},
    {"zelkova", Outline::Profile, 0.24, 0.40, 1.2, 0, 0, 9, 0},
    {"ginkgo", Outline::Polar, 0.55, 0, 0.25, 2, 0.25, 0, 120},
    {"birch", Outline::Profile, 0.36, 0.25, 1.5, 0, 0, 12, 0},
    {"lanceolate", Outline::Profile, 0.16, 0.35, 1.0, 0, 0, 0, 0},
    {"elliptic", Outline::Profile, 0.32, 0.50, 1.0, 0, 0, 0, 0},
    {"star", Outline::Polar, 0.50, 0, 0.75, 5, 0.75, 0, 360},
    {"trifoliate", Outline::Polar, 0.50, 0, 0.60, 3, 0.70, 0, 240},
    {"holly", Outline::Profile, 0.30, 0.50, 0.8, 4, 0.35, 0, 0},
    {"drop", Outline::Profile, 0.34, 0.70, 0.8, 0, 0, 0, 0},
    {"blossom", Outline::Polar, 0.50, 0, 0.60, 5, 0.55, 0, 360},
};

// Half-width at t: a sine bump moved so that it peaks at `widest`, sharpened, lobed and toothed.
double halfWidth(const LeafShape& s, double t) {
  double exponent = std::log(0.5) / std::log(s.widest);
  double bump = std::sin(std::numbers::pi * std::pow(t, exponent));
  double w = s.width * std::pow(std::max(bump, 0.0), s.sharpness);
  if (s.lobes > 0) w *= 1 - s.lobeDepth * (0.5 - 0.5 * std::cos(2 * std::numbers::pi * (s.lobes * t + 0.5)));
  if (s.teeth > 0) {
    double phase = s.teeth * t - std::floor(s.teeth * t);
    w *= 1 - 0.12 * phase;
  }
  return w;
}

std::vector<Vector2> profileOutline(const LeafShape& s, int detail) {
  std::vector<Vector2> upper, out;
  int n = std::max(detail, 4) * (s.lobes > 0 || s.teeth > 0 ? 2 : 1);
  for (int i = 0; i <= n; ++i) {
    double t = double(i) / n;
    upper.push_back({t, -halfWidth(s, t)});
  }
  out = upper;
  for (int i = n - 1; i >= 1; --i) out.push_back({upper[i].x, -upper[i].y});
  return out;
}

// Around the centre (0.5, 0), the angle 0 pointing at the tip: `lobes` peaks spread evenly over
// `spread` degrees, the radius falling to (1 - sharpness) of the full one between them; a
// partial spread leaves a notch at the stalk. The heart (no lobes' depth) is a cardioid whose
// cusp is the stalk end at (0, 0).
std::vector<Vector2> polarOutline(const LeafShape& s, int detail) {
  std::vector<Vector2> out;
  int n = std::max(detail, 4) * std::max(s.lobes, 3);
  double spread = s.spread * std::numbers::pi / 180;
  for (int i = 0; i < n; ++i) {
    double u = (i + 0.5) / n;
    double a = -spread / 2 + spread * u;
    if (s.lobeDepth == 0) {
      double r = std::pow(0.5 * (1 + std::cos(a)), 0.8);
      out.push_back({r * std::cos(a), 0.62 * r * std::sin(a)});
      continue;
    }
    double lobe = 0.5 + 0.5 * std::cos(2 * std::numbers::pi * (u * s.lobes - 0.5));
    double r = s.width * ((1 - s.sharpness) + s.sharpness * lobe * lobe);
    out.push_back({0.5 + r * std::cos(a), r * std::sin(a)});
  }
  if (s.spread < 360) out.push_back({0.45, 0});
  return out;
}

}  // namespace

const char* leafShapeName(int shape) { return kShapes[std::clamp(shape, 0, kLeafShapeCount - 1)].name; }

std::vector<Vector2> leafOutline(int shape, int detail) {
  const LeafShape& s = kShapes[std::clamp(shape, 0, kLeafShapeCount - 1)];
  return s.outline == Outline::Profile ? profileOutline(s, detail) : polarOutline(s, detail);
}

}  // namespace deco
