#include "studio/scene_flattener.h"

#include <unordered_map>

#include "engine/constants.h"
#include "render/path_canvas.h"

namespace deco {
namespace {

class Flattener : public PathCanvas {
 public:
  explicit Flattener(const Scene& scene) : PathCanvas(scene.instances, Frame::identity()) {}

  std::vector<ModuleOps> take() { return std::move(modules_); }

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

  std::vector<ModuleOps> modules_;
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

std::vector<ModuleOps> flattenScene(const Scene& scene) {
  Flattener flattener(scene);
  replay(scene.frame, flattener);
  return flattener.take();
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
