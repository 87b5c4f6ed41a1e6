#include "studio/scene_flattener.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "core/constants.h"
#include "render/normals.h"
#include "render/path_canvas.h"
#include "render/scene3d.h"
#include "studio/scene_diff.h"

namespace deco {
namespace {

// Thrown by a Flattener in 2D mode that meets what makes the scene 3D.
struct SceneIs3D {};

// The largest vertex count of a Mesh op: its indices are exact as f32.
constexpr size_t kMaxMeshOpVertices = size_t{1} << 24;

class Flattener : public PathCanvas {
 public:
  Flattener(const Scene& scene, bool threeD, std::vector<ModuleOps>& out, TintedImages& tinted,
            std::vector<std::pair<uint32_t, const Image*>>& newImages)
      : PathCanvas(scene.instances, Frame::identity(), scene.images.get()),
        threeD_(threeD),
        modules_(out),
        tinted_(tinted),
        newImages_(newImages) {
    modules_.clear();
  }

  // While skipping, primitives draw nothing: the calls only move the transform and style on.
  bool skipping = false;
  // The module entry of `id`, made if there is none; true if it was new.
  bool adopt(uint32_t id, ModuleOps&& ops) {
    auto [it, added] = index_.try_emplace(id, modules_.size());
    if (!added) return false;
    modules_.push_back(std::move(ops));
    modules_.back().id = id;
    pick_.resize(modules_.size(), kPickUnknown);  // where its ops left it is not known here
    return true;
  }
  bool has(uint32_t id) const { return index_.count(id) > 0; }
  // A hash of what a module's drawing depends on besides its own calls: the transform and the
  // style it starts with.
  uint64_t entryKey() const {
    Frame f = currentFrame();
    const Style& s = currentStyle();
    double values[] = {f.right.x,    f.right.y,    f.right.z,    f.heading.x,  f.heading.y,  f.heading.z,
                       f.up.x,       f.up.y,       f.up.z,       f.position.x, f.position.y, f.position.z,
                       s.stroke.r,   s.stroke.g,   s.stroke.b,   s.stroke.a,   s.fill.r,     s.fill.g,
                       s.fill.b,     s.fill.a,     s.lineWidth};
    uint64_t h = hashDoubles(values, 0x51ed270b27a1f3c9ull);
    if (!threeD_) return h;
    std::vector<float> materials;
    putMaterials(materials, surfaceMaterials(s));
    std::vector<double> wide(materials.begin(), materials.end());
    return hashDoubles(wide, h);
  }
  static uint64_t hashDoubles(std::span<const double> values, uint64_t h) {
    for (double v : values) {
      uint64_t bits;
      std::memcpy(&bits, &v, 8);
      h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 33;
    }
    return h;
  }

