#include "env/point_grid_environment.h"

#include <cmath>

#include "core/constants.h"

namespace deco {

PointGridEnvironment::PointGridEnvironment(std::string objectName, EnvironmentHost& host)
    : Environment(std::move(objectName), host) {
  registerMethod("initialize", [this](const Args& a) {
    const std::string method = where("initialize");
    double flag = numberArg(a, 0, method.c_str());
    auto size = [&](size_t i, const char* name) {
      double n = numberArg(a, i, method.c_str());
      if (!std::isfinite(n) || n < 1 || n > 1e9)
        throw EnvironmentError(method + ": " + name + " must be a number of cells from 1 to 1e9, not " +
                               std::to_string(n));
      return static_cast<int>(n);
    };
    initialize(flag != 0, size(1, "width"), size(2, "height"));
    return Args{};
  });
  registerMethod("collides", [this](const Args& a) {
    const std::string method = where("collides");
    Vector3 p = vectorArg(a, 0, method.c_str());
    double flag = a.size() > 1 && !a[1].isNull() ? numberArg(a, 1, method.c_str()) : 0;
    if (flag != 0 && flag != k::PointGridAddWhenNoCollision)
      throw EnvironmentError(method + ": argument 2 must be kPointGridAddWhenNoCollision or nothing");
    return Args{collides(p.xy(), flag != 0)};
  });
}

void PointGridEnvironment::initialize(bool keep, int width, int height) {
  auto bounds = host().sceneBounds();
  if (!bounds) throw EnvironmentError(where("initialize") + ": no scene window: call Engine.setSceneBBox first");
  Vector2 lo = bounds->first.xy(), hi = bounds->second.xy();
  width_ = width, height_ = height;
  origin_ = lo;
  cellSize_ = {(hi.x - lo.x) / width, (hi.y - lo.y) / height};
  if (!keep) points_.clear(), suspended_.clear();
  rebin();
}

PointGridEnvironment::Cell PointGridEnvironment::cellOf(Vector2 p) const {
  return {std::floor((p.x - origin_.x) / cellSize_.x), std::floor((p.y - origin_.y) / cellSize_.y)};
}

void PointGridEnvironment::rebin() {
  occupied_.clear();
  for (const auto& [id, points] : points_)
    for (Vector2 p : points) ++occupied_[cellOf(p)];
}

bool PointGridEnvironment::collides(Vector2 p, bool add) {
  if (width_ == 0) throw EnvironmentError(where("collides") + ": call initialize(flag, width, height) first");
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw EnvironmentError(where("collides") + ": the point has a non-finite coordinate");
  Cell cell = cellOf(p);
  if (occupied_.count(cell)) return true;
  if (add) {
    points_[currentModule()].push_back(p);
    ++occupied_[cell];
  }
  return false;
}

Args PointGridEnvironment::query(const Args& input) {
  if (!input.empty()) throw EnvironmentError(where("query") + ": takes no arguments");
  size_t count = 0;
  for (const auto& [id, points] : points_) count += points.size();
  return {"points", static_cast<double>(count), "width", static_cast<double>(width_), "height",
          static_cast<double>(height_)};
}

void PointGridEnvironment::removeModule(ModuleId id) {
  suspended_.erase(id);
  if (points_.erase(id)) rebin();
}

void PointGridEnvironment::movePoints(PointsByModule& from, PointsByModule& to, ModuleId id) {
  auto it = from.find(id);
  if (it == from.end()) return;
  to[id] = std::move(it->second);
  from.erase(it);
  rebin();
}

void PointGridEnvironment::suspendModule(ModuleId id) { movePoints(points_, suspended_, id); }

void PointGridEnvironment::resumeModule(ModuleId id) { movePoints(suspended_, points_, id); }

}  // namespace deco
