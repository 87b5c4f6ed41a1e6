// scriptals/symmetry/wallpaper.js under each of the 17 wallpaper groups (a few of them are also
// golden cases): the motif is drawn once and every copy is a DrawInstance whose transforms have
// as many distinct linear parts as the group's point group has elements; an unknown group is a
// clear error.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../script/script_test_support.h"

namespace deco::test {
namespace {

using WallpaperScriptal = ScriptTest;

const std::string kScriptal = std::string(DECO_SOURCE_DIR) + "/scriptals/symmetry/wallpaper.js";

// The transform of every DrawInstance in a frame.
class InstanceTransforms : public Recorder {
 public:
  explicit InstanceTransforms(CommandList& scratch) : Recorder(scratch) {}
  std::vector<Frame> transforms;
  void drawInstance(const std::string& id) override {
    transforms.push_back(currentFrame());
    Recorder::drawInstance(id);
  }
};

size_t distinctLinearParts(const std::vector<Frame>& frames) {
  std::vector<Frame> seen;
  for (Frame f : frames) {
    f.position = {0, 0, 0};
    bool known = false;
    for (const Frame& s : seen) {
      const Vector3 *a = &f.right, *b = &s.right;
      known = known || ((a[0] - b[0]).length() < 1e-9 && (a[1] - b[1]).length() < 1e-9);
    }
    if (!known) seen.push_back(f);
  }
  return seen.size();
}

TEST_F(WallpaperScriptal, EveryGroupRepeatsTheMotifWithItsPointGroup) {
  const std::pair<const char*, size_t> groups[] = {
      {"p1", 1},  {"p2", 2},  {"pm", 2},  {"pg", 2},   {"cm", 2},   {"pmm", 4}, {"pmg", 4}, {"pgg", 4}, {"cmm", 4},
      {"p4", 4},  {"p4m", 8}, {"p4g", 8}, {"p3", 3},   {"p3m1", 6}, {"p31m", 6}, {"p6", 6}, {"p6m", 12},
  };
  for (const auto& [name, order] : groups) {
    start();
    runtime().load(kScriptal);
    runtime().setVariable("group", name);
    for (int i = 0; i < 8 && engine().active(); ++i) step();
    EXPECT_FALSE(engine().active()) << name;
    EXPECT_EQ(scene_.instances.size(), 1u) << name;
    CommandList scratch;
    InstanceTransforms transforms(scratch);
    replay(scene_.frame, transforms);
    EXPECT_EQ(distinctLinearParts(transforms.transforms), order) << name;
    EXPECT_GT(transforms.transforms.size(), 4 * order) << name << ": the window holds several cells";
    EXPECT_EQ(count(Op::Line), 0u) << name << ": every line is inside the instance";
  }
}

TEST_F(WallpaperScriptal, AnUnknownGroupIsNamed) {
  runtime().load(kScriptal);
  std::string message = failure<ScriptError>([&] { runtime().setVariable("group", "p5"); });
  EXPECT_NE(message.find("error: group must be one of p1 p2 pm pg cm pmm pmg pgg cmm p4 p4m p4g p3 p3m1 p31m p6 p6m; got p5"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace deco::test