  void line(Vector3 a, Vector3 b) override {
    if (skipping) return;
    if (!threeD_) return PathCanvas::line(a, b);
    Frame ctm = currentFrame();
    Vector3 p = ctm.applyToPoint(a), q = ctm.applyToPoint(b);
    const Style& style = currentStyle();
    if (!isFinite(p) || !isFinite(q) || !(style.stroke.a > 0 && style.lineWidth > 0)) return;
    std::vector<float>& ops = shapeOps(style);
    put(ops, WireOp::Segment), put(ops, p), put(ops, q);
  }
  // Circles, points, arcs and Béziers are 2D drawing: not part of a 3D view (render/scene3d.h).
  void circle(Vector3 c, double r) override {
    if (!skipping && !threeD_) PathCanvas::circle(c, r);
  }
  void point(Vector3 p) override {
    if (!skipping && !threeD_) PathCanvas::point(p);
  }
  void arc(double radius, double degrees) override {
    if (!skipping && !threeD_) PathCanvas::arc(radius, degrees);
  }
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) override {
    if (!skipping && !threeD_) PathCanvas::bezier(p0, p1, p2, p3, mint, maxt);
  }
  // A polygon: a Facet (render/scene3d.h's rule: corners in scene coordinates, Newell's normal;
  // one with a corner that is not finite or with no area is left out).
  void polygon(std::span<const Vector3> points) override {
    if (skipping) return;
    Frame ctm = currentFrame();
    corners_.clear();
    for (Vector3 p : points) {
      Vector3 q = ctm.applyToPoint(p);
      if (!isFinite(q)) break;
      if (q.z != 0) {
        if (!threeD_) throw SceneIs3D{};
        module().solid = true;
      }
      corners_.push_back(q);
    }
    if (!threeD_) return PathCanvas::polygon(points);
    if (corners_.size() < 3 || corners_.size() < points.size()) return;
    std::optional<Vector3> normal = polygonNormal(corners_);
    if (!normal) return;
    std::vector<float>& ops = surfaceOps();
    put(ops, WireOp::Facet, static_cast<float>(corners_.size()));
    put(ops, *normal);
    for (Vector3 q : corners_) put(ops, q);
  }
  // A mesh: a Mesh op, positions and normals under the transform; triangles with a corner that is
  // not finite are left out. Over kMaxMeshOpVertices vertices, Mesh ops of three vertices per
  // triangle.
  void mesh(const MeshView& mesh) override {
    if (skipping) return;
    if (!threeD_) throw SceneIs3D{};
    module().solid = true;
    Frame ctm = currentFrame(), inverse = ctm.inverse();
    size_t nv = mesh.positions.size();
    std::vector<float> positions(3 * nv), normals(3 * nv);
    std::vector<char> finite(nv);
    for (size_t i = 0; i < nv; ++i) {
      Vector3 p = ctm.applyToPoint(mesh.positions[i]), n = transformNormal(inverse, mesh.normals[i]);
      finite[i] = isFinite(p) && isFinite(n);
      float* at = &positions[3 * i];
      at[0] = static_cast<float>(p.x), at[1] = static_cast<float>(p.y), at[2] = static_cast<float>(p.z);
      at = &normals[3 * i];
      at[0] = static_cast<float>(n.x), at[1] = static_cast<float>(n.y), at[2] = static_cast<float>(n.z);
    }
    std::vector<uint32_t> kept;
    kept.reserve(mesh.triangles.size());
    for (size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
      const uint32_t* c = &mesh.triangles[t];
      if (finite[c[0]] && finite[c[1]] && finite[c[2]]) kept.insert(kept.end(), c, c + 3);
    }
    std::vector<float>& ops = surfaceOps();
    if (nv <= kMaxMeshOpVertices) return putMesh(ops, positions, normals, kept);
    constexpr size_t kChunk = kMaxMeshOpVertices / 3;  // triangles of three vertices of their own
    for (size_t first = 0; first < kept.size(); first += 3 * kChunk) {
      size_t end = std::min(kept.size(), first + 3 * kChunk);
      std::vector<float> p, n;
      std::vector<uint32_t> corners;
      for (size_t c = first; c < end; ++c) {
        p.insert(p.end(), &positions[3 * kept[c]], &positions[3 * kept[c]] + 3);
        n.insert(n.end(), &normals[3 * kept[c]], &normals[3 * kept[c]] + 3);
        corners.push_back(static_cast<uint32_t>(c - first));
      }
      putMesh(ops, p, n, corners);
    }
  }

  // The display list's entry `e` is drawn next, into the op list of its id. An entry with a
  // kRenderID or handle flags makes its module even when it draws nothing.
  void beginEntry(const DisplayEntry& e) {
    entry_ = &e;
    current_ = kNone;
    if (!skipping && (e.renderId != 0 || e.flags != 0)) module();
  }
  // The display list's run `run` of the entry is drawn next.
  void beginRun(const DisplayRun& run) { pickable_ = run.pickable(); }
  // The entry's attributes come from the display list; the blend parameters are left to the file
  // exports (the page composites images Normal).
  void setParameter(int, double) override {}

