#include "env/biggest_circle_environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/constants.h"
#include "env/flatten.h"

namespace deco {
namespace {

constexpr const char* kName = "BiggestCircle";

Vector2 toScene(const Frame& f, Vector3 p) { return f.applyToPoint(p).xy(); }

bool accepted(const Variant& v) {
  if (v.isNull()) return false;
  if (const bool* b = v.get<bool>()) return *b;
  return true;
}

double positiveParameter(const Variant& value, const std::string& name, bool zeroAllowed) {
  const double* d = value.get<double>();
  if (!d || !std::isfinite(*d) || *d < 0 || (!zeroAllowed && *d == 0))
    throw EnvironmentError(std::string(kName) + ": " + name + " must be a number " + (zeroAllowed ? "≥ 0" : "> 0"));
  return *d;
}

}  // namespace

BiggestCircleEnvironment::BiggestCircleEnvironment(std::string objectName, EnvironmentHost& host)
    : Environment(std::move(objectName), host) {}

void BiggestCircleEnvironment::addSegment(Vector2 a, Vector2 b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    throw EnvironmentError(std::string(kName) + ": a primitive has a non-finite coordinate");
  obstacles_[currentModule()].outline.push_back({a, b});
  if (search_) search_->add({a, b});
  dirty_ = true;
}

void BiggestCircleEnvironment::addRegion(Polygon region) {
  const auto& ring = region.points;
  for (size_t i = 0; i < ring.size(); ++i) addSegment(ring[i], ring[(i + 1) % ring.size()]);
  obstacles_[currentModule()].regions.push_back(std::move(region));
}

void BiggestCircleEnvironment::line(Vector3 a, Vector3 b) {
  addSegment(toScene(currentFrame(), a), toScene(currentFrame(), b));
}

void BiggestCircleEnvironment::point(Vector3 p) {
  Vector2 q = toScene(currentFrame(), p);
  addSegment(q, q);
}

void BiggestCircleEnvironment::circle(Vector3 center, double radius) {
  if (!std::isfinite(radius)) throw EnvironmentError(std::string(kName) + ": Circle: the radius is not finite");
  radius = std::abs(radius);  // as every target draws it
  Frame f = currentFrame();
  Vector3 size = f.size();
  double worldRadius = radius * std::max(size.x, size.y);
  // A circumscribed polygon, so that the obstacle covers the whole disc, with sides so that its
  // corners stay within tolerance of the circle: r / cos(π / n) - r <= tolerance.
  int sides = 8;
  if (worldRadius > tolerance_)
    sides = std::clamp(
        static_cast<int>(std::ceil(std::numbers::pi / std::acos(worldRadius / (worldRadius + tolerance_)))), 8,
        kMaxFlattenSegments);
  double corner = radius / std::cos(std::numbers::pi / sides);
  Polygon region;
  for (int i = 0; i < sides; ++i) {
    double a = 2 * std::numbers::pi * i / sides;
    region.points.push_back(toScene(f, center + Vector3{std::cos(a) * corner, std::sin(a) * corner, 0}));
  }
  addRegion(std::move(region));
}

void BiggestCircleEnvironment::polygon(std::span<const Vector3> points) {
  if (points.empty()) return;
  Polygon region;
  for (Vector3 p : points) region.points.push_back(toScene(currentFrame(), p));
  addRegion(std::move(region));
}

void BiggestCircleEnvironment::arc(double radius, double degrees) {
  try {
    std::vector<Vector2> pts = flattenArc(radius, degrees, tolerance_, currentFrame());
    for (size_t i = 1; i < pts.size(); ++i) addSegment(pts[i - 1], pts[i]);
  } catch (const std::invalid_argument& e) {
    throw EnvironmentError(std::string(kName) + ": Arc: " + e.what());
  }
}

void BiggestCircleEnvironment::bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) {
  try {
    std::vector<Vector2> pts = flattenBezier(p0, p1, p2, p3, mint, maxt, tolerance_, currentFrame());
    for (size_t i = 1; i < pts.size(); ++i) addSegment(pts[i - 1], pts[i]);
  } catch (const std::invalid_argument& e) {
    throw EnvironmentError(std::string(kName) + ": Bezier: " + e.what());
  }
}

void BiggestCircleEnvironment::removeModule(ModuleId id) {
  if (obstacles_.erase(id)) {
    search_.reset();  // the search only ever adds obstacles: start again
    dirty_ = true;
  }
}

Polygon BiggestCircleEnvironment::boundary() const {
  if (boundary_) return *boundary_;
  auto bounds = host().sceneBounds();
  if (!bounds)
    throw EnvironmentError(std::string(kName) +
                           ": no boundary: call Engine.setSceneBBox or query(kBigCircleSetBoundary, min, max)");
  Vector2 lo = bounds->first.xy(), hi = bounds->second.xy();
  return Polygon{{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}};
}

std::optional<EmptyCircle> BiggestCircleEnvironment::findCircle() {
  Polygon ring = boundary();  // the scene window may change between searches
  if (search_ && ring.points != search_->boundary().points) search_.reset();
  if (!dirty_ && search_) return cached_;
  try {
    if (!search_) {
      search_.emplace(std::move(ring));
      for (const auto& [id, o] : obstacles_)
        for (const Segment& s : o.outline) search_->add(s);
    }
    cached_ = search_->find([&](Vector2 p) {
      for (const auto& [id, o] : obstacles_)
        for (const Polygon& r : o.regions)
          if (pointInPolygon(p, r)) return true;
      return false;
    });
  } catch (const std::invalid_argument& e) {
    search_.reset();
    throw EnvironmentError(std::string(kName) + ": " + e.what());
  }
  dirty_ = false;
  return cached_;
}

