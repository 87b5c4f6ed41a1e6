#include "env/collision_environment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/constants.h"
#include "core/similarity.h"
#include "env/flatten.h"
#include "env/geometry_file.h"
#include "render/command_list.h"

namespace deco {

namespace {

constexpr uint64_t kTemporaryOwner = uint64_t(1) << 63;  // + index: kDontAddGeometry delayed queries

Vector2 xy(Vector3 v) { return {v.x, v.y}; }

bool finite(Vector3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw EnvironmentError(where + ": " + what);
}

// A circle's circumference as a ring (flattened from its leftmost point).
Polygon ringOf(const Circle& c) {
  Frame start = Frame::translation({c.center.x - c.radius, c.center.y, 0});
  std::vector<Vector2> ring = flattenArc(c.radius, 360, CollisionEnvironment::kFlattenTolerance * 2 * c.radius, start);
  ring.pop_back();  // the closing point repeats the first
  return {std::move(ring)};
}

// The walls of an obstacle's shape: a ring's edges (a polygon's, a circle's circumference), a
// segment as it is.
std::vector<Segment> wallsOf(const Shape& shape) {
  if (auto* s = std::get_if<Segment>(&shape)) return {*s};
  const auto* circle = std::get_if<Circle>(&shape);
  if (circle && !(circle->radius > 0)) return {Segment{circle->center, circle->center}};
  Polygon ring = circle ? ringOf(*circle) : std::get<Polygon>(shape);
  std::vector<Segment> walls;
  for (size_t i = 0; i < ring.points.size(); ++i)
    walls.push_back({ring.points[i], ring.points[(i + 1) % ring.points.size()]});
  return walls;
}

// A polyline of world points as segments (a single point: a zero-length segment).
void appendPolyline(const std::vector<Vector2>& points, std::vector<Shape>& out) {
  if (points.size() == 1) out.push_back(Segment{points[0], points[0]});
  for (size_t i = 1; i < points.size(); ++i) out.push_back(Segment{points[i - 1], points[i]});
}

}  // namespace

CollisionEnvironment::CollisionEnvironment(std::string objectName, EnvironmentHost& host)
    : Environment(std::move(objectName), host) {
  registerMethod("collides", [this](const Args& a) { return Args{collides(a)}; });
  registerMethod("addObstacle", [this](const Args& a) {
    addObstacle(a);
    return Args{};
  });
  registerMethod("setBoundary", [this](const Args& a) {
    setBoundary(a);
    return Args{};
  });
  registerMethod("reset", [this](const Args& a) {
    if (!a.empty()) fail("reset", "takes no arguments");
    reset();
    return Args{};
  });
}

// --- RenderAPI: pending shapes in scene coordinates ---

std::string CollisionEnvironment::where(const char* method) const { return objectName() + "." + method; }

void CollisionEnvironment::add(Shape shape, const char* primitive) {
  try {
    validate(shape);
  } catch (const std::invalid_argument& e) {
    fail(where(primitive), e.what());
  }
  pending_.push_back(std::move(shape));
}

void CollisionEnvironment::line(Vector3 a, Vector3 b) {
  Frame f = currentFrame();
  add(Segment{xy(f.applyToPoint(a)), xy(f.applyToPoint(b))}, "Line");
}

void CollisionEnvironment::point(Vector3 p) {
  Vector2 q = xy(currentFrame().applyToPoint(p));
  add(Segment{q, q}, "Point");
}

void CollisionEnvironment::circle(Vector3 center, double radius) {
  if (!finite(center) || !std::isfinite(radius)) fail(where("Circle"), "the centre and radius must be finite");
  radius = std::abs(radius);  // as every target draws it (a negative radius is its magnitude)
  Frame f = currentFrame();
  if (isSimilarity(xy(f.right), xy(f.heading))) {
    add(Circle{xy(f.applyToPoint(center)), radius * xy(f.right).length()}, "Circle");
    return;
  }
  // An ellipse: the full arc that starts at the circle's leftmost point.
  Frame start = f * Frame::translation(center - Vector3{radius, 0, 0});
  Vector3 size = f.size();
  double tolerance = kFlattenTolerance * 2 * radius * std::max(size.x, size.y);
  if (!(tolerance > 0)) {
    add(Segment{xy(f.applyToPoint(center)), xy(f.applyToPoint(center))}, "Circle");
    return;
  }
  std::vector<Vector2> ring = flattenArc(radius, 360, tolerance, start);
  ring.pop_back();  // the closing point repeats the first
  add(Polygon{std::move(ring)}, "Circle");
}

void CollisionEnvironment::polygon(std::span<const Vector3> points) {
  if (points.empty()) fail(where("Polygon"), "needs at least one point");
  Frame f = currentFrame();
  Polygon p;
  for (Vector3 v : points) p.points.push_back(xy(f.applyToPoint(v)));
  add(std::move(p), "Polygon");
}

void CollisionEnvironment::arc(double radius, double degrees) {
  if (!std::isfinite(radius) || !std::isfinite(degrees)) fail(where("Arc"), "the radius and angle must be finite");
  Frame f = currentFrame();
  Vector3 size = f.size();
  double tolerance = kFlattenTolerance * 2 * std::abs(radius) * std::max(size.x, size.y);
  if (!(tolerance > 0) || degrees == 0) {
    point({0, 0, 0});
    return;
  }
  std::vector<Shape> shapes;
  appendPolyline(flattenArc(radius, degrees, tolerance, f), shapes);
  for (Shape& s : shapes) add(std::move(s), "Arc");
}

void CollisionEnvironment::bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) {
  if (!finite(p0) || !finite(p1) || !finite(p2) || !finite(p3) || !std::isfinite(mint) || !std::isfinite(maxt))
    fail(where("Bezier"), "the control points and parameters must be finite");
  Frame f = currentFrame();
  Box box;
  for (Vector3 p : {p0, p1, p2, p3}) box.add(xy(f.applyToPoint(p)));
  double tolerance = kFlattenTolerance * std::max(box.max.x - box.min.x, box.max.y - box.min.y);
  if (!(tolerance > 0)) {
    point(p0);
    return;
  }
  std::vector<Shape> shapes;
  appendPolyline(flattenBezier(p0, p1, p2, p3, mint, maxt, tolerance, f), shapes);
  for (Shape& s : shapes) add(std::move(s), "Bezier");
}