 protected:
  void emitPath(const Path& path, const Style& style, PathKind kind) override {
    const auto& s = path.segments;
    bool linesOnly = true;
    for (size_t i = 1; i < s.size(); ++i)
      if (s[i].type != PathSegment::Type::Line && !(i + 1 == s.size() && s[i].type == PathSegment::Type::Close))
        linesOnly = false;
    bool closed = s.size() > 1 && s.back().type == PathSegment::Type::Close;
    size_t points = s.size() - (closed ? 1 : 0);
    std::vector<float>& ops = shapeOps(style);
    if (kind == PathKind::Stroke && linesOnly && !closed && points >= 2) {
      put(ops, WireOp::Polyline, static_cast<float>(points));
      for (size_t i = 0; i < points; ++i) put(ops, s[i].points[0]);
    } else if (kind == PathKind::FillStroke && linesOnly && points >= 1) {
      put(ops, WireOp::Polygon, static_cast<float>(points));
      for (size_t i = 0; i < points; ++i) put(ops, s[i].points[0]);
    } else if (kind == PathKind::Stroke && s.size() == 2 && s[1].type == PathSegment::Type::Cubic) {
      put(ops, WireOp::Bezier);
      put(ops, s[0].points[0]);
      put(ops, s[1].points[0]), put(ops, s[1].points[1]), put(ops, s[1].points[2]);
    } else {
      put(ops, WireOp::Path, kind == PathKind::FillStroke ? 1.0f : 0.0f);
      size_t countAt = ops.size();
      ops.push_back(0);
      for (const PathSegment& seg : s) {
        switch (seg.type) {
          case PathSegment::Type::Move: put(ops, WireSegment::Move), put(ops, seg.points[0]); break;
          case PathSegment::Type::Line: put(ops, WireSegment::Line), put(ops, seg.points[0]); break;
          case PathSegment::Type::Cubic:
            put(ops, WireSegment::Cubic), put(ops, seg.points[0]), put(ops, seg.points[1]), put(ops, seg.points[2]);
            break;
          case PathSegment::Type::Close: put(ops, WireSegment::Close); break;
        }
      }
      ops[countAt] = static_cast<float>(ops.size() - countAt - 1);
    }
  }
  void emitLine(Vector2 a, Vector2 b, const Style& style) override {
    std::vector<float>& ops = shapeOps(style);
    if (a == b) {
      put(ops, WireOp::Point), put(ops, a);
    } else {
      put(ops, WireOp::Polyline, 2.0f), put(ops, a), put(ops, b);
    }
  }
  void emitCircle(Vector2 center, double radius, const Style& style) override {
    std::vector<float>& ops = shapeOps(style);
    put(ops, WireOp::Circle), put(ops, center);
    ops.push_back(static_cast<float>(radius));
  }
  void emitImage(uint32_t id, const Image& image, const Affine2& m, const Style& style,
                 const ImageBlending& blending) override {
    if (skipping || threeD_) return;
    TintedImages::Entry entry = tinted_.get(id, image, tintOf(style, blending));
    if (entry.isNew) newImages_.emplace_back(static_cast<uint32_t>(entry.index), entry.image);
    std::vector<float>& ops = pickOps();
    put(ops, WireOp::Image, static_cast<float>(entry.index));
    for (double v : {m.xx, m.yx, m.xy, m.yy, m.x0, m.y0}) ops.push_back(static_cast<float>(v));
  }

 private:
  template <class E>
  static void put(std::vector<float>& ops, E op) {
    ops.push_back(static_cast<float>(static_cast<int>(op)));
  }
  template <class E>
  static void put(std::vector<float>& ops, E op, float operand) {
    put(ops, op);
    ops.push_back(operand);
  }
  static void put(std::vector<float>& ops, Vector2 p) {
    ops.push_back(static_cast<float>(p.x));
    ops.push_back(static_cast<float>(p.y));
  }
  static void put(std::vector<float>& ops, Vector3 p) {
    for (double v : {p.x, p.y, p.z}) ops.push_back(static_cast<float>(v));
  }
  static void putMesh(std::vector<float>& ops, std::span<const float> positions, std::span<const float> normals,
                      std::span<const uint32_t> corners) {
    put(ops, WireOp::Mesh, static_cast<float>(positions.size() / 3));
    ops.push_back(static_cast<float>(corners.size() / 3));
    ops.insert(ops.end(), positions.begin(), positions.end());
    ops.insert(ops.end(), normals.begin(), normals.end());
    for (uint32_t c : corners) ops.push_back(static_cast<float>(c));
  }

 public:
  // A Material op's operands: front, then back.
  static void putMaterials(std::vector<float>& ops, const SurfaceMaterials& m) {
    for (const Material* face : {&m.front, &m.back}) {
      for (const Color* c : {&face->ambient, &face->diffuse, &face->specular, &face->emission})
        for (double v : {c->r, c->g, c->b, c->a}) ops.push_back(static_cast<float>(v));
      ops.push_back(static_cast<float>(face->shininess));
    }
  }

 private:
  // The module's op list for a surface, with a Material op first when the surfaces' materials
  // changed since its last one.
  std::vector<float>& surfaceOps() {
    std::vector<float>& ops = pickOps();
    SurfaceMaterials m = surfaceMaterials(currentStyle());
    if (!materialsKnown_ || !(m == lastMaterials_)) {
      put(ops, WireOp::Material);
      putMaterials(ops, m);
      lastMaterials_ = m;
      materialsKnown_ = true;
    }
    return ops;
  }

