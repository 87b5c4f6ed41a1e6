#include "image/tint.h"

#include "core/prng.h"

namespace deco {

Rgba tintPixel(const Tint& tint, Rgba p, double draw) {
  if (p.a <= 0 || tint.alpha <= 0) return p;
  const Rgb& t = tint.color;
  float at = tint.alpha;
  switch (tint.mode) {
    case BlendMode::kMultiply: {  // linear in C, so it works on premultiplied colour directly
      float keep = 1 - at;
      return {p.r * (keep + at * t.r), p.g * (keep + at * t.g), p.b * (keep + at * t.b), p.a};
    }
    case BlendMode::kNormal: {
      float keep = 1 - at;
      return {keep * p.r + at * t.r * p.a, keep * p.g + at * t.g * p.a, keep * p.b + at * t.b * p.a, p.a};
    }
    case BlendMode::kDissolve:
      return draw < at ? Rgba{t.r * p.a, t.g * p.a, t.b * p.a, p.a} : p;
    default: {
      float toStraight = 1 / p.a;
      Rgb c{p.r * toStraight, p.g * toStraight, p.b * toStraight};
      Rgb b = blendColor(tint.mode, c, t);
      float keep = 1 - at;
      return {(keep * c.r + at * b.r) * p.a, (keep * c.g + at * b.g) * p.a, (keep * c.b + at * b.b) * p.a, p.a};
    }
  }
}

Image tintImage(const Image& image, const Tint& tint, uint32_t seed) {
  Image out = image;
  if (tint.isIdentity()) return out;
  Prng prng(seed);
  bool dissolve = tint.mode == BlendMode::kDissolve;
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) out.at(x, y) = tintPixel(tint, out.at(x, y), dissolve ? prng.nextDouble() : 0.0);
  return out;
}

}  // namespace deco
