#include "studio/scene_flattener.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "core/constants.h"
#include "render/path_canvas.h"
#include "studio/scene_diff.h"

namespace deco {
namespace {

class Flattener : public PathCanvas {
 public:
  Flattener(const Scene& scene, std::vector<ModuleOps>& out, TintedImages& tinted,
            std::vector<std::pair<uint32_t, const Image*>>& newImages)
      : PathCanvas(scene.instances, Frame::identity(), scene.images.get()),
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
    return hashDoubles(values, 0x51ed270b27a1f3c9ull);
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
    if (!skipping) PathCanvas::line(a, b);
  }
  void circle(Vector3 c, double r) override {
    if (!skipping) PathCanvas::circle(c, r);
  }
  void point(Vector3 p) override {
    if (!skipping) PathCanvas::point(p);
  }
  void polygon(std::span<const Vector3> points) override {
    if (!skipping) PathCanvas::polygon(points);
  }
  void arc(double radius, double degrees) override {
    if (!skipping) PathCanvas::arc(radius, degrees);
  }
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double mint, double maxt) override {
    if (!skipping) PathCanvas::bezier(p0, p1, p2, p3, mint, maxt);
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
    if (skipping) return;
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
};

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

}  // namespace

SceneFlattener::SceneFlattener() = default;
SceneFlattener::~SceneFlattener() = default;

const std::vector<ModuleOps>& SceneFlattener::flatten(const Scene& scene) {
  std::swap(current_, previous_);
  std::swap(cache_, nextCache_);  // cache_ now describes previous_
  nextCache_.clear();
  reused_ = 0;
  try {
    DisplayList shown(scene);
    Flattener f(scene, current_, tinted_, newImages_);
    std::span<const double> data = scene.frame.data;
    std::span<const std::string> strings = scene.frame.strings;
    for (const DisplayEntry& e : shown.entries()) {
      std::span<const double> group = data.subspan(e.begin, e.end - e.begin);
      bool reusable = cacheable(group) && !f.has(e.id);
      uint64_t key = reusable ? Flattener::hashDoubles(group, f.entryKey()) : 0;
      auto hit = reusable ? cache_.find(e.id) : cache_.end();
      if (hit != cache_.end() && hit->second.key == key) {
        f.skipping = true;
        f.beginEntry(e);
        replay(group, strings, f);
        f.skipping = false;
        f.adopt(e.id, std::move(previous_[hit->second.index]));
        ++reused_;
      } else {
        f.beginEntry(e);
        for (const DisplayRun& run : shown.runsOf(e)) {
          f.beginRun(run);
          replay(data.subspan(run.begin, run.end - run.begin), strings, f);
        }
      }
      if (reusable && f.has(e.id)) nextCache_[e.id] = {key, current_.size() - 1};
    }
    // Each module's rank: that of its first entry in the draw order.
    std::unordered_map<uint32_t, size_t> rank;
    for (size_t i : shown.drawOrder()) rank.try_emplace(shown.entries()[i].id, rank.size());
    for (ModuleOps& m : current_) m.drawRank = rank.at(m.id);
    for (ModuleOps& m : current_)
      if (m.hash == 0) m.hash = hashModule(m);
  } catch (...) {
    current_.clear();
    previous_.clear();
    cache_.clear();
    nextCache_.clear();
    throw;
  }
  return current_;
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