  void select(uint32_t id) {
    auto [it, added] = index_.try_emplace(id, modules_.size());
    if (added) {
      modules_.emplace_back();
      modules_.back().id = id;
    }
    current_ = it->second;
    if (pick_.size() < modules_.size()) pick_.resize(modules_.size(), kPickUnknown);
    if (added) pick_[current_] = 0;
    styleVersion_ = 0;  // each visit of a module restates its style
    stateKnown_ = false;
    materialsKnown_ = false;
  }
  ModuleOps& module() {
    if (current_ == kNone) {
      select(entry_->id);
      ModuleOps& m = modules_[current_];
      if (entry_->renderId != 0) m.renderId = entry_->renderId;
      m.flags |= entry_->flags;
    }
    return modules_[current_];
  }
  // The module's op list for a shape, with a Pick op first when its pickability changes.
  std::vector<float>& pickOps() {
    ModuleOps& m = module();
    char& state = pick_[current_];
    if (state != static_cast<char>(pickable_)) {
      put(m.ops, WireOp::Pick, pickable_ ? 1.0f : 0.0f);
      state = static_cast<char>(pickable_);
    }
    return m.ops;
  }
  // The module's op list, with a style op first when the style changed since its last shape.
  std::vector<float>& shapeOps(const Style& style) {
    pickOps();
    ModuleOps& m = module();
    if (!stateKnown_ || styleVersion() != styleVersion_) {
      styleVersion_ = styleVersion();
      if (!stateKnown_ || !(style == lastStyle_)) {
        put(m.ops, WireOp::Style);
        for (const Color& c : {style.stroke, style.fill})
          for (double v : {c.r, c.g, c.b, c.a}) m.ops.push_back(static_cast<float>(v));
        m.ops.push_back(static_cast<float>(style.lineWidth));
        lastStyle_ = style;
        stateKnown_ = true;
      }
    }
    return m.ops;
  }

  std::vector<ModuleOps>& modules_;
  TintedImages& tinted_;
  std::vector<std::pair<uint32_t, const Image*>>& newImages_;
  std::unordered_map<uint32_t, size_t> index_;
  static constexpr size_t kNone = ~size_t{0};
  size_t current_ = kNone;  // index into modules_
  const DisplayEntry* entry_ = nullptr;  // the entry being drawn
  bool pickable_ = false;                 // the run being drawn is a pickable handle's
  static constexpr char kPickUnknown = 2;
  std::vector<char> pick_;  // per module: 0 / 1 as its last Pick op left it, kPickUnknown
  uint64_t styleVersion_ = 0;
  bool stateKnown_ = false;
  Style lastStyle_;
  bool threeD_;
  bool materialsKnown_ = false;
  SurfaceMaterials lastMaterials_;
  std::vector<Vector3> corners_;
};

// The Light ops of a 3D scene's lights (render/lighting.h sceneLights).
std::vector<float> lightOps(const Scene& scene) {
  std::vector<float> ops;
  SceneLights lights = sceneLights(scene);
  for (size_t i = 0; i < lights.size(); ++i) {
    if (!lights[i]) continue;
    const Light& l = lights[i]->light;
    Vector3 w = lights[i]->where;
    ops.push_back(static_cast<float>(static_cast<int>(WireOp::Light)));
    for (double v : {static_cast<double>(i), w.x, w.y, w.z, l.position.w, l.ambient.r, l.ambient.g, l.ambient.b,
                     l.diffuse.r, l.diffuse.g, l.diffuse.b, l.specular.r, l.specular.g, l.specular.b,
                     l.attenuation.x, l.attenuation.y, l.attenuation.z})
      ops.push_back(static_cast<float>(v));
  }
  return ops;
}

}  // namespace

namespace {

// Whether an entry's drawing can be taken from the previous frame when its calls are the same: a
// whole BeginModule/EndModule group with no instances, no nested group, no kModuleID, and the
// matrix stack balanced (never popped below where it started).
bool cacheable(std::span<const double> group) {
  if (group.size() < 3 || static_cast<Op>(static_cast<int>(group[0])) != Op::BeginModule ||
      static_cast<Op>(static_cast<int>(group.back())) != Op::EndModule)
    return false;
  int depth = 0;
  for (size_t at = commandLength(group, 0), length; at + 1 < group.size(); at += length) {
    length = commandLength(group, at);
    if (at + length >= group.size()) return false;  // cut short: replay reports it
    switch (static_cast<Op>(static_cast<int>(group[at]))) {
      case Op::BeginModule: case Op::BeginInstance: case Op::EndInstance: case Op::DrawInstance: return false;
      case Op::PushMatrix: ++depth; break;
      case Op::PopMatrix:
        if (--depth < 0) return false;
        break;
      case Op::SetParameter:
        if (static_cast<int>(group[at + 1]) == k::ModuleID) return false;
        break;
      default: break;
    }
  }
  return depth == 0;
}

// The cache key of a cacheable group drawn from `start` (Flattener::entryKey): its calls and the
// meshes they name (each by its serial: an Op::Mesh names a mesh by its index in the frame's
// table, which another frame's mesh may have too).
uint64_t groupKey(std::span<const double> group, std::span<const MeshRef> meshes, uint64_t start) {
  uint64_t h = Flattener::hashDoubles(group, start);
  std::vector<double> serials;
  for (size_t at = 0; at < group.size(); at += commandLength(group, at))
    if (static_cast<Op>(static_cast<int>(group[at])) == Op::Mesh)
      serials.push_back(static_cast<double>(meshAt(meshes, group[at + 1])->serial));
  return Flattener::hashDoubles(serials, h);
}

}  // namespace

