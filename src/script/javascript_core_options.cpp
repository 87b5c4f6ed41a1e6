#include "script/javascript_core_options.h"

#include <cstdlib>
#include <mutex>

namespace deco {

void chooseJavaScriptCoreOptions() {
  static std::once_flag chosen;
  std::call_once(chosen, [] {
    setenv("JSC_usePollingTraps", "true", /*overwrite=*/0);
    setenv("JSC_smallHeapSize", "4194304", /*overwrite=*/0);
    setenv("JSC_thresholdForJITAfterWarmUp", "2000", /*overwrite=*/0);
  });
}

}  // namespace deco
