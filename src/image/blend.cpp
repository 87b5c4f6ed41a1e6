#include "image/blend.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/prng.h"

namespace deco {
namespace {

struct BlendModeNames {
  BlendMode mode;
  std::string_view constant, name;
};

constexpr std::array<BlendModeNames, kBlendModeCount> kNames{{
    {BlendMode::kNormal, "kpsBlendNormal", "normal"},
    {BlendMode::kDarken, "kpsBlendDarken", "darken"},
    {BlendMode::kLighten, "kpsBlendLighten", "lighten"},
    {BlendMode::kHue, "kpsBlendHue", "hue"},
    {BlendMode::kSaturation, "kpsBlendSaturation", "saturation"},
    {BlendMode::kColor, "kpsBlendColor", "color"},
    {BlendMode::kLuminosity, "kpsBlendLuminosity", "luminosity"},
    {BlendMode::kMultiply, "kpsBlendMultiply", "multiply"},
    {BlendMode::kScreen, "kpsBlendScreen", "screen"},
    {BlendMode::kDissolve, "kpsBlendDissolve", "dissolve"},
    {BlendMode::kOverlay, "kpsBlendOverlay", "overlay"},
    {BlendMode::kHardLight, "kpsBlendHardLight", "hard-light"},
    {BlendMode::kSoftLight, "kpsBlendSoftLight", "soft-light"},
    {BlendMode::kDifference, "kpsBlendDifference", "difference"},
    {BlendMode::kExclusion, "kpsBlendExclusion", "exclusion"},
    {BlendMode::kColorDodge, "kpsBlendColorDodge", "color-dodge"},
    {BlendMode::kColorBurn, "kpsBlendColorBurn", "color-burn"},
    {BlendMode::kLinearDodge, "kpsBlendLinearDodge", "linear-dodge"},
    {BlendMode::kLinearBurn, "kpsBlendLinearBurn", "linear-burn"},
    {BlendMode::kLinearLight, "kpsBlendLinearLight", "linear-light"},
    {BlendMode::kVividLight, "kpsBlendVividLight", "vivid-light"},
    {BlendMode::kPinLight, "kpsBlendPinLight", "pin-light"},
    {BlendMode::kHardMix, "kpsBlendHardMix", "hard-mix"},
    {BlendMode::kLighterColor, "kpsBlendLighterColor", "lighter-color"},
    {BlendMode::kDarkerColor, "kpsBlendDarkerColor", "darker-color"},
    {BlendMode::kSubtraction, "kpsBlendSubtraction", "subtract"},
    {BlendMode::kDivide, "kpsBlendDivide", "divide"},
}};

const BlendModeNames& namesOf(BlendMode mode) { return kNames[static_cast<size_t>(mode)]; }

// --- Separable modes: one channel, cb backdrop, cs source, both unpremultiplied in [0, 1]. ---

float multiply(float cb, float cs) { return cb * cs; }
float screen(float cb, float cs) { return cb + cs - cb * cs; }
float hardLight(float cb, float cs) { return cs <= 0.5f ? multiply(cb, 2 * cs) : screen(cb, 2 * cs - 1); }
// W3C: 0 stays 0, a white source gives white, else cb / (1 - cs) capped at 1.
float colorDodge(float cb, float cs) {
  if (cb == 0) return 0;
  if (cs >= 1) return 1;
  return std::min(1.0f, cb / (1 - cs));
}
// W3C: white stays white, a black source gives black, else 1 - (1 - cb) / cs floored at 0.
float colorBurn(float cb, float cs) {
  if (cb >= 1) return 1;
  if (cs <= 0) return 0;
  return 1 - std::min(1.0f, (1 - cb) / cs);
}
float softLight(float cb, float cs) {
  if (cs <= 0.5f) return cb - (1 - 2 * cs) * cb * (1 - cb);
  float d = cb <= 0.25f ? ((16 * cb - 12) * cb + 4) * cb : std::sqrt(cb);
  return cb + (2 * cs - 1) * (d - cb);
}
// Photoshop: Linear Light = Linear Burn below half, Linear Dodge above: cb + 2 cs - 1, clamped.
float linearLight(float cb, float cs) { return std::clamp(cb + 2 * cs - 1, 0.0f, 1.0f); }
// Photoshop: Vivid Light = Color Burn with 2 cs below half, Color Dodge with 2 cs - 1 above.
float vividLight(float cb, float cs) { return cs <= 0.5f ? colorBurn(cb, 2 * cs) : colorDodge(cb, 2 * cs - 1); }
// Photoshop: Pin Light = Darken with 2 cs below half, Lighten with 2 cs - 1 above.
float pinLight(float cb, float cs) { return cs <= 0.5f ? std::min(cb, 2 * cs) : std::max(cb, 2 * cs - 1); }
// Photoshop: Hard Mix thresholds the sum: 1 where cb + cs >= 1, else 0.
float hardMix(float cb, float cs) { return cb + cs >= 1 ? 1.0f : 0.0f; }
// Photoshop: Divide = cb / cs capped at 1; dividing by a black source gives white, except that a
// black backdrop stays black (0 / 0 = 0).
float divide(float cb, float cs) {
  if (cs <= 0) return cb > 0 ? 1.0f : 0.0f;
  return std::min(1.0f, cb / cs);
}

float blendChannel(BlendMode mode, float cb, float cs) {
  switch (mode) {
    case BlendMode::kMultiply: return multiply(cb, cs);
    case BlendMode::kScreen: return screen(cb, cs);
    case BlendMode::kOverlay: return hardLight(cs, cb);  // W3C: HardLight with the arguments swapped
    case BlendMode::kDarken: return std::min(cb, cs);
    case BlendMode::kLighten: return std::max(cb, cs);
    case BlendMode::kColorDodge: return colorDodge(cb, cs);
    case BlendMode::kColorBurn: return colorBurn(cb, cs);
    case BlendMode::kHardLight: return hardLight(cb, cs);
    case BlendMode::kSoftLight: return softLight(cb, cs);
    case BlendMode::kDifference: return std::abs(cb - cs);
    case BlendMode::kExclusion: return cb + cs - 2 * cb * cs;
    case BlendMode::kLinearDodge: return std::min(1.0f, cb + cs);  // Photoshop: "Add", capped
    case BlendMode::kLinearBurn: return std::max(0.0f, cb + cs - 1);
    case BlendMode::kLinearLight: return linearLight(cb, cs);
    case BlendMode::kVividLight: return vividLight(cb, cs);
    case BlendMode::kPinLight: return pinLight(cb, cs);
    case BlendMode::kHardMix: return hardMix(cb, cs);
    case BlendMode::kSubtraction: return std::max(0.0f, cb - cs);  // Photoshop: cb - cs, floored at 0
    case BlendMode::kDivide: return divide(cb, cs);
    default: return cs;  // normal, dissolve
  }
}

// --- Non-separable modes (W3C section 5.8): Lum, ClipColor, SetLum, Sat, SetSat. ---

float lum(Rgb c) { return 0.3f * c.r + 0.59f * c.g + 0.11f * c.b; }
float minOf(Rgb c) { return std::min({c.r, c.g, c.b}); }
float maxOf(Rgb c) { return std::max({c.r, c.g, c.b}); }

Rgb clipColor(Rgb c) {
  float l = lum(c), n = minOf(c), x = maxOf(c);
  auto each = [&](auto f) { return Rgb{f(c.r), f(c.g), f(c.b)}; };
  if (n < 0) c = each([&](float v) { return l + (v - l) * l / (l - n); });
  if (x > 1) c = each([&](float v) { return l + (v - l) * (1 - l) / (x - l); });
  return each([](float v) { return std::clamp(v, 0.0f, 1.0f); });  // rounding residue only
}

Rgb setLum(Rgb c, float l) {
  float d = l - lum(c);
  return clipColor({c.r + d, c.g + d, c.b + d});
}

float sat(Rgb c) { return maxOf(c) - minOf(c); }

// Cmin → 0, Cmax → s, Cmid scaled in between; a grey stays black.
Rgb setSat(Rgb c, float s) {
  float n = minOf(c), range = maxOf(c) - n;
  if (range <= 0) return {0, 0, 0};
  auto scaled = [&](float v) { return (v - n) * s / range; };
  return {scaled(c.r), scaled(c.g), scaled(c.b)};
}

}  // namespace

std::string_view blendModeConstantName(BlendMode mode) { return namesOf(mode).constant; }
std::string_view blendModeName(BlendMode mode) { return namesOf(mode).name; }

std::optional<BlendMode> findBlendMode(std::string_view name) {
  for (const auto& entry : kNames)
    if (entry.constant == name || entry.name == name) return entry.mode;
  return std::nullopt;
}

BlendMode parseBlendMode(std::string_view name) {
  if (auto mode = findBlendMode(name)) return *mode;
  std::string known;
  for (const auto& entry : kNames) known += (known.empty() ? "" : ", ") + std::string(entry.name);
  throw std::invalid_argument("unknown blend mode " + std::string(name) + " (one of: " + known + ")");
}

Rgb blendColor(BlendMode mode, Rgb cb, Rgb cs) {
  switch (mode) {
    case BlendMode::kHue: return setLum(setSat(cs, sat(cb)), lum(cb));
    case BlendMode::kSaturation: return setLum(setSat(cb, sat(cs)), lum(cb));
    case BlendMode::kColor: return setLum(cs, lum(cb));
    case BlendMode::kLuminosity: return setLum(cb, lum(cs));
    // Photoshop: the whole colour of the lighter (darker) of the two by W3C luminosity; a tie
    // keeps the backdrop.
    case BlendMode::kLighterColor: return lum(cs) > lum(cb) ? cs : cb;
    case BlendMode::kDarkerColor: return lum(cs) < lum(cb) ? cs : cb;
    default:
      return {blendChannel(mode, cb.r, cs.r), blendChannel(mode, cb.g, cs.g), blendChannel(mode, cb.b, cs.b)};
  }
}

Rgba blendPixel(BlendMode mode, Rgba backdrop, Rgba source, double dissolveDraw) {
  if (mode == BlendMode::kDissolve) {
    if (!(dissolveDraw < source.a)) return backdrop;
    float inverse = 1.0f / source.a;
    return {source.r * inverse, source.g * inverse, source.b * inverse, 1.0f};
  }
  float as = source.a, ab = backdrop.a;
  if (as <= 0) return backdrop;
  if (mode == BlendMode::kNormal) {  // the general formula with B = Cs: co = cs + (1 - as) cb
    float keep = 1 - as;
    return {source.r + keep * backdrop.r, source.g + keep * backdrop.g, source.b + keep * backdrop.b, as + keep * ab};
  }
  float toStraightS = 1.0f / as, toStraightB = ab > 0 ? 1.0f / ab : 0.0f;
  Rgb cs{source.r * toStraightS, source.g * toStraightS, source.b * toStraightS};
  Rgb cb{backdrop.r * toStraightB, backdrop.g * toStraightB, backdrop.b * toStraightB};
  Rgb mixed = blendColor(mode, cb, cs);
  // co = as * ((1 - ab) * Cs + ab * B) + (1 - as) * cb, with as * Cs = the premultiplied source.
  auto channel = [&](float sourcePremultiplied, float backdropPremultiplied, float blended) {
    return (1 - ab) * sourcePremultiplied + as * ab * blended + (1 - as) * backdropPremultiplied;
  };
  return {channel(source.r, backdrop.r, mixed.r), channel(source.g, backdrop.g, mixed.g),
          channel(source.b, backdrop.b, mixed.b), as + ab * (1 - as)};
}

void blendImage(Image& destination, const Image& source, int offsetX, int offsetY, BlendMode mode, float opacity,
                uint32_t dissolveSeed) {
  if (!(opacity >= 0 && opacity <= 1))
    throw std::invalid_argument("blend opacity " + std::to_string(opacity) + " is outside [0, 1]");
  // The clipped rectangle in source coordinates, computed in 64 bits so far offsets cannot overflow.
  auto clip = [](int64_t offset, int sourceSide, int destinationSide, int64_t& first, int64_t& last) {
    first = std::max<int64_t>(0, -offset);
    last = std::min<int64_t>(sourceSide, destinationSide - offset);
  };
  int64_t x0, x1, y0, y1;
  clip(offsetX, source.width(), destination.width(), x0, x1);
  clip(offsetY, source.height(), destination.height(), y0, y1);
  Prng prng(dissolveSeed);
  bool dissolve = mode == BlendMode::kDissolve;
  for (int64_t y = y0; y < y1; ++y)
    for (int64_t x = x0; x < x1; ++x) {
      Rgba s = source.at(static_cast<int>(x), static_cast<int>(y));
      s = {s.r * opacity, s.g * opacity, s.b * opacity, s.a * opacity};
      Rgba& d = destination.at(static_cast<int>(x + offsetX), static_cast<int>(y + offsetY));
      d = blendPixel(mode, d, s, dissolve ? prng.nextDouble() : 0.0);
    }
}

}  // namespace deco