SceneFlattener::SceneFlattener() = default;
SceneFlattener::~SceneFlattener() = default;

const std::vector<ModuleOps>& SceneFlattener::flatten(const Scene& scene) {
  try {
    bool guess = is3D_ || (scene.sceneBBox && scene.sceneBBox->min.z < scene.sceneBBox->max.z);
    if (!flattenIn(scene, guess)) {
      // The other mode: nothing of the previous frame's ops applies.
      current_.clear();
      previous_.clear();
      cache_.clear();
      nextCache_.clear();
      flattenIn(scene, !guess);
    }
  } catch (...) {
    current_.clear();
    previous_.clear();
    cache_.clear();
    nextCache_.clear();
    throw;
  }
  return current_;
}

// Flattens `scene` in 2D or 3D mode; false when the scene turns out to be of the other kind.
bool SceneFlattener::flattenIn(const Scene& scene, bool threeD) {
  std::swap(current_, previous_);
  std::swap(cache_, nextCache_);  // cache_ now describes previous_
  nextCache_.clear();
  reused_ = 0;
  {
    DisplayList shown(scene);
    Flattener f(scene, threeD, current_, tinted_, newImages_);
    std::span<const double> data = scene.frame.data;
    std::span<const std::string> strings = scene.frame.strings;
    std::span<const MeshRef> meshes = scene.frame.meshes;
    for (const DisplayEntry& e : shown.entries()) {
      std::span<const double> group = data.subspan(e.begin, e.end - e.begin);
      bool reusable = cacheable(group) && !f.has(e.id);
      uint64_t key = reusable ? groupKey(group, meshes, f.entryKey()) : 0;
      auto hit = reusable ? cache_.find(e.id) : cache_.end();
      if (hit != cache_.end() && hit->second.key == key) {
        f.skipping = true;
        f.beginEntry(e);
        replay(group, strings, meshes, f);
        f.skipping = false;
        f.adopt(e.id, std::move(previous_[hit->second.index]));
        ++reused_;
      } else {
        f.beginEntry(e);
        try {
          for (const DisplayRun& run : shown.runsOf(e)) {
            f.beginRun(run);
            replay(data.subspan(run.begin, run.end - run.begin), strings, meshes, f);
          }
        } catch (const SceneIs3D&) {
          return false;
        }
      }
      if (reusable && f.has(e.id)) nextCache_[e.id] = {key, current_.size() - 1};
    }
    // Each module's rank: that of its first entry in the draw order.
    std::unordered_map<uint32_t, size_t> rank;
    for (size_t i : shown.drawOrder()) rank.try_emplace(shown.entries()[i].id, rank.size());
    for (ModuleOps& m : current_) m.drawRank = rank.at(m.id);
    if (threeD) {
      bool boxed = scene.sceneBBox && scene.sceneBBox->min.z < scene.sceneBBox->max.z;
      if (!boxed && std::none_of(current_.begin(), current_.end(), [](const ModuleOps& m) { return m.solid; }))
        return false;
      ModuleOps lights{.id = kLightsId, .drawRank = rank.size(), .ops = lightOps(scene)};
      if (!lights.ops.empty()) current_.push_back(std::move(lights));
    }
    for (ModuleOps& m : current_)
      if (m.hash == 0) m.hash = hashModule(m);
  }
  is3D_ = threeD;
  return true;
}

std::vector<ModuleOps> flattenScene(const Scene& scene) {
  SceneFlattener flattener;
  return flattener.flatten(scene);
}

std::vector<uint32_t> drawOrder(const std::vector<ModuleOps>& modules) {
  std::vector<const ModuleOps*> byRank;
  byRank.reserve(modules.size());
  for (const ModuleOps& m : modules) byRank.push_back(&m);
  std::stable_sort(byRank.begin(), byRank.end(),
                   [](const ModuleOps* a, const ModuleOps* b) { return a->drawRank < b->drawRank; });
  std::vector<uint32_t> order;
  order.reserve(modules.size());
  for (const ModuleOps* m : byRank) order.push_back(m->id);
  return order;
}

}  // namespace deco
