#include "script/pattern_fill.h"

#include "core/constants.h"
#include "engine/engine.h"
#include "script/runtime.h"

namespace deco {

void enterPatternFill(ScriptRuntime& runtime, const PatternFillArea& area, std::shared_ptr<const Image> pattern) {
  JSContextRef ctx = runtime.context();
  int width = pattern->width(), height = pattern->height();
  uint32_t id = runtime.images().add(std::move(pattern));
  auto numbers = [&](std::initializer_list<double> values) {
    std::vector<JSValueRef> items;
    for (double v : values) items.push_back(JSValueMakeNumber(ctx, v));
    return JSObjectMakeArray(ctx, items.size(), items.data(), nullptr);
  };
  std::vector<JSValueRef> paths;
  for (const auto& p : area.selectedPaths) paths.push_back(js::makeString(ctx, std::filesystem::absolute(p).string()));
  JSValueRef args[] = {
      numbers({double(area.width), double(area.height), area.originX, area.originY, area.foreground.r,
               area.foreground.g, area.foreground.b}),
      numbers({double(id), double(width), double(height)}),
      JSObjectMakeArray(ctx, paths.size(), paths.data(), nullptr)};
  JSValueRef enter = js::property(ctx, JSContextGetGlobalObject(ctx), "__decoEnterPatternFill");
  runtime.callMethod(JSValueToObject(ctx, enter, nullptr), nullptr, args);
}

PatternFillResult recordPatternFill(const PatternFillRun& run) {
  Engine engine(EngineLimits{run.maxModules});
  engine.prng().reseed(run.seed);
  RuntimeOptions options;
  options.log = run.log;
  options.stepTimeLimitSeconds = run.stepTimeoutSeconds;
  options.files = run.files;
  options.environmentFolders = run.environmentFolders;
  options.maxResidentBytes = run.maxResidentBytes;
  options.watchdog = run.watchdog;
  ScriptRuntime runtime(engine, options);
  enterPatternFill(runtime, run.area, run.pattern);
  // As deco run: a menu takes its values when it is made (before the top level draws), the
  // rest become globals afterwards.
  runtime.presetMenuValues(run.sets);
  runtime.load(run.scriptal);
  for (const auto& [name, value] : runtime.takeUnusedPresets()) runtime.setVariable(name, value);

  PatternFillResult result;
  Scene& scene = result.scene;
  scene.images = runtime.imageLibrary();
  SceneRecorder recorder(scene);
  uint64_t steps = static_cast<uint64_t>(engine.getParameter(k::NumSimulationSteps));
  bool untilIdle = steps == 0;
  if (untilIdle) steps = run.maxSteps;
  uint64_t done = 0;
  for (; done < steps && (!untilIdle || engine.active()); ++done) {
    recorder.beginFrame();
    engine.step(recorder);
  }
  if (untilIdle && engine.active() && run.log)
    run.log(LogLevel::Warning, run.scriptal.string() + ": still growing after " + std::to_string(run.maxSteps) +
                                   " steps; stopped");
  if (done == 0) {  // no module: the top-level calls alone
    recorder.beginFrame();
    engine.renderPass(recorder);
  }
  result.menus = runtime.menus();
  return result;
}

}  // namespace deco
