#include "env/stroke_environment.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/bezier.h"
#include "core/shortest_number.h"

namespace deco {
namespace {

constexpr int kSamplesPerCubic = 64;  // of the arc-length table

Vector2 pointArg(const Variant& v, const char* method, size_t i) {
  const auto* vec = v.get<VectorValue>();
  std::string where = std::string(method) + ": point " + std::to_string(i + 1);
  if (!vec) throw EnvironmentError(where + " is not a vector");
  if (!std::isfinite(vec->v.x) || !std::isfinite(vec->v.y)) throw EnvironmentError(where + " is not finite");
  return {vec->v.x, vec->v.y};
}

Variant vector2(Vector2 p) { return VectorValue{Vector4{p.x, p.y, 0, 0}, 2}; }
Variant vector3(Vector2 p) { return VectorValue{Vector4{p.x, p.y, 0, 0}, 3}; }

}  // namespace

StrokeEnvironment::StrokeEnvironment(std::string objectName, EnvironmentHost& host)
    : Environment(std::move(objectName), host) {
  registerMethod("setPath", [this](const Args& a) { setPath(a); return Args{}; });
  registerMethod("setArt", [this](const Args& a) { setArt(a); return Args{}; });
  registerMethod("setWidth", [this](const Args& a) { setWidth(a); return Args{}; });
  registerMethod("render", [this](const Args& a) { render(a); return Args{}; });
}

Args StrokeEnvironment::query(const Args& input) {
  if (!input.empty()) throw EnvironmentError("query: the Stroke answers query() without arguments");
  Args segments;
  for (const Cubic2& c : path_) segments.push_back(Args{vector2(c[0]), vector2(c[1]), vector2(c[2]), vector2(c[3])});
  return {"length", length(), "segments", std::move(segments)};
}

void StrokeEnvironment::setPath(const Args& args) {
  std::vector<Vector2> points;
  if (args.empty()) throw EnvironmentError("setPath: expected an array of points or a Geometry, then the tolerance");
  if (const auto* list = args[0].get<Args>()) {
    for (size_t i = 0; i < list->size(); ++i) points.push_back(pointArg((*list)[i], "setPath", i));
  } else if (const auto* geometry = args[0].get<GeometryRef>()) {
    if (geometry->calls) {
      for (const OutlinePiece& piece : outlineOf(geometry->calls->data, measuringTolerance(geometry->calls->data))) {
        points.insert(points.end(), piece.points.begin(), piece.points.end());
        if (piece.kind == OutlinePiece::Kind::Closed && !piece.points.empty()) points.push_back(piece.points.front());
      }
    }
  } else {
    throw EnvironmentError("setPath: the first argument must be an array of points (Vector2/Vector3) or a Geometry");
  }
  double tolerance = 0;
  if (args.size() > 1 && !args[1].isNull()) {
    const double* t = args[1].get<double>();
    if (!t || !std::isfinite(*t) || *t < 0) throw EnvironmentError("setPath: the tolerance must be a finite number ≥ 0");
    tolerance = *t;
  }
  std::vector<Cubic2> fitted;
  try {
    fitted = fitBeziers(points, tolerance);
  } catch (const std::invalid_argument& e) {
    throw EnvironmentError(std::string("setPath: ") + e.what());
  }
  path_ = std::move(fitted);
  table_.clear();
  double s = 0;
  for (size_t c = 0; c < path_.size(); ++c) {
    Vector2 last = path_[c][0];
    if (c == 0) table_.push_back({0, 0, 0});
    for (int k = 1; k <= kSamplesPerCubic; ++k) {
      double t = double(k) / kSamplesPerCubic;
      Vector2 p = bezierPoint(path_[c], t);
      s += (p - last).length();
      last = p;
      table_.push_back({s, c, t});
    }
  }
}

void StrokeEnvironment::setArt(const Args& args) {
  const GeometryRef* geometry = args.empty() ? nullptr : args[0].get<GeometryRef>();
  if (!geometry) throw EnvironmentError("setArt: the argument must be a Geometry");
  std::vector<OutlinePiece> pieces;
  if (geometry->calls) {
    double size = measuringTolerance(geometry->calls->data) * 1e7;
    pieces = outlineOf(geometry->calls->data, kArtTolerance * size);
  }
  Vector2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  for (const OutlinePiece& piece : pieces)
    for (Vector2 p : piece.points) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
  if (!(lo.x <= hi.x)) throw EnvironmentError("setArt: the geometry draws nothing");
  if (!(lo.x < hi.x)) throw EnvironmentError("setArt: the art has no extent along x (nothing to lay along the path)");
  art_ = std::move(pieces);
  artMin_ = lo;
  artMax_ = hi;
}

void StrokeEnvironment::setWidth(const Args& args) {
  if (args.empty()) throw EnvironmentError("setWidth: expected an array of vectors (fraction of the length, width) or a width");
  std::vector<Vector2> profile;
  if (const double* w = args[0].get<double>()) {
    if (!std::isfinite(*w) || *w < 0) throw EnvironmentError("setWidth: the width must be a finite number ≥ 0");
    profile.push_back({0, *w});
  } else if (const auto* list = args[0].get<Args>()) {
    for (size_t i = 0; i < list->size(); ++i) {
      Vector2 p = pointArg((*list)[i], "setWidth", i);
      std::string where = "setWidth: point " + std::to_string(i + 1);
      if (p.x < 0 || p.x > 1) throw EnvironmentError(where + ": x (the fraction of the length) must lie in [0, 1]");
      if (!profile.empty() && p.x < profile.back().x) {
        std::string message = where + ": the fractions must not decrease (x ";
        appendShortest(message, p.x);
        message += " after ";
        appendShortest(message, profile.back().x);
        throw EnvironmentError(message + ")");
      }
      if (p.y < 0) throw EnvironmentError(where + ": y (the width) must be ≥ 0");
      profile.push_back(p);
    }
  } else {
    throw EnvironmentError("setWidth: the argument must be an array of vectors (fraction of the length, width) or a width");
  }
  profile_ = std::move(profile);
}

std::pair<Vector2, Vector2> StrokeEnvironment::along(double s) const {
  s = std::clamp(s, 0.0, length());
  auto it = std::lower_bound(table_.begin(), table_.end(), s, [](const Sample& a, double v) { return a.s < v; });
  if (it == table_.end()) it = table_.end() - 1;
  size_t cubic = it->cubic;
  double t = it->t;
  if (it != table_.begin()) {
    const Sample& before = *(it - 1);
    double t0 = before.cubic == cubic ? before.t : 0;
    double span = it->s - before.s;
    t = span > 0 ? t0 + (t - t0) * (s - before.s) / span : t;
  }
  const Cubic2& c = path_[cubic];
  Vector2 tangent = bezierDerivative(c, t).normalized();
  if (tangent.lengthSquared() == 0)  // a handle on its end point: the direction of the chord nearby
    tangent = (bezierPoint(c, std::min(1.0, t + 1e-6)) - bezierPoint(c, std::max(0.0, t - 1e-6))).normalized();
  return {bezierPoint(c, t), Vector2{-tangent.y, tangent.x}};
}

double StrokeEnvironment::width(double f) const {
  if (profile_.empty()) {
    Vector2 size = artMax_ - artMin_;
    return size.x > 0 ? size.y * length() / size.x : 0;
  }
  if (f <= profile_.front().x) return profile_.front().y;
  for (size_t i = 1; i < profile_.size(); ++i) {
    Vector2 a = profile_[i - 1], b = profile_[i];
    if (f > b.x) continue;
    return b.x > a.x ? a.y + (b.y - a.y) * (f - a.x) / (b.x - a.x) : b.y;
  }
  return profile_.back().y;
}

Vector2 StrokeEnvironment::bend(Vector2 p) const {
  Vector2 size = artMax_ - artMin_;
  double f = (p.x - artMin_.x) / size.x;
  double v = size.y > 0 ? (p.y - (artMin_.y + artMax_.y) / 2) / size.y : 0;
  auto [point, normal] = along(f * length());
  return point + normal * (v * width(f));
}

std::vector<OutlinePiece> StrokeEnvironment::bentArt(const char* method) const {
  if (path_.empty()) throw EnvironmentError(std::string(method) + ": there is no path yet (call setPath first)");
  if (art_.empty()) throw EnvironmentError(std::string(method) + ": there is no art yet (call setArt first)");
  double cutsPerUnit = double(kCutsPerCubic * path_.size()) / (artMax_.x - artMin_.x);
  std::vector<OutlinePiece> out;
  for (const OutlinePiece& piece : art_) {
    OutlinePiece bent = piece;
    bent.points.clear();
    bent.isCircle = false;
    size_t n = piece.points.size();
    size_t edges = n == 0 ? 0 : piece.kind == OutlinePiece::Kind::Closed ? n : n - 1;
    if (n > 0) bent.points.push_back(bend(piece.points[0]));
    for (size_t i = 0; i < edges; ++i) {
      Vector2 a = piece.points[i], b = piece.points[(i + 1) % n];
      int cuts = std::max(1, static_cast<int>(std::ceil(std::abs(b.x - a.x) * cutsPerUnit)));
      for (int k = 1; k <= cuts; ++k) {
        if (piece.kind == OutlinePiece::Kind::Closed && i + 1 == n && k == cuts) break;  // the ring closes itself
        bent.points.push_back(bend(a + (b - a) * (double(k) / cuts)));
      }
    }
    out.push_back(std::move(bent));
  }
  return out;
}

void StrokeEnvironment::render(const Args& args) {
  if (!args.empty() && args[0].is<GeometryRef>())
    throw EnvironmentError("render: the argument is a Geometry; pass a RenderAPI (RenderAPI, or an environment)");
  const ObjectRef* api = args.empty() ? nullptr : args[0].get<ObjectRef>();
  if (!api) throw EnvironmentError("render: the argument must be a RenderAPI (RenderAPI, or an environment)");
  std::vector<OutlinePiece> pieces = bentArt("render");
  auto call = [&](const char* name, Args callArgs) { host().call(Callback{*api, name, {}}, callArgs); };
  auto color = [](double kind, Color c) { return Args{kind, c.r, c.g, c.b, c.a}; };
  Style style;  // a Geometry's, until the art changes it: the api's own colours are left alone
  for (const OutlinePiece& piece : pieces) {
    if (!(piece.style.stroke == style.stroke)) call("Color", color(0, piece.style.stroke));
    if (!(piece.style.fill == style.fill)) call("Color", color(1, piece.style.fill));
    if (piece.style.lineWidth != style.lineWidth) call("lineWidth", {piece.style.lineWidth});
    style = piece.style;
    if (piece.kind == OutlinePiece::Kind::Closed) {
      Args points;
      for (Vector2 p : piece.points) points.push_back(vector3(p));
      call("Polygon", {std::move(points)});
    } else if (piece.points.size() == 1) {
      call("Point", {vector3(piece.points[0])});
    } else {
      for (size_t i = 0; i + 1 < piece.points.size(); ++i)
        call("Line", {vector3(piece.points[i]), vector3(piece.points[i + 1])});
    }
  }
}

}  // namespace deco
