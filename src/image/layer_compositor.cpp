#include "image/layer_compositor.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace deco {

namespace {

// Four floats in one SIMD register (GCC/Clang vector extension): a pixel's r, g, b, a.
using Pixel4 = float __attribute__((vector_size(16)));

inline Pixel4 load(const Rgba& p) {
  Pixel4 v;
  std::memcpy(&v, &p, sizeof v);
  return v;
}
inline void store(Rgba& p, Pixel4 v) { std::memcpy(static_cast<void*>(&p), &v, sizeof v); }

// floor for -16 < x < 2^24, without a libm call.
inline int floorAbove16(float x) { return static_cast<int>(x + 16.0f) - 16; }

// Bilinear sample of `image` at (u, v) in its pixel units (texel centres at i + 0.5);
// transparent beyond the edge. Coordinates are clamped to [-2, 2^23], all beyond the edge's
// reach: a span's end pixel may lie a step beyond it, and a step can be huge when the placement
// is tiny.
inline Pixel4 bilinear(const Image& image, float u, float v) {
  constexpr float kFar = 8388608.0f;  // 2^23, beyond Image::kMaxSide
  float fx = std::clamp(u, -2.0f, kFar) - 0.5f, fy = std::clamp(v, -2.0f, kFar) - 0.5f;
  int ix = floorAbove16(fx), iy = floorAbove16(fy);
  float tx = fx - static_cast<float>(ix), ty = fy - static_cast<float>(iy);
  int w = image.width(), h = image.height();
  const Rgba* pixels = reinterpret_cast<const Rgba*>(image.data());
  Pixel4 p00, p10, p01, p11;
  if (static_cast<unsigned>(ix) < static_cast<unsigned>(w - 1) && static_cast<unsigned>(iy) < static_cast<unsigned>(h - 1)) {
    const Rgba* row = pixels + static_cast<ptrdiff_t>(iy) * w + ix;
    p00 = load(row[0]), p10 = load(row[1]), p01 = load(row[w]), p11 = load(row[w + 1]);
  } else {
    auto tap = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < w && y < h ? load(pixels[static_cast<ptrdiff_t>(y) * w + x]) : Pixel4{};
    };
    p00 = tap(ix, iy), p10 = tap(ix + 1, iy), p01 = tap(ix, iy + 1), p11 = tap(ix + 1, iy + 1);
  }
  Pixel4 top = p00 + (p10 - p00) * tx, bottom = p01 + (p11 - p01) * tx;
  return top + (bottom - top) * ty;
}

// The open interval of t where lo < a + b t < hi, intersected into [first, last].
void clipInterval(double a, double b, double lo, double hi, double& first, double& last) {
  if (b == 0) {
    if (!(a > lo && a < hi)) first = 1, last = 0;
    return;
  }
  double t1 = (lo - a) / b, t2 = (hi - a) / b;
  first = std::max(first, std::min(t1, t2));
  last = std::min(last, std::max(t1, t2));
}

}  // namespace

LayerCompositor::LayerCompositor(Image& layer, const std::vector<float>* coverage, uint32_t seed)
    : layer_(&layer), coverage_(coverage), prng_(seed) {
  if (coverage && coverage->size() != static_cast<size_t>(layer.width()) * static_cast<size_t>(layer.height()))
    throw std::invalid_argument("the selection mask has " + std::to_string(coverage->size()) +
                                " values, not one per pixel of the " + std::to_string(layer.width()) + " × " +
                                std::to_string(layer.height()) + " layer");
}

void LayerCompositor::compositeSpan(int x, int y, std::span<const Rgba> source, BlendMode mode) {
  Rgba* d = &layer_->at(x, y);
  const float* c = coverage_ ? coverage_->data() + static_cast<size_t>(y) * static_cast<size_t>(layer_->width()) + x : nullptr;
  size_t n = source.size();
  if (mode == BlendMode::kNormal) {  // source-over: d = s + (1 - as) d
    for (size_t i = 0; i < n; ++i) {
      Pixel4 s = load(source[i]);
      if (c) s *= c[i];
      if (!(s[3] > 0)) continue;
      store(d[i], s + load(d[i]) * (1 - s[3]));
    }
    return;
  }
  bool dissolve = mode == BlendMode::kDissolve;
  for (size_t i = 0; i < n; ++i) {
    Rgba s = source[i];
    if (c) s = {s.r * c[i], s.g * c[i], s.b * c[i], s.a * c[i]};
    if (!(s.a > 0)) continue;
    d[i] = blendPixel(mode, d[i], s, dissolve ? prng_.nextDouble() : 0.0);
  }
}