std::vector<ModuleId> BiggestCircleEnvironment::modulesNear(Vector2 p, double reach) const {
  std::vector<std::pair<double, ModuleId>> near;
  for (const auto& [id, o] : obstacles_) {
    if (id == 0) continue;
    double best = INFINITY;
    for (const Segment& s : o.outline) best = std::min(best, pointSegmentDistanceSquared(p, s));
    if (std::sqrt(best) <= reach) near.emplace_back(std::sqrt(best), id);
  }
  std::sort(near.begin(), near.end());
  std::vector<ModuleId> ids;
  for (const auto& n : near) ids.push_back(n.second);
  return ids;
}

void BiggestCircleEnvironment::fillCircle() {
  if (done_) return;
  std::optional<EmptyCircle> found = findCircle();
  if (!found || found->radius < minRadius_) {
    done_ = true;
    return;
  }
  last_ = found;
  if (!create_)
    throw EnvironmentError(std::string(kName) +
                           ": kBigCircleFindCircle before a create method was registered with "
                           "delayedQuery(kBigCircleSetCreateMethod, object, \"create\")");
  Callback create = *create_;
  VectorValue center{{found->center.x, found->center.y, 0, 0}, 3};
  for (ModuleId id : modulesNear(found->center, found->radius + nearDistance_)) {
    if (!host().containsModule(id)) continue;
    if (accepted(host().call(create, {ModuleRef{id}, center, found->radius}))) {
      ++filled_;
      return;
    }
  }
  if (accepted(host().call(create, {Variant{}, center, found->radius}))) {
    ++filled_;
    return;
  }
  // Nobody fills it: keep it as a filled obstacle so that the next search moves on.
  Polygon disc;
  const int sides = 32;
  for (int i = 0; i < sides; ++i) {
    double a = 2 * std::numbers::pi * i / sides;
    disc.points.push_back(found->center + Vector2{std::cos(a), std::sin(a)} * found->radius);
  }
  Obstacles& declined = obstacles_[0];
  for (int i = 0; i < sides; ++i) {
    Segment edge{disc.points[i], disc.points[(i + 1) % sides]};
    declined.outline.push_back(edge);
    if (search_) search_->add(edge);
  }
  declined.regions.push_back(std::move(disc));
  dirty_ = true;
}

Args BiggestCircleEnvironment::circleAnswer() const {
  VectorValue center{{last_ ? last_->center.x : 0, last_ ? last_->center.y : 0, 0, 0}, 3};
  return {"center", center, "radius", last_ ? last_->radius : 0.0, "found", last_.has_value(), "done", done_,
          "count", static_cast<double>(filled_)};
}

Args BiggestCircleEnvironment::query(const Args& input) {
  const char* method = "BiggestCircle.query";
  int what = static_cast<int>(numberArg(input, 0, method));
  switch (what) {
    case k::BigCircleFindCircle:
      searchRequested_ = true;
      return {};
    case k::BigCircleGetCircle:
      return circleAnswer();
    case k::BigCircleSetMinRadius:
      setParamValue("minRadius", numberArg(input, 1, method));
      return {};
    case k::BigCircleSetBoundary: {
      Vector3 lo = vectorArg(input, 1, method), hi = vectorArg(input, 2, method);
      if (!(lo.x < hi.x && lo.y < hi.y))
        throw EnvironmentError(std::string(method) + ": kBigCircleSetBoundary needs min < max in x and y");
      boundary_ = Polygon{{lo.xy(), {hi.x, lo.y}, hi.xy(), {lo.x, hi.y}}};
      done_ = false;
      return {};
    }
    case k::BigCircleSetCreateMethod:
      throw EnvironmentError(std::string(method) +
                             ": kBigCircleSetCreateMethod is a delayedQuery(kBigCircleSetCreateMethod, object, "
                             "\"create\")");
    default:
      throw EnvironmentError(std::string(method) + ": unknown query " + std::to_string(what) +
                             " (expected kBigCircleFindCircle, kBigCircleGetCircle, kBigCircleSetMinRadius or "
                             "kBigCircleSetBoundary)");
  }
}

void BiggestCircleEnvironment::delayedQuery(const Args& input, const Callback& callback) {
  const char* method = "BiggestCircle.delayedQuery";
  if (static_cast<int>(numberArg(input, 0, method)) != k::BigCircleSetCreateMethod)
    throw EnvironmentError(std::string(method) + ": the only delayed query is kBigCircleSetCreateMethod");
  if (callback.method.empty()) throw EnvironmentError(std::string(method) + ": the create method has no name");
  create_ = callback;
}

void BiggestCircleEnvironment::endEnvironmentPass() {
  if (!searchRequested_) return;
  searchRequested_ = false;
  fillCircle();
}

std::vector<MenuItem> BiggestCircleEnvironment::menu() const {
  auto item = [](const char* name, const char* label, double value) {
    MenuItem m;
    m.type = MenuItem::Type::Float;
    m.name = name, m.label = label, m.value = value, m.minimum = 0.0;
    return m;
  };
  return {item("minRadius", "Stop below radius", minRadius_), item("nearDistance", "Near distance", nearDistance_),
          item("tolerance", "Curve tolerance", tolerance_)};
}

bool BiggestCircleEnvironment::setParamValue(const std::string& name, const Variant& value) {
  if (name == "minRadius") {
    minRadius_ = positiveParameter(value, name, true);
    done_ = false;
  } else if (name == "nearDistance") {
    nearDistance_ = positiveParameter(value, name, true);
  } else if (name == "tolerance") {
    tolerance_ = positiveParameter(value, name, false);
  } else {
    return false;
  }
  return true;
}

}  // namespace deco
