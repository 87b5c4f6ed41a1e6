#include "studio/scene_flattener.h"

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

  void beginModule(ModuleId id) override {
    inGroup_ = true;
    seenGroup_ = true;
    groupId_ = static_cast<uint32_t>(id);
    current_ = kNone;
  }
  void endModule() override {
    inGroup_ = false;
    current_ = kNone;
  }
  void setParameter(int key, double value) override {
    if (skipping) return;  // the adopted entry has what these set
    if (key == k::ModuleID) {
      if (inGroup_) {
        groupId_ = static_cast<uint32_t>(value);
        current_ = kNone;
      }
      return;
    }
    ModuleOps& m = module();
    switch (key) {
      case k::RenderID: m.renderId = static_cast<uint32_t>(value); break;
      case k::RenderOrder:
        if (value == k::RenderOnTop) m.placement = 1;
        else if (value == k::RenderOnBottom) m.placement = -1;
        break;
      case k::DecoHandleFlag:
        if (value != 0) m.flags |= kWireHandle;
        break;
      case k::DecoInactiveHandle:
        if (value != 0) m.flags |= kWireInactiveHandle;
        break;
      default: break;
    }
  }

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
    std::vector<float>& ops = module().ops;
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
    styleVersion_ = 0;  // each visit of a module restates its style
    stateKnown_ = false;
  }
  ModuleOps& module() {
    if (current_ == kNone) select(inGroup_ ? groupId_ : seenGroup_ ? kAfterModulesId : kTopLevelId);
    return modules_[current_];
  }
  // The module's op list, with a style op first when the style changed since its last shape.
  std::vector<float>& shapeOps(const Style& style) {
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
  bool inGroup_ = false, seenGroup_ = false;
  uint32_t groupId_ = 0;  // the id of the group being drawn (kModuleID may change it)
  uint64_t styleVersion_ = 0;
  bool stateKnown_ = false;
  Style lastStyle_;
};

}  // namespace

namespace {

// Where the BeginModule group starting at data[begin] ends (just past its EndModule), and whether
// its drawing can be taken from the previous frame when its calls are the same: no instances, no
// nested group, no kModuleID, and the matrix stack balanced (never popped below where it started). npos when it never ends.
struct Group {
  size_t end = std::string::npos;
  bool cacheable = true;
};

Group scanGroup(std::span<const double> data, size_t begin) {
  Group g;
  int depth = 0;
  size_t at = begin + commandLength(data, begin);
  while (at < data.size()) {
    auto op = static_cast<Op>(static_cast<int>(data[at]));
    size_t length = commandLength(data, at);
    if (at + length > data.size()) break;  // replay reports the truncation
    switch (op) {
      case Op::EndModule: g.end = at + length; g.cacheable = g.cacheable && depth == 0; return g;
      case Op::BeginModule: g.cacheable = false; break;
      case Op::BeginInstance: case Op::EndInstance: case Op::DrawInstance: g.cacheable = false; break;
      case Op::PushMatrix: ++depth; break;
      case Op::PopMatrix:
        if (--depth < 0) g.cacheable = false;
        break;
      case Op::SetParameter:
        if (static_cast<int>(data[at + 1]) == k::ModuleID) g.cacheable = false;
        break;
      default: break;
    }
    at += length;
  }
  return g;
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
    Flattener f(scene, current_, tinted_, newImages_);
    std::span<const double> data = scene.frame.data;
    std::span<const std::string> strings = scene.frame.strings;
    size_t at = 0;
    while (at < data.size()) {
      size_t length = commandLength(data, at);
      if (static_cast<Op>(static_cast<int>(data[at])) != Op::BeginModule || at + length > data.size()) {
        replay(data.subspan(at, std::min(length, data.size() - at)), strings, f);
        at += length;
        continue;
      }
      Group g = scanGroup(data, at);
      if (g.end == std::string::npos) {
        replay(data.subspan(at), strings, f);
        break;
      }
      auto id = static_cast<uint32_t>(data[at + 1]);
      std::span<const double> group = data.subspan(at, g.end - at);
      bool cacheable = g.cacheable && !f.has(id);
      uint64_t key = cacheable ? Flattener::hashDoubles(group, f.entryKey()) : 0;
      auto hit = cacheable ? cache_.find(id) : cache_.end();
      if (hit != cache_.end() && hit->second.key == key) {
        f.skipping = true;
        replay(group, strings, f);
        f.skipping = false;
        f.adopt(id, std::move(previous_[hit->second.index]));
        ++reused_;
      } else {
        replay(group, strings, f);
      }
      if (cacheable && f.has(id)) nextCache_[id] = {key, current_.size() - 1};
      at = g.end;
    }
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
  std::vector<uint32_t> order;
  order.reserve(modules.size());
  for (int placement : {-1, 0, 1})
    for (const ModuleOps& m : modules)
      if (m.placement == placement) order.push_back(m.id);
  return order;
}

}  // namespace deco
