#include "env/bezier_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "core/bezier.h"

namespace deco {
namespace {

constexpr int kNewtonIterations = 4;

class Fitter {
 public:
  Fitter(std::span<const Vector2> d, double tolerance) : d_(d), tolerance2_(tolerance * tolerance) {}

  // Fits d[first..last]; t1 is the tangent leaving d[first], t2 the tangent at d[last] pointing
  // back into the curve.
  void fit(size_t first, size_t last, Vector2 t1, Vector2 t2) {
    if (last - first == 1) {
      double third = (d_[last] - d_[first]).length() / 3;
      out_.push_back({d_[first], d_[first] + t1 * third, d_[last] + t2 * third, d_[last]});
      return;
    }
    std::vector<double> u = chordParameters(first, last);
    Cubic2 cubic = generate(first, last, u, t1, t2);
    auto [error, split] = maxError(first, last, cubic, u);
    if (error <= tolerance2_) return out_.push_back(cubic);
    if (error <= 4 * tolerance2_) {  // close: improve the parameters before splitting
      for (int i = 0; i < kNewtonIterations; ++i) {
        reparameterize(first, cubic, u);
        cubic = generate(first, last, u, t1, t2);
        std::tie(error, split) = maxError(first, last, cubic, u);
        if (error <= tolerance2_) return out_.push_back(cubic);
      }
    }
    Vector2 center = (d_[split - 1] - d_[split + 1]).normalized();
    if (center.lengthSquared() == 0) center = (d_[split - 1] - d_[split]).normalized();
    fit(first, split, t1, center);
    fit(split, last, -center, t2);
  }

  std::vector<Cubic2> take() { return std::move(out_); }

 private:
  std::vector<double> chordParameters(size_t first, size_t last) const {
    std::vector<double> u(last - first + 1, 0.0);
    for (size_t i = first + 1; i <= last; ++i) u[i - first] = u[i - first - 1] + (d_[i] - d_[i - 1]).length();
    for (double& v : u) v /= u.back();
    return u;
  }

  // The least-squares cubic through d[first] and d[last] with its handles along t1 and t2.
  Cubic2 generate(size_t first, size_t last, const std::vector<double>& u, Vector2 t1, Vector2 t2) const {
    Vector2 p0 = d_[first], p3 = d_[last];
    double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
    for (size_t i = 0; i < u.size(); ++i) {
      double t = u[i], s = 1 - t;
      double b0 = s * s * s, b1 = 3 * t * s * s, b2 = 3 * t * t * s, b3 = t * t * t;
      Vector2 a0 = t1 * b1, a1 = t2 * b2;
      c00 += a0.dot(a0);
      c01 += a0.dot(a1);
      c11 += a1.dot(a1);
      Vector2 rest = d_[first + i] - (p0 * (b0 + b1) + p3 * (b2 + b3));
      x0 += a0.dot(rest);
      x1 += a1.dot(rest);
    }
    double det = c00 * c11 - c01 * c01;
    double alphaL = det != 0 ? (x0 * c11 - x1 * c01) / det : 0;
    double alphaR = det != 0 ? (c00 * x1 - c01 * x0) / det : 0;
    double chord = (p3 - p0).length();
    // Handles that vanish or point backwards: Schneider's fallback, a third of the chord.
    if (!(alphaL > 1e-6 * chord) || !(alphaR > 1e-6 * chord) || !std::isfinite(alphaL + alphaR))
      alphaL = alphaR = chord / 3;
    return {p0, p0 + t1 * alphaL, p3 + t2 * alphaR, p3};
  }

  // The largest squared distance of an inner point from the curve at its parameter, and where.
  std::pair<double, size_t> maxError(size_t first, size_t last, const Cubic2& cubic, const std::vector<double>& u) const {
    double worst = 0;
    size_t split = (first + last) / 2;
    for (size_t i = first + 1; i < last; ++i) {
      double e = (bezierPoint(cubic, u[i - first]) - d_[i]).lengthSquared();
      if (e > worst) worst = e, split = i;
    }
    return {worst, split};
  }

  // One Newton step per parameter towards the nearest point of the curve.
  void reparameterize(size_t first, const Cubic2& cubic, std::vector<double>& u) const {
    for (size_t i = 1; i + 1 < u.size(); ++i) {
      Vector2 q = bezierPoint(cubic, u[i]) - d_[first + i];
      Vector2 q1 = bezierDerivative(cubic, u[i]), q2 = bezierSecondDerivative(cubic, u[i]);
      double den = q1.dot(q1) + q.dot(q2);
      if (den != 0) u[i] = std::clamp(u[i] - q.dot(q1) / den, 0.0, 1.0);
    }
  }

  std::span<const Vector2> d_;
  double tolerance2_;
  std::vector<Cubic2> out_;
};

}  // namespace

std::vector<Cubic2> fitBeziers(std::span<const Vector2> points, double tolerance) {
  if (!std::isfinite(tolerance) || tolerance < 0)
    throw std::invalid_argument("the tolerance must be a finite number ≥ 0");
  std::vector<Vector2> d;
  for (Vector2 p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw std::invalid_argument("a point of the path is not finite");
    if (d.empty() || !(d.back() == p)) d.push_back(p);
  }
  if (d.size() < 2) throw std::invalid_argument("the path needs at least two distinct points");
  Fitter fitter(d, tolerance);
  fitter.fit(0, d.size() - 1, (d[1] - d[0]).normalized(), (d[d.size() - 2] - d.back()).normalized());
  return fitter.take();
}

}  // namespace deco