void CollisionEnvironment::setParameter(int key, double value) {
  if (key != k::GrowGrid) return;  // the modules' rendering parameters mean nothing here
  if (value != 0 && value != 1) fail(where("setParameter(kGrowGrid)"), "the value must be 0 or 1");
  growGrid_ = value == 1;
}

void CollisionEnvironment::beginModule(ModuleId id) {
  Environment::beginModule(id);
  pending_.clear();
}

void CollisionEnvironment::endModule() {
  Environment::endModule();
  pending_.clear();
}

// --- collides ---

CollisionEnvironment::Request CollisionEnvironment::parseRequest(const Args& args, const char* method) const {
  Request r;
  size_t i = 0;
  // The module (null: the one drawing), then ignoreModule or the ids (null: neither), then the flag.
  if (i < args.size() && args[i].is<ModuleRef>()) r.owner = args[i++].get<ModuleRef>()->id;
  else if (i < args.size() && args[i].isNull()) ++i;
  if (i < args.size() && args[i].is<ModuleRef>()) {
    r.ignore = args[i++].get<ModuleRef>()->id;
  } else if (i < args.size() && args[i].is<Args>()) {
    r.onlyIds = true;
    for (const Variant& id : *args[i].get<Args>()) {
      const std::string* s = id.get<std::string>();
      if (!s) fail(method, "argument " + std::to_string(i + 1) + " must be a list of obstacle ids (strings)");
      r.ids.push_back(*s);
    }
    ++i;
  } else if (i < args.size() && args[i].isNull()) {
    ++i;
  }
  if (i < args.size()) {
    double flag = numberArg(args, i, method);
    if (flag == k::DontAddGeometry) r.add = false;
    else if (flag != 0) fail(method, "argument " + std::to_string(i + 1) + " must be kDontAddGeometry or 0");
    ++i;
  }
  if (i < args.size())
    fail(method, "argument " + std::to_string(i + 1) +
                     " is unexpected: collides([module][, ignoreModule | [ids…]][, kDontAddGeometry])");
  if (r.owner == 0) r.owner = currentModule();
  if (r.owner == 0)
    fail(method, "no module: call it while a module renders into the environment, or pass the module");
  return r;
}

bool CollisionEnvironment::outsideScene(const Shape& shape) const {
  if (growGrid_) return false;
  auto scene = host().sceneBounds();
  if (!scene) return false;
  Box wall{xy(scene->first), xy(scene->second)};
  Box b = bounds(shape);
  double eps = index_.epsilon(shape);
  return b.min.x < wall.min.x - eps || b.min.y < wall.min.y - eps || b.max.x > wall.max.x + eps ||
         b.max.y > wall.max.y + eps;
}

bool CollisionEnvironment::test(const std::vector<Shape>& shapes, const Request& r, uint64_t standIn) const {
  CollisionIndex::Exclusion leftOut{{r.owner, r.ignore ? r.ignore : r.owner, standIn}, true};
  for (const Shape& s : shapes) {
    if (r.onlyIds ? index_.query(s, r.ids) : index_.query(s, leftOut) || outsideScene(s)) return true;
  }
  return false;
}

