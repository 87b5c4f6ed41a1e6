// Density: an example environmental library (paper Section 6) built against the installed SDK
// header <deco/environment.h> only. It counts the primitives that modules render into it, per
// square cell of the scene (each primitive at its centre, in scene coordinates), forgets a
// module's primitives when the engine removes the module, and answers:
//   query()                     → {cells, primitives}: non-empty cells, primitives counted
//   count(point)                → the number of primitives in point's cell
//   reset()                     → forgets everything
//   delayedQuery(point, object, "method", params…)
//                               → at the end of the environment pass calls
//                                 object.method(params…, count), most crowded cell first (ties
//                                 in the order asked): the environment decides the order.
// Menu: "cell" (the cell size, default 1) and "show" (render the non-empty cells' outlines).
// Build: examples/environments/CMakeLists.txt → libdeco-env-Density.so.
#include <deco/environment.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace {

using deco::Args;
using deco::Variant;
using deco::Vector3;

class DensityEnvironment : public deco::Environment {
 public:
  DensityEnvironment(std::string objectName, deco::EnvironmentHost& host)
      : Environment(std::move(objectName), host) {
    registerMethod("count", [this](const Args& a) -> Args {
      return {static_cast<double>(countAt(deco::vectorArg(a, 0, "count")))};
    });
    registerMethod("reset", [this](const Args&) -> Args {
      cells_.clear();
      byModule_.clear();
      total_ = 0;
      return {};
    });
  }

  Args query(const Args&) override {
    return {"cells", static_cast<double>(cells_.size()), "primitives", static_cast<double>(total_)};
  }

  void delayedQuery(const Args& input, const deco::Callback& callback) override {
    pending_.push_back({deco::vectorArg(input, 0, "delayedQuery"), callback});
  }

  void endEnvironmentPass() override {
    std::vector<Pending> pending = std::move(pending_);
    pending_.clear();
    std::vector<std::pair<size_t, size_t>> order;  // (count, position asked)
    for (size_t i = 0; i < pending.size(); ++i) order.push_back({countAt(pending[i].point), i});
    std::stable_sort(order.begin(), order.end(), [](auto& a, auto& b) { return a.first > b.first; });
    for (auto [count, i] : order) {
      Args args = pending[i].callback.params;
      args.push_back(static_cast<double>(count));
      host().call(pending[i].callback, args);
    }
  }

  void removeModule(deco::ModuleId id) override {
    auto it = byModule_.find(id);
    if (it == byModule_.end()) return;
    for (const Cell& c : it->second) {
      auto cell = cells_.find(c);
      if (cell != cells_.end() && --cell->second == 0) cells_.erase(cell);
      --total_;
    }
    byModule_.erase(it);
  }

  std::vector<deco::MenuItem> menu() const override {
    deco::MenuItem cell, show;
    cell.type = deco::MenuItem::Type::Float;
    cell.name = "cell", cell.label = "Cell size", cell.value = cell_;
    cell.minimum = 0.001, cell.maximum = 1000.0, cell.step = 0.1, cell.precision = 3;
    show.type = deco::MenuItem::Type::Boolean;
    show.name = "show", show.label = "Show cells", show.value = show_;
    return {cell, show};
  }

  bool setParamValue(const std::string& name, const Variant& value) override {
    double v = deco::numberArg({value}, 0, "setParamValue");
    if (name == "cell") {
      if (!(v > 0) || !std::isfinite(v)) throw deco::EnvironmentError("setParamValue: the cell size must be > 0");
      if (total_ > 0) throw deco::EnvironmentError("setParamValue: the cell size cannot change once counting began");
      cell_ = v;
      return true;
    }
    if (name == "show") {
      show_ = v != 0;
      return true;
    }
    return false;
  }

  bool render(deco::RenderAPI& api) override {
    if (!show_ || cells_.empty()) return false;
    api.color(deco::ColorKind::Stroke, {0.6, 0.6, 0.8, 1});
    api.color(deco::ColorKind::Fill, {0, 0, 0, 0});
    for (const auto& [c, count] : cells_) {
      (void)count;
      Vector3 a{c.first * cell_, c.second * cell_, 0};
      Vector3 square[4] = {a, {a.x + cell_, a.y, 0}, {a.x + cell_, a.y + cell_, 0}, {a.x, a.y + cell_, 0}};
      api.polygon(square);
    }
    return true;
  }

  // RenderAPI: each primitive counts once, at its centre.
  void line(Vector3 a, Vector3 b) override { add((a + b) * 0.5); }
  void circle(Vector3 center, double) override { add(center); }
  void point(Vector3 p) override { add(p); }
  void polygon(std::span<const Vector3> points) override {
    if (points.empty()) return;
    Vector3 sum;
    for (Vector3 p : points) sum = sum + p;
    add(sum / static_cast<double>(points.size()));
  }
  void arc(double, double) override { add({}); }
  void bezier(Vector3 p0, Vector3 p1, Vector3 p2, Vector3 p3, double, double) override {
    add((p0 + p1 + p2 + p3) * 0.25);
  }

 private:
  using Cell = std::pair<long long, long long>;
  struct Pending {
    Vector3 point;
    deco::Callback callback;
  };

  Cell cellOf(Vector3 scene) const {
    return {static_cast<long long>(std::floor(scene.x / cell_)), static_cast<long long>(std::floor(scene.y / cell_))};
  }
  size_t countAt(Vector3 scene) const {
    auto it = cells_.find(cellOf(scene));
    return it == cells_.end() ? 0 : it->second;
  }
  void add(Vector3 local) {
    Vector3 scene = currentFrame().applyToPoint(local);
    if (!std::isfinite(scene.x) || !std::isfinite(scene.y)) return;
    Cell c = cellOf(scene);
    ++cells_[c];
    ++total_;
    if (currentModule() != 0) byModule_[currentModule()].push_back(c);
  }

  double cell_ = 1;
  bool show_ = false;
  std::map<Cell, size_t> cells_;  // ordered: deterministic rendering
  std::map<deco::ModuleId, std::vector<Cell>> byModule_;
  size_t total_ = 0;
  std::vector<Pending> pending_;
};

}  // namespace

DECO_ENVIRONMENT_ENTRY(DensityEnvironment, "Density")
