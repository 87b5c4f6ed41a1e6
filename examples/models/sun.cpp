// Sun: an example model library (include/deco/model.h, ModelAPI) built against the installed SDK
// header <deco/model.h> only. It draws a sun — a disc and a ring of triangular rays — at the start
// of each selected path, or in the middle of the area when none is selected.
// Parameters: rays 3…64 [12], radius 1…1000 [40] (times ModelAPI.run's scale), color [orange],
// turn 0…360 [0] (degrees; context.random() adds up to one ray's angle when `jitter` is true).
// Chosen with ModelAPI.chooseModel("Sun") once libdeco-model-Sun.so is in a trusted folder
// (--env-path, DECO_ENV_PATH or <prefix>/lib/opendeco/environments). Build: CMakeLists.txt here.
#include <deco/model.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

class SunModel : public deco::Model {
 public:
  void run(const deco::ModelParameters& parameters, const deco::ModelContext& context, deco::RenderAPI& api) override {
    int rays = deco::integerParameter(parameters, "rays", 12, 3, 64);
    double radius = deco::numberParameter(parameters, "radius", 40, 1, 1000) * context.scale;
    deco::Color color = deco::colorParameter(parameters, "color", {1, 0.6, 0.1, 1});
    double turn = deco::numberParameter(parameters, "turn", 0, 0, 360);
    if (deco::flagParameter(parameters, "jitter", false) && context.random) turn += context.random() * 360.0 / rays;
    std::vector<deco::Vector3> centres;
    for (const auto& path : context.paths)
      if (!path.empty()) centres.push_back(path.front());
    if (context.paths.empty()) centres.push_back(context.size * 0.5);
    api.color(deco::ColorKind::Stroke, {0, 0, 0, 0});
    api.color(deco::ColorKind::Fill, color);
    for (deco::Vector3 c : centres) {
      api.circle(c, radius);
      for (int k = 0; k < rays; ++k) {
        double a = (turn + 360.0 * k / rays) * std::numbers::pi / 180, half = std::numbers::pi / rays * 0.5;
        auto at = [&](double angle, double r) { return deco::Vector3{c.x + r * std::cos(angle), c.y + r * std::sin(angle), 0}; };
        deco::Vector3 ray[] = {at(a - half, radius * 1.15), at(a, radius * 1.7), at(a + half, radius * 1.15)};
        api.polygon(ray);
      }
    }
  }
};

}  // namespace

DECO_MODEL_ENTRY(SunModel, "Sun")
