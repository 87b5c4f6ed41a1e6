#include "image/layer_compositor.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>
#include <stdexcept>
#include <string>

#include "image/pixel4.h"

namespace deco {

namespace {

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
    p00 = loadPixel(row[0]), p10 = loadPixel(row[1]), p01 = loadPixel(row[w]), p11 = loadPixel(row[w + 1]);
  } else {
    auto tap = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < w && y < h ? loadPixel(pixels[static_cast<ptrdiff_t>(y) * w + x]) : Pixel4{};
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

// A rectangle of image coordinates, open: lowU < u < highU, lowV < v < highV.
struct Reach {
  double lowU, highU, lowV, highV;
};
// Layer pixels x0 … x1 - 1 × y0 … y1 - 1.
struct PixelBox {
  int x0, y0, x1, y1;
};

// The bounding box in the layer of `reach` mapped by `m`, clipped to the layer.
PixelBox layerBox(const Affine2& m, const Reach& reach, int width, int height) {
  double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
  for (double cu : {reach.lowU, reach.highU})
    for (double cv : {reach.lowV, reach.highV}) {
      double x = m.xx * cu + m.xy * cv + m.x0, y = m.yx * cu + m.yy * cv + m.y0;
      minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
  return {static_cast<int>(std::max(0.0, std::floor(minX))), static_cast<int>(std::max(0.0, std::floor(minY))),
          static_cast<int>(std::min<double>(width, std::ceil(maxX))), static_cast<int>(std::min<double>(height, std::ceil(maxY)))};
}

// The pixels first … last of a row within `box` whose centres map into `reach` (the row's first
// centre maps to (u0, v0), each next one a step of (inv.xx, inv.yx) further); nullopt if none.
std::optional<std::pair<int, int>> rowSpan(double u0, double v0, const Affine2& inv, const Reach& reach, const PixelBox& box) {
  double first = box.x0, last = box.x1 - 1;
  clipInterval(u0, inv.xx, reach.lowU, reach.highU, first, last);
  clipInterval(v0, inv.yx, reach.lowV, reach.highV, first, last);
  if (!(first <= last)) return std::nullopt;
  int from = std::max(box.x0, static_cast<int>(std::floor(first))), to = std::min(box.x1 - 1, static_cast<int>(std::ceil(last)));
  if (from > to) return std::nullopt;
  return std::pair{from, to};
}

// How a placement samples its image: the pyramid levels and their mix, and which layer pixels it
// reaches (the header says how each is chosen).
struct Sampling {
  Affine2 inv;           // layer pixel space → image pixel space
  const Image* fine = nullptr;    // level k0
  const Image* coarse = nullptr;  // level k1
  float mix = 0;         // weight of level k1
  float gain = 1;        // below 1 beyond the pyramid
  double size0 = 1, size1 = 1, offset = 0;  // a level's texel coordinate is (u - offset) / size
  Reach extent, visible;
  PixelBox whole, seen;
};

std::optional<Sampling> samplingOf(MipPyramid& image, const Placement& placement, int width, int height) {
  const Affine2& m = placement.imageToLayer;
  auto inv = m.inverse();
  if (!inv) return std::nullopt;
  Sampling s;
  s.inv = *inv;
  // Image pixels per layer pixel, and the pyramid levels to sample.
  double rho = std::max(std::hypot(inv->xx, inv->yx), std::hypot(inv->xy, inv->yy));
  int last = image.levelCount() - 1;
  int k0 = 0, k1 = 0;
  if (rho > 2) {
    double level = std::log2(rho / 2);
    if (level <= last) {
      k0 = static_cast<int>(std::floor(level));
      k1 = std::min(k0 + 1, last);
      s.mix = k1 > k0 ? static_cast<float>(level - k0) : 0.0f;
      if (s.mix == 0) k1 = k0;
      s.size0 = std::ldexp(1.0, k0), s.size1 = std::ldexp(1.0, k1);
    } else {
      // Smaller than the last (1 × 1) level serves: that texel, grown about its centre to one
      // layer pixel (where bilinear weights sum to 1 whatever the phase), its alpha scaled by
      // the area it grew by — a soft dot of the image's mean colour carrying exactly the
      // image's coverage, not an aliased hit or miss.
      k0 = k1 = last;
      double texel = std::ldexp(1.0, last), growth = rho / texel;
      s.size0 = s.size1 = texel * growth;
      s.offset = 0.5 * texel - 0.5 * s.size0;
      s.gain = static_cast<float>(1 / (growth * growth));
    }
  }
  s.fine = &image.level(k0);
  s.coarse = &image.level(k1);
  // The image's extent in image pixels: the coarser level's, plus the half texel its bilinear
  // filter spreads beyond it. Each row's samples are counted from where the row enters it.
  double offset = s.offset;
  s.extent = {offset - 0.5 * s.size1, offset + (s.coarse->width() + 0.5) * s.size1, offset - 0.5 * s.size1,
              offset + (s.coarse->height() + 0.5) * s.size1};
  // What of it can be seen: each sampled level's visible texels grown by one texel within the
  // level, plus the half texel. A pixel outside samples only transparent texels (exactly 0,
  // whatever the rounding of its coordinates; such a pixel would change nothing), so only the
  // pixels inside are sampled and composited.
  Reach& visible = s.visible;
  visible = {INFINITY, -INFINITY, INFINITY, -INFINITY};
  auto see = [&](int k, const Image& level, double size) {
    const TexelBox& box = image.visibleTexels(k);
    if (box.empty()) return;
    visible.lowU = std::min(visible.lowU, offset + (std::max(box.x0 - 1, 0) - 0.5) * size);
    visible.highU = std::max(visible.highU, offset + (std::min(box.x1 + 1, level.width() - 1) + 1.5) * size);
    visible.lowV = std::min(visible.lowV, offset + (std::max(box.y0 - 1, 0) - 0.5) * size);
    visible.highV = std::max(visible.highV, offset + (std::min(box.y1 + 1, level.height() - 1) + 1.5) * size);
  };
  see(k0, *s.fine, s.size0);
  if (s.mix > 0) see(k1, *s.coarse, s.size1);
  if (!(visible.lowU < visible.highU)) return std::nullopt;  // a transparent image
  s.whole = layerBox(m, s.extent, width, height);
  s.seen = layerBox(m, visible, width, height);
  if (s.seen.x0 >= s.seen.x1 || s.seen.y0 >= s.seen.y1) return std::nullopt;
  return s;
}

}  // namespace

RowRange rowsPlaced(MipPyramid& image, const Placement& placement, int width, int height) {
  std::optional<Sampling> s = samplingOf(image, placement, width, height);
  return s ? RowRange{s->seen.y0, s->seen.y1} : RowRange{};
}

LayerCompositor::LayerCompositor(Image& layer, const std::vector<float>* coverage, uint32_t seed)
    : LayerCompositor(LayerRows{&layer.at(0, 0), layer.width(), layer.height(), 0, layer.height()}, coverage, seed) {}

LayerCompositor::LayerCompositor(LayerRows rows, const std::vector<float>* coverage, uint32_t seed)
    : rows_(rows), coverage_(coverage), prng_(seed) {
  if (coverage && coverage->size() != static_cast<size_t>(rows.width) * static_cast<size_t>(rows.height))
    throw std::invalid_argument("the selection mask has " + std::to_string(coverage->size()) +
                                " values, not one per pixel of the " + std::to_string(rows.width) + " × " +
                                std::to_string(rows.height) + " layer");
}

void LayerCompositor::compositeSpan(int x, int y, std::span<const Rgba> source, BlendMode mode) {
  Rgba* d = rows_.pixels + static_cast<ptrdiff_t>(y - rows_.top) * rows_.width + x;
  const float* c = coverage_ ? coverage_->data() + static_cast<size_t>(y) * static_cast<size_t>(rows_.width) + x : nullptr;
  size_t n = source.size();
  if (mode == BlendMode::kNormal) {  // source-over: d = s + (1 - as) d
    for (size_t i = 0; i < n; ++i) {
      Pixel4 s = loadPixel(source[i]);
      if (c) s *= c[i];
      if (!(s[3] > 0)) continue;
      storePixel(d[i], s + loadPixel(d[i]) * (1 - s[3]));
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
  std::optional<Sampling> sampling = samplingOf(image, placement, rows_.width, rows_.height);
  if (!sampling) return;
  const Sampling& s = *sampling;
  const Affine2* inv = &s.inv;
  const Image& fine = *s.fine;
  const Image& coarse = *s.coarse;
  float mix = s.mix, gain = s.gain;
  double fineInv = 1 / s.size0, coarseInv = 1 / s.size1, offset = s.offset;
  const Tint& tint = placement.tint;
  bool tinted = !tint.isIdentity(), dissolveTint = tint.mode == BlendMode::kDissolve;
  scratch_.resize(static_cast<size_t>(s.seen.x1 - s.seen.x0));
  for (int y = std::max(s.seen.y0, rows_.top), y1 = std::min(s.seen.y1, rows_.top + rows_.count); y < y1; ++y) {
    // Image coordinates of the pixel centre (x + 0.5, y + 0.5): (u, v) = start + x * step.
    double cy = y + 0.5;
    double u0 = inv->xx * 0.5 + inv->xy * cy + inv->x0, v0 = inv->yx * 0.5 + inv->yy * cy + inv->y0;
    auto span = rowSpan(u0, v0, *inv, s.extent, s.whole);
    if (!span) continue;
    auto [from, to] = *span;  // where the row's samples are counted from
    auto seenSpan = rowSpan(u0, v0, *inv, s.visible, s.seen);
    if (!seenSpan) continue;
    int begin = std::max(from, seenSpan->first), end = std::min(to, seenSpan->second);
    if (begin > end) continue;
    size_t skip = static_cast<size_t>(begin - from), n = static_cast<size_t>(end - begin + 1);
    // The span's start in each sampled level's texels, and the step per layer pixel.
    double us = u0 + inv->xx * from - offset, vs = v0 + inv->yx * from - offset;
    float fu = static_cast<float>(us * fineInv), fv = static_cast<float>(vs * fineInv);
    float fdu = static_cast<float>(inv->xx * fineInv), fdv = static_cast<float>(inv->yx * fineInv);
    float cu = static_cast<float>(us * coarseInv), cv = static_cast<float>(vs * coarseInv);
    float cdu = static_cast<float>(inv->xx * coarseInv), cdv = static_cast<float>(inv->yx * coarseInv);
    for (size_t i = 0; i < n; ++i) {
      float t = static_cast<float>(i + skip);
      Pixel4 sample = bilinear(fine, fu + fdu * t, fv + fdv * t);
      if (mix > 0) sample += (bilinear(coarse, cu + cdu * t, cv + cdv * t) - sample) * mix;
      storePixel(scratch_[i], sample * gain);
      if (tinted && sample[3] > 0) scratch_[i] = tintPixel(tint, scratch_[i], dissolveTint ? prng_.nextDouble() : 0.0);
    }
    compositeSpan(begin, y, std::span<const Rgba>(scratch_.data(), n), placement.mode);
  }
}

}  // namespace deco
