#include "host/pattern_fill_run.h"

#include "script/runtime.h"

namespace deco {

PatternFillResult recordPatternFill(const PatternFillRun& run) {
  ModelRunner runner(run.model);
  enterPatternFill(runner.runtime(), run.area, run.pattern);
  runner.load(run.scriptal, run.sets);
  PatternFillResult result;
  runner.run(result.scene, RunLength{std::nullopt, run.maxSteps, ""});
  result.menus = runner.runtime().menus();
  return result;
}

}  // namespace deco
