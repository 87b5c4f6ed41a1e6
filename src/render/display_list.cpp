#include "render/display_list.h"

#include <algorithm>

#include "core/constants.h"
#include "render/state_tracking_api.h"

namespace deco {
namespace {

constexpr size_t kNone = ~size_t{0};

Op opAt(std::span<const double> data, size_t at) { return static_cast<Op>(static_cast<int>(data[at])); }

bool drawsSomething(Op op) {
  switch (longForm(op)) {
    case Op::Line: case Op::Circle: case Op::Point: case Op::Polygon: case Op::Arc: case Op::Bezier:
    case Op::Image: case Op::Mesh: case Op::DrawInstance:
      return true;
    default: return false;
  }
}

}  // namespace

DisplayList::DisplayList(const Scene& scene) : scene_(&scene) {
  // A first look at the ops tells whether the frame needs cutting to be drawn: only kRenderOrder,
  // kRenderBelow / kRenderAbove and the handle flags make the draw order or the drawing differ
  // from the frame's.
  std::span<const double> data = scene.frame.data;
  bool reordersOrHandles = false;
  for (size_t at = 0; at < data.size();) {
    Op op = opAt(data, at);
    size_t length = boundedCommandLength(data, at);
    if (op == Op::SetParameter && length == 3) {
      int key = static_cast<int>(data[at + 1]);
      reordersOrHandles = reordersOrHandles || key == k::RenderOrder || key == k::RenderBelow ||
                          key == k::RenderAbove || key == k::DecoHandleFlag || key == k::DecoInactiveHandle;
    }
    hasMaterials_ = hasMaterials_ || op == Op::Material;
    drawsFromLibraries_ = drawsFromLibraries_ || op == Op::DrawInstance || op == Op::Image;
    at += length;
  }
  if (reordersOrHandles) cut();
}

void DisplayList::cut() const {
  cut_ = true;
  std::span<const double> data = scene_->frame.data;
  bool inGroup = false, seenGroup = false;
  size_t open = kNone;  // the entry being cut, if any
  DisplayRun attributes;  // geometryId and flags of what comes next
  auto closeEntry = [&](size_t at) {
    if (open == kNone) return;
    DisplayEntry& e = entries_[open];
    e.end = runs_.back().end = at;
    e.endRun = runs_.size();
    open = kNone;
  };
  auto openEntry = [&](uint32_t id, size_t at) {
    closeEntry(at);
    DisplayEntry e;
    e.id = id;
    e.begin = at;
    e.firstRun = runs_.size();
    entries_.push_back(e);
    open = entries_.size() - 1;
    runs_.push_back({at, at, attributes.geometryId, attributes.flags, false});
  };

  for (size_t at = 0; at < data.size();) {
    Op op = opAt(data, at);
    size_t length = boundedCommandLength(data, at);
    if (op == Op::BeginModule && length == 2) {
      attributes = {};
      openEntry(static_cast<uint32_t>(data[at + 1]), at);
      inGroup = seenGroup = true;
    } else if (open == kNone) {
      openEntry(seenGroup ? kAfterModulesId : kTopLevelId, at);
    }
    if (op == Op::SetParameter && length == 3) {
      int key = static_cast<int>(data[at + 1]);
      double value = data[at + 2];
      DisplayRun next = attributes;
      switch (key) {
        case k::ModuleID:
          if (inGroup) openEntry(static_cast<uint32_t>(value), at);
          break;
        case k::RenderID: entries_[open].renderId = static_cast<uint32_t>(value); break;
        case k::RenderOrder:
          if (value == k::RenderOnTop) entries_[open].placement = DrawPlacement::OnTop;
          else if (value == k::RenderOnBottom) entries_[open].placement = DrawPlacement::OnBottom;
          break;
        case k::RenderBelow:
        case k::RenderAbove:
          entries_[open].placement = key == k::RenderBelow ? DrawPlacement::Below : DrawPlacement::Above;
          entries_[open].relativeTo = static_cast<uint32_t>(value);
          break;
        case k::GeometryID: next.geometryId = static_cast<int>(value); break;
        case k::DecoHandleFlag: next.flags = value != 0 ? next.flags | kHandleFlag : next.flags & ~kHandleFlag; break;
        case k::DecoInactiveHandle:
          next.flags = value != 0 ? next.flags | kInactiveHandleFlag : next.flags & ~kInactiveHandleFlag;
          break;
        default: break;
      }
      if (next.geometryId != attributes.geometryId || next.flags != attributes.flags) {
        attributes = next;
        DisplayRun& last = runs_.back();
        if (last.begin == at) {
          last.geometryId = next.geometryId, last.flags = next.flags;
        } else {
          last.end = at;
          runs_.push_back({at, at, next.geometryId, next.flags, false});
        }
      }
    }
    if (drawsSomething(op)) {
      DisplayRun& run = runs_.back();
      run.draws = true;
      entries_[open].flags |= run.flags;
      hasHandles_ = hasHandles_ || run.isHandle();
    }
    at += length;
    runs_.back().end = at;
    if (op == Op::EndModule) {
      closeEntry(at);
      attributes = {};
      inGroup = false;
    }
  }
  closeEntry(data.size());

  order_.reserve(entries_.size());
  bool relative = false;
  for (DrawPlacement part : {DrawPlacement::OnBottom, DrawPlacement::InFrameOrder, DrawPlacement::OnTop})
    for (size_t i = 0; i < entries_.size(); ++i) {
      DrawPlacement p = entries_[i].placement;
      bool middle = p == DrawPlacement::InFrameOrder || p == DrawPlacement::Below || p == DrawPlacement::Above;
      if (p == part || (part == DrawPlacement::InFrameOrder && middle)) order_.push_back(i);
      relative = relative || p == DrawPlacement::Below || p == DrawPlacement::Above;
    }
  if (relative) placeRelativeEntries();
  for (size_t i = 0; i < order_.size() && inFrameOrder_; ++i) inFrameOrder_ = order_[i] == i;
}

void DisplayList::placeRelativeEntries() const {
  for (size_t r = 0; r < entries_.size(); ++r) {
    const DisplayEntry& moving = entries_[r];
    if (moving.placement != DrawPlacement::Below && moving.placement != DrawPlacement::Above) continue;
    auto from = std::find(order_.begin(), order_.end(), r);
    size_t was = static_cast<size_t>(from - order_.begin());
    order_.erase(from);
    size_t first = kNone, last = kNone;
    for (size_t k = 0; k < order_.size(); ++k)
      if (entries_[order_[k]].renderId == moving.relativeTo) {
        if (first == kNone) first = k;
        last = k;
      }
    size_t to = first == kNone ? was : moving.placement == DrawPlacement::Below ? first : last + 1;
    order_.insert(order_.begin() + static_cast<std::ptrdiff_t>(to), r);
  }
}

const std::vector<RenderState>& DisplayList::startStates() const {
  if (starts_.size() == entries_.size()) return starts_;
  starts_.clear();
  RenderState state;
  StateTrackingAPI tracker(state);
  std::span<const double> data = scene_->frame.data;
  for (const DisplayEntry& e : entries_) {
    starts_.push_back(state);
    replay(data.subspan(e.begin, e.end - e.begin), scene_->frame.strings, scene_->frame.meshes, tracker);
  }
  return starts_;
}

void DisplayList::draw(RenderAPI& api, const DisplayOptions& options,
                       const std::function<void(const DisplayEntry&, const DisplayRun&)>& onRun) const {
  const CommandList& frame = scene_->frame;
  if (inFrameOrder_ && (options.handles || !hasHandles_) && !onRun) {
    replay(frame, api);
    return;
  }
  std::span<const double> data = frame.data;
  size_t previous = kNone;
  for (size_t i : drawOrder()) {
    const DisplayEntry& e = entries_[i];
    bool follows = previous == kNone ? i == 0 : previous + 1 == i;
    if (!follows) {  // the transform and style this entry starts with in the frame
      const RenderState& s = startStates()[i];
      api.loadIdentity();
      api.multMatrix(s.ctm());
      api.color(ColorKind::Stroke, s.style().stroke);
      api.color(ColorKind::Fill, s.style().fill);
      api.lineWidth(s.style().lineWidth);
      if (hasMaterials_) {
        api.material(MaterialFace::Front, s.style().materials.front);
        api.material(MaterialFace::Back, s.style().materials.back);
      }
    }
    for (const DisplayRun& run : runsOf(e)) {
      if (onRun) onRun(e, run);
      std::span<const double> calls = data.subspan(run.begin, run.end - run.begin);
      if (!run.isHandle() || !run.draws || options.handles) {
        replay(calls, frame.strings, frame.meshes, api);
        continue;
      }
      for (size_t at = 0; at < calls.size();) {  // the run's calls but its drawing
        size_t length = boundedCommandLength(calls, at);
        if (!drawsSomething(opAt(calls, at))) replay(calls.subspan(at, length), frame.strings, frame.meshes, api);
        at += length;
      }
    }
    previous = i;
  }
}

}  // namespace deco
