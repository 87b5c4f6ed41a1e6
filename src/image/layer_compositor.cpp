#include "image/layer_compositor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace deco {

namespace {

// Bilinear sample of `image` at (u, v) in its pixel units; transparent beyond the edge.
inline Rgba bilinear(const Image& image, double u, double v) {
  double fx = u - 0.5, fy = v - 0.5;
  double flx = std::floor(fx), fly = std::floor(fy);
  int ix = static_cast<int>(flx), iy = static_cast<int>(fly);
  float tx = static_cast<float>(fx - flx), ty = static_cast<float>(fy - fly);
  int w = image.width(), h = image.height();
  float w00 = (1 - tx) * (1 - ty), w10 = tx * (1 - ty), w01 = (1 - tx) * ty, w11 = tx * ty;
  Rgba out;
  auto add = [&out](const Rgba& p, float weight) {
    out.r += p.r * weight, out.g += p.g * weight, out.b += p.b * weight, out.a += p.a * weight;
  };
  if (ix >= 0 && iy >= 0 && ix + 1 < w && iy + 1 < h) {
    const Rgba* row0 = &image.at(ix, iy);
    const Rgba* row1 = row0 + w;
    add(row0[0], w00), add(row0[1], w10), add(row1[0], w01), add(row1[1], w11);
    return out;
  }
  auto tap = [&](int x, int y, float weight) {
    if (x >= 0 && y >= 0 && x < w && y < h) add(image.at(x, y), weight);
  };
  tap(ix, iy, w00), tap(ix + 1, iy, w10), tap(ix, iy + 1, w01), tap(ix + 1, iy + 1, w11);
  return out;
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
  bool dissolve = mode == BlendMode::kDissolve;
  for (size_t i = 0; i < source.size(); ++i) {
    Rgba s = source[i];
    if (c) {
      float k = c[i];
      s = {s.r * k, s.g * k, s.b * k, s.a * k};
    }
    if (!(s.a > 0)) continue;
    if (mode == BlendMode::kNormal) {
      float keep = 1 - s.a;
      d[i] = {s.r + keep * d[i].r, s.g + keep * d[i].g, s.b + keep * d[i].b, s.a + keep * d[i].a};
    } else {
      d[i] = blendPixel(mode, d[i], s, dissolve ? prng_.nextDouble() : 0.0);
    }
  }
}

void LayerCompositor::placeImage(MipPyramid& image, const Placement& placement) {
  const Affine2& m = placement.imageToLayer;
  auto inv = m.inverse();
  if (!inv) return;
  // Image pixels per layer pixel, and the pyramid levels to sample.
  double rho = std::max(std::hypot(inv->xx, inv->yx), std::hypot(inv->xy, inv->yy));
  int last = image.levelCount() - 1;
  int k0 = 0, k1 = 0;
  float mix = 0;  // weight of level k1
  if (rho > 2) {
    double level = std::log2(rho / 2);
    k0 = std::min(static_cast<int>(std::floor(level)), last);
    k1 = std::min(k0 + 1, last);
    mix = k1 > k0 ? static_cast<float>(level - std::floor(level)) : 0.0f;
    if (mix == 0) k1 = k0;
  }
  const Image& fine = image.level(k0);
  const Image& coarse = image.level(k1);
  // The image's reach in image pixels: the coarser level's extent, plus the half texel its
  // bilinear filter spreads beyond it.
  double coarseScale = std::ldexp(1.0, k1);
  double margin = 0.5 * coarseScale;
  double reachW = coarse.width() * coarseScale + margin, reachH = coarse.height() * coarseScale + margin;
  // Bounding box of the reach in the layer, clipped.
  double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
  for (double cu : {-margin, reachW})
    for (double cv : {-margin, reachH}) {
      double x = m.xx * cu + m.xy * cv + m.x0, y = m.yx * cu + m.yy * cv + m.y0;
      minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
  int x0 = static_cast<int>(std::max(0.0, std::floor(minX)));
  int y0 = static_cast<int>(std::max(0.0, std::floor(minY)));
  int x1 = static_cast<int>(std::min<double>(layer_->width(), std::ceil(maxX)));
  int y1 = static_cast<int>(std::min<double>(layer_->height(), std::ceil(maxY)));
  if (x0 >= x1 || y0 >= y1) return;

  double fineInv = std::ldexp(1.0, -k0), coarseInv = std::ldexp(1.0, -k1);
  const Tint& tint = placement.tint;
  bool tinted = !tint.isIdentity(), dissolveTint = tint.mode == BlendMode::kDissolve;
  scratch_.resize(static_cast<size_t>(x1 - x0));
  for (int y = y0; y < y1; ++y) {
    // Image coordinates of the pixel centre (x + 0.5, y + 0.5): (u, v) = start + x * step.
    double cy = y + 0.5;
    double u0 = inv->xx * 0.5 + inv->xy * cy + inv->x0, v0 = inv->yx * 0.5 + inv->yy * cy + inv->y0;
    double first = x0, last = x1 - 1;
    clipInterval(u0, inv->xx, -margin, reachW, first, last);
    clipInterval(v0, inv->yx, -margin, reachH, first, last);
    if (!(first <= last)) continue;
    int from = std::max(x0, static_cast<int>(std::floor(first))), to = std::min(x1 - 1, static_cast<int>(std::ceil(last)));
    if (from > to) continue;
    size_t n = static_cast<size_t>(to - from + 1);
    for (size_t i = 0; i < n; ++i) {
      int x = from + static_cast<int>(i);
      double u = u0 + inv->xx * x, v = v0 + inv->yx * x;
      Rgba s = bilinear(fine, u * fineInv, v * fineInv);
      if (mix > 0) {
        Rgba c = bilinear(coarse, u * coarseInv, v * coarseInv);
        float keep = 1 - mix;
        s = {keep * s.r + mix * c.r, keep * s.g + mix * c.g, keep * s.b + mix * c.b, keep * s.a + mix * c.a};
      }
      if (tinted && s.a > 0) s = tintPixel(tint, s, dissolveTint ? prng_.nextDouble() : 0.0);
      scratch_[i] = s;
    }
    compositeSpan(from, y, std::span<const Rgba>(scratch_.data(), n), placement.mode);
  }
}

}  // namespace deco