void LayerCompositor::placeImage(MipPyramid& image, const Placement& placement) {
  const Affine2& m = placement.imageToLayer;
  auto inv = m.inverse();
  if (!inv) return;
  // Image pixels per layer pixel, and the pyramid levels to sample: a level's texel coordinate
  // is (u - offset) / size for image coordinate u.
  double rho = std::max(std::hypot(inv->xx, inv->yx), std::hypot(inv->xy, inv->yy));
  int last = image.levelCount() - 1;
  int k0 = 0, k1 = 0;
  float mix = 0;   // weight of level k1
  float gain = 1;  // below 1 beyond the pyramid
  double size0 = 1, size1 = 1, offset = 0;
  if (rho > 2) {
    double level = std::log2(rho / 2);
    if (level <= last) {
      k0 = static_cast<int>(std::floor(level));
      k1 = std::min(k0 + 1, last);
      mix = k1 > k0 ? static_cast<float>(level - k0) : 0.0f;
      if (mix == 0) k1 = k0;
      size0 = std::ldexp(1.0, k0), size1 = std::ldexp(1.0, k1);
    } else {
      // Smaller than the last (1 × 1) level serves: that texel, grown about its centre to one
      // layer pixel (where bilinear weights sum to 1 whatever the phase), its alpha scaled by
      // the area it grew by — a soft dot of the image's mean colour carrying exactly the
      // image's coverage, not an aliased hit or miss.
      k0 = k1 = last;
      double texel = std::ldexp(1.0, last), growth = rho / texel;
      size0 = size1 = texel * growth;
      offset = 0.5 * texel - 0.5 * size0;
      gain = static_cast<float>(1 / (growth * growth));
    }
  }
  const Image& fine = image.level(k0);
  const Image& coarse = image.level(k1);
  // The image's reach in image pixels: the coarser level's extent, plus the half texel its
  // bilinear filter spreads beyond it.
  double lowU = offset - 0.5 * size1, highU = offset + (coarse.width() + 0.5) * size1;
  double lowV = offset - 0.5 * size1, highV = offset + (coarse.height() + 0.5) * size1;
  // Bounding box of the reach in the layer, clipped.
  double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
  for (double cu : {lowU, highU})
    for (double cv : {lowV, highV}) {
      double x = m.xx * cu + m.xy * cv + m.x0, y = m.yx * cu + m.yy * cv + m.y0;
      minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
  int x0 = static_cast<int>(std::max(0.0, std::floor(minX)));
  int y0 = static_cast<int>(std::max(0.0, std::floor(minY)));
  int x1 = static_cast<int>(std::min<double>(layer_->width(), std::ceil(maxX)));
  int y1 = static_cast<int>(std::min<double>(layer_->height(), std::ceil(maxY)));
  if (x0 >= x1 || y0 >= y1) return;

  double fineInv = 1 / size0, coarseInv = 1 / size1;
  const Tint& tint = placement.tint;
  bool tinted = !tint.isIdentity(), dissolveTint = tint.mode == BlendMode::kDissolve;
  scratch_.resize(static_cast<size_t>(x1 - x0));
  for (int y = y0; y < y1; ++y) {
    // Image coordinates of the pixel centre (x + 0.5, y + 0.5): (u, v) = start + x * step.
    double cy = y + 0.5;
    double u0 = inv->xx * 0.5 + inv->xy * cy + inv->x0, v0 = inv->yx * 0.5 + inv->yy * cy + inv->y0;
    double first = x0, lastX = x1 - 1;
    clipInterval(u0, inv->xx, lowU, highU, first, lastX);
    clipInterval(v0, inv->yx, lowV, highV, first, lastX);
    if (!(first <= lastX)) continue;
    int from = std::max(x0, static_cast<int>(std::floor(first))), to = std::min(x1 - 1, static_cast<int>(std::ceil(lastX)));
    if (from > to) continue;
    size_t n = static_cast<size_t>(to - from + 1);
    // The span's start in each sampled level's texels, and the step per layer pixel.
    double us = u0 + inv->xx * from - offset, vs = v0 + inv->yx * from - offset;
    float fu = static_cast<float>(us * fineInv), fv = static_cast<float>(vs * fineInv);
    float fdu = static_cast<float>(inv->xx * fineInv), fdv = static_cast<float>(inv->yx * fineInv);
    float cu = static_cast<float>(us * coarseInv), cv = static_cast<float>(vs * coarseInv);
    float cdu = static_cast<float>(inv->xx * coarseInv), cdv = static_cast<float>(inv->yx * coarseInv);
    for (size_t i = 0; i < n; ++i) {
      float t = static_cast<float>(i);
      Pixel4 s = bilinear(fine, fu + fdu * t, fv + fdv * t);
      if (mix > 0) s += (bilinear(coarse, cu + cdu * t, cv + cdv * t) - s) * mix;
      store(scratch_[i], s * gain);
      if (tinted && s[3] > 0) scratch_[i] = tintPixel(tint, scratch_[i], dissolveTint ? prng_.nextDouble() : 0.0);
    }
    compositeSpan(from, y, std::span<const Rgba>(scratch_.data(), n), placement.mode);
  }
}

}  // namespace deco
