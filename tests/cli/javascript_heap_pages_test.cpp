// JavaScriptCore's heap on 2 MiB pages (apps/deco/javascript_heap_pages.cpp): the mappings a
// scriptal's objects fill are advised for huge pages (the "hg" of their VmFlags in smaps), unless
// the user turns it off with DECO_JS_HUGE_PAGES=0. Read from a running deco that has made a
// million objects (about 50 MB of JavaScript heap) and keeps them. Under AddressSanitizer (the
// asan preset) JavaScriptCore maps no heap chunks of its own (its allocations go to malloc), so
// there is nothing to advise.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../support/cli_folder.h"
#include "../support/running_deco.h"

namespace deco::test {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
constexpr bool kAddressSanitizer = __has_feature(address_sanitizer);
#else
constexpr bool kAddressSanitizer = false;
#endif

class JavaScriptHeapPages : public CliFolder {
 protected:
  struct Resident {
    size_t advisedKb = 0, notAdvisedKb = 0;  // anonymous mappings (no name), by their advice
  };

  Resident afterAllocating(const std::vector<std::string>& environment) {
    write("objects.js",
          "const kept = [];\n"
          "for (let i = 0; i < 1000000; ++i) kept.push({ x: i, y: -i, z: i / 2 });\n"
          "Engine.message(\"allocated \" + kept.length);\n"
          "for (;;) {}\n");
    RunningDeco running(work(), "objects.js", environment, "allocated 1000000");
    Resident resident;
    for (const Mapping& m : running.mappings())
      if (m.name.empty()) (m.hugePagesAdvised ? resident.advisedKb : resident.notAdvisedKb) += m.residentKb;
    return resident;
  }
};

TEST_F(JavaScriptHeapPages, TheObjectsOfAScriptalLieOnMappingsAdvisedForHugePages) {
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage")) GTEST_SKIP() << "a kernel without huge pages";
  if (kAddressSanitizer) GTEST_SKIP() << "JavaScriptCore's heap is malloc's under AddressSanitizer";
  Resident r = afterAllocating({"-u", "DECO_JS_HUGE_PAGES"});
  EXPECT_GE(r.advisedKb, 40u << 10);
  EXPECT_LT(r.notAdvisedKb, 16u << 10);
}

TEST_F(JavaScriptHeapPages, TheUserCanTurnItOff) {
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage")) GTEST_SKIP() << "a kernel without huge pages";
  Resident r = afterAllocating({"DECO_JS_HUGE_PAGES=0"});
  EXPECT_GE(r.notAdvisedKb, 40u << 10);
}

}  // namespace
}  // namespace deco::test