void CollisionEnvironment::store(const std::vector<Shape>& shapes, const Request& r) {
  for (const Shape& s : shapes) index_.insert(s, r.owner);
}

bool CollisionEnvironment::collides(const Args& args) { return collides(args, "collides"); }

bool CollisionEnvironment::collides(const Args& args, const char* method) {
  Request r = parseRequest(args, method);
  std::vector<Shape> shapes = std::move(pending_);
  pending_.clear();
  bool hit = test(shapes, r, r.owner);
  if (r.add) store(shapes, r);
  return hit;
}

// --- delayed queries (Section 6.2) ---

void CollisionEnvironment::delayedQuery(const Args& input, const Callback& callback) {
  // envParams may be one value (a module) or an array of collides()'s arguments.
  Args args = input.size() == 1 && input[0].is<Args>() ? *input[0].get<Args>() : input;
  Request r = parseRequest(args, "delayedQuery");
  delayed_.push_back({r, std::move(pending_), callback});
  pending_.clear();
}

void CollisionEnvironment::endEnvironmentPass() {
  std::vector<Delayed> queries = std::move(delayed_);
  delayed_.clear();
  // Every query's shapes go in first, so that each is judged against all the others; those
  // not to be kept are stored under a temporary owner and taken out again.
  for (size_t i = 0; i < queries.size(); ++i) {
    const Delayed& q = queries[i];
    if (q.request.onlyIds) continue;
    for (const Shape& s : q.shapes) index_.insert(s, q.request.add ? q.request.owner : kTemporaryOwner + i);
  }
  std::vector<bool> hit(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) {
    const Delayed& q = queries[i];
    uint64_t self = q.request.add || q.request.onlyIds ? q.request.owner : kTemporaryOwner + i;
    hit[i] = test(q.shapes, q.request, self);
  }
  for (size_t i = 0; i < queries.size(); ++i) {
    const Request& r = queries[i].request;
    if (r.onlyIds && r.add) store(queries[i].shapes, r);
    if (!r.onlyIds && !r.add) index_.removeOwner(kTemporaryOwner + i);
  }
  for (size_t i = 0; i < queries.size(); ++i) {
    if (!hit[i]) continue;
    const Callback& c = queries[i].callback;
    host().call(c, c.params.empty() ? Args{true} : c.params);
  }
}

void CollisionEnvironment::removeModule(ModuleId id) {
  suspended_.erase(id);
  index_.removeOwner(id);
  std::erase_if(delayed_, [&](const Delayed& d) { return d.request.owner == id; });
}

void CollisionEnvironment::suspendModule(ModuleId id) {
  std::vector<std::pair<Shape, std::string>> shapes;
  index_.forEach([&](const Shape& shape, uint64_t owner, std::string_view shapeId) {
    if (owner == id) shapes.emplace_back(shape, std::string(shapeId));
  });
  removeModule(id);
  if (!shapes.empty()) suspended_[id] = std::move(shapes);
}

void CollisionEnvironment::resumeModule(ModuleId id) {
  auto it = suspended_.find(id);
  if (it == suspended_.end()) return;
  for (const auto& [shape, shapeId] : it->second) index_.insert(shape, id, shapeId);
  suspended_.erase(it);
}

// --- obstacles and the boundary ---

std::vector<Shape> CollisionEnvironment::drawn(const GeometryRef& geometry, const char* method) {
  if (!geometry.calls) fail(method, "the geometry is empty");
  // The geometry draws itself into this environment, in scene coordinates, outside any module.
  std::vector<Shape> saved = std::move(pending_);
  pending_.clear();
  pushMatrix();
  loadIdentity();
  try {
    renderGeometry(geometry, *this);
  } catch (const std::exception& e) {
    popMatrix();
    pending_ = std::move(saved);
    fail(method, e.what());
  }
  popMatrix();
  std::vector<Shape> shapes = std::move(pending_);
  pending_ = std::move(saved);
  if (shapes.empty()) fail(method, "the geometry draws nothing");
  return shapes;
}

std::vector<Polygon> CollisionEnvironment::outline(const GeometryRef& geometry, const char* method) {
  std::vector<Shape> shapes = drawn(geometry, method);
  const std::string why = "a boundary is made of closed outlines (polygons, circles, or lines joined end to end)";
  Box box;
  for (const Shape& s : shapes) box.add(bounds(s));
  double join = kJoinTolerance * std::max(box.magnitude(), 1e-300);
  std::vector<Polygon> rings;
  Polygon chain;  // lines joined end to end, until they return to where they started
  auto closeChain = [&] {
    if (chain.points.empty()) return;
    if ((chain.points.front() - chain.points.back()).length() > join)
      fail(method, why + "; its lines do not close (they end away from where they start)");
    chain.points.pop_back();
    if (chain.points.size() < 3) fail(method, "a closed outline of the boundary needs at least 3 points");
    rings.push_back(std::move(chain));
    chain = {};
  };
  for (const Shape& s : shapes) {
    if (auto* seg = std::get_if<Segment>(&s)) {
      if (!chain.points.empty() && (chain.points.back() - seg->a).length() > join) closeChain();
      if (chain.points.empty()) chain.points.push_back(seg->a);
      chain.points.push_back(seg->b);
      if (chain.points.size() > 3 && (chain.points.front() - chain.points.back()).length() <= join) closeChain();
      continue;
    }
    closeChain();
    if (auto* p = std::get_if<Polygon>(&s)) {
      if (p->points.size() < 3) fail(method, "a boundary polygon needs at least 3 points");
      rings.push_back(*p);
    } else {
      const Circle& c = std::get<Circle>(s);
      if (!(c.radius > 0)) fail(method, "a boundary circle has radius 0");
      rings.push_back(ringOf(c));
    }
  }
  closeChain();
  return rings;
}

void CollisionEnvironment::addObstacle(const Args& args) {
  const char* method = "addObstacle";
  if (args.empty() || !args[0].is<GeometryRef>()) fail(method, "argument 1 must be a Geometry");
  const GeometryRef& geometry = *args[0].get<GeometryRef>();
  bool rendered = true;
  std::string id = kObstacleId;
  for (size_t i = 1; i < args.size(); ++i) {
    if (const std::string* s = args[i].get<std::string>()) {
      if (s->empty()) fail(method, "argument " + std::to_string(i + 1) + ": the id is empty");
      id = *s;
    } else if (numberArg(args, i, method) == k::DontRenderGeometry) {
      rendered = false;
    } else if (*args[i].get<double>() != 0) {
      fail(method, "argument " + std::to_string(i + 1) + " must be kDontRenderGeometry or an id");
    }
  }
  if (id == CollisionIndex::kBoundaryId) {
    index_.setBoundary(outline(geometry, method), true);
  } else {
    for (const Shape& s : drawn(geometry, method))
      for (const Segment& wall : wallsOf(s)) index_.insert(wall, 0, id);
  }
  if (rendered) obstacles_.push_back({geometry, true});
}

void CollisionEnvironment::setBoundary(const Args& args) {
  const char* method = "setBoundary";
  GeometryRef geometry;
  if (!args.empty() && args[0].is<std::string>()) {
    try {
      geometry.calls = std::make_shared<CommandList>(loadGeometryFile(host().resolve(*args[0].get<std::string>())));
    } catch (const std::exception& e) {
      fail(method, e.what());
    }
  } else if (!args.empty() && args[0].is<GeometryRef>()) {
    geometry = *args[0].get<GeometryRef>();
  } else {
    fail(method, "argument 1 must be a Geometry or the name of a shape file (.svg)");
  }
  bool inside = true;
  if (args.size() > 1) {
    double flag = numberArg(args, 1, method);
    if (flag == k::BoundaryOutside) inside = false;
    else if (flag != 0) fail(method, "argument 2 must be kBoundaryOutside or 0");
  }
  if (args.size() > 2) fail(method, "takes a Geometry (or a file name) and an optional kBoundaryOutside");
  index_.setBoundary(outline(geometry, method), inside);
}

void CollisionEnvironment::reset() {
  index_.clear();
  pending_.clear();
  delayed_.clear();
  obstacles_.clear();
}

// --- query, render ---

Args CollisionEnvironment::query(const Args& input) {
  if (input.empty()) return {collides({}, "query") ? 1.0 : 0.0};
  const std::string* what = input[0].get<std::string>();
  if (input.size() > 1 || !what || *what != "stored")
    fail("query", "the only argument it takes is \"stored\" (no argument: whether what the module just drew collides)");
  // Obstacles are the shapes of owner 0; the modules are the other owners.
  size_t obstacles = index_.countOf(0);
  size_t modules = index_.ownerCount() - (obstacles > 0 ? 1 : 0);
  return {"shapes", double(index_.size()), "modules", double(modules), "obstacles", double(obstacles)};
}

bool CollisionEnvironment::render(RenderAPI& api) {
  bool any = false;
  for (const Obstacle& o : obstacles_)
    if (o.rendered) {
      renderGeometry(o.geometry, api);
      any = true;
    }
  return any;
}

}  // namespace deco
