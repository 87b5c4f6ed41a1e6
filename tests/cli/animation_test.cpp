// `deco run -o FILE.webm|mp4|gif` (host/animation.h) as a user meets it: the file holds a frame
// per step (or per timeline frame), at the picture's size, in the codec its extension names, as
// ffprobe reads it; the same run gives the same bytes; a machine without ffmpeg, a failing
// ffmpeg or an unwritable path is exit 2 with a message and no file left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "../support/cli_folder.h"
#include "../support/ffprobe.h"
#include "../support/read_file.h"

namespace deco::test {
namespace {

namespace fs = std::filesystem;

// A ring of circles growing by one each step, with no setSceneBBox: the window grows too.
constexpr const char* kGrowing = R"(function Dot(i) { this.i = i; }
Dot.prototype.produce = function () { Engine.addModule(new Dot(this.i + 1)); return kDontCallAgain; };
Dot.prototype.render = function (api) {
  api.Color(kFillColor, 0.2 + 0.1 * (this.i % 8), 0.4, 0.8);
  api.Circle(new Vector3(this.i * 0.3 * Math.cos(this.i), this.i * 0.3 * Math.sin(this.i), 0), 0.5);
};
Engine.addModule(new Dot(1));
)";

// A timeline cut (kCommandNextFrame) before every second step.
constexpr const char* kTimeline = R"(Engine.setSceneBBox(-4, 4, -4, 4);
function Spin() { this.a = 0; }
Spin.prototype.produce = function () { this.a += 0.5; return kCallAgain; };
Spin.prototype.render = function (api) { api.Color(kFillColor, 0.9, 0.4, 0.1); api.Circle(new Vector3(3 * Math.cos(this.a), 3 * Math.sin(this.a), 0), 1); };
Engine.addModule(new Spin());
var n = 0;
function StartEach() { if (n++ % 2 === 1) RenderAPI.command(kCommandNextFrame, kEmptyFrame); }
)";

// A square card that turns about the y axis a little each step: a 3D scene, drawn shaded.
constexpr const char* kTurning = R"(function Card() { this.angle = 0; }
Card.prototype.produce = function () { this.angle += 0.3; return kCallAgain; };
Card.prototype.render = function (api) {
  var x = Math.cos(this.angle), z = Math.sin(this.angle);
  api.Color(kFillColor, 0.2, 0.5, 0.9);
  api.Polygon([new Vector3(-x, -1, -z), new Vector3(x, -1, z), new Vector3(x, 1, z), new Vector3(-x, 1, -z)]);
};
Engine.addModule(new Card());
)";

class Animation : public CliFolder {
 protected:
  VideoProbe probe(const std::string& name) const { return probeVideo(work() / name); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(work())) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  // A folder holding only `timeout` (deco_cli.h runs deco through it), for a PATH without ffmpeg;
  // with `ffmpeg`, a fake one of that text.
  std::string pathWithout(const std::string& fakeFfmpeg = "") {
    fs::path bin = root_ / "bin";
    fs::create_directories(bin);
    fs::create_symlink("/usr/bin/timeout", bin / "timeout");
    if (!fakeFfmpeg.empty()) {
      std::ofstream(bin / "ffmpeg") << fakeFfmpeg;
      fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    }
    return "env PATH=" + bin.string();
  }
};

TEST_F(Animation, EachFormatHoldsAFramePerStepInItsCodec) {
  write("grow.js", kGrowing);
  for (auto [name, codec] : {std::pair{"a.webm", "vp9"}, {"a.mp4", "h264"}, {"a.gif", "gif"}}) {
    CliRun r = deco(std::string("run grow.js --steps 5 --size 120x90 -o ") + name);
    ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
    VideoProbe p = probe(name);
    EXPECT_EQ(p.codec, codec) << name;
    EXPECT_EQ(p.width, 120) << name;
    EXPECT_EQ(p.height, 90) << name;
    EXPECT_EQ(p.frames, 5) << name;
  }
  EXPECT_EQ(files(), (std::vector<std::string>{"a.gif", "a.mp4", "a.webm", "grow.js"}));
}

// The frames --frames writes: the timeline's (three cuts in six steps: four frames), not the steps.
TEST_F(Animation, TheTimelineFramesAreTheAnimationsFrames) {
  write("spin.js", kTimeline);
  CliRun r = deco("run spin.js --steps 6 --size 64x64 --frames f%d.png -o spin.gif");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"f1.png", "f2.png", "f3.png", "f4.png", "spin.gif", "spin.js"}));
  EXPECT_EQ(probe("spin.gif").frames, 4);
}

TEST_F(Animation, TheEventsReplaysFramesAreAnimatedToo) {
  write("grow.js", kGrowing);
  write("events.json", R"({"deco-events": 1, "seed": 1, "events": [{"type": "step", "steps": 4}]})");
  CliRun r = deco("run grow.js --events events.json --size 80x80 -o e.mp4");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(probe("e.mp4").frames, 4);
}

// 4:2:0 video needs even sides: an odd one is padded; GIF keeps the size as it is.
TEST_F(Animation, AnOddSizeIsPaddedForVideo) {
  write("grow.js", kGrowing);
  ASSERT_EQ(deco("run grow.js --steps 2 --size 101x75 -o odd.webm").exitCode, 0);
  VideoProbe video = probe("odd.webm");
  EXPECT_EQ(video.width, 102);
  EXPECT_EQ(video.height, 76);
  ASSERT_EQ(deco("run grow.js --steps 2 --size 101x75 -o odd.gif").exitCode, 0);
  EXPECT_EQ(probe("odd.gif").width, 101);
}

TEST_F(Animation, AThreeDSceneIsAnimatedShaded) {
  write("turn.js", kTurning);
  CliRun r = deco("run turn.js --steps 3 --size 96x96 -o turn.webm");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  VideoProbe p = probe("turn.webm");
  EXPECT_EQ(p.frames, 3);
  EXPECT_EQ(p.width, 96);
}

TEST_F(Animation, TheSameRunGivesTheSameBytes) {
  write("grow.js", kGrowing);
  for (std::string ext : {"webm", "mp4", "gif"}) {
    ASSERT_EQ(deco("run grow.js --steps 4 --size 64x48 --fps 8 -o one." + ext).exitCode, 0) << ext;
    ASSERT_EQ(deco("run grow.js --steps 4 --size 64x48 --fps 8 -o two." + ext).exitCode, 0) << ext;
    std::string one = readFile(work() / ("one." + ext)), two = readFile(work() / ("two." + ext));
    EXPECT_FALSE(one.empty()) << ext;
    EXPECT_TRUE(one == two) << ext << ": two identical runs wrote different files";
  }
}

TEST_F(Animation, WithoutFfmpegItIsAUsageErrorNamingThePackage) {
  write("grow.js", kGrowing);
  CliRun r = runDeco(work(), "run grow.js --steps 2 -o a.webm", root_, 60, pathWithout());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("deco: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ffmpeg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("apt-get install"), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"grow.js"});
}

TEST_F(Animation, AFailingFfmpegLeavesNoFileAndSaysWhy) {
  write("grow.js", kGrowing);
  std::string env = pathWithout("#!/bin/sh\necho 'Unknown encoder libvpx-vp9' >&2\nexit 1\n");
  CliRun r = runDeco(work(), "run grow.js --steps 2 -o a.webm", root_, 60, env);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("ffmpeg failed: Unknown encoder libvpx-vp9"), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"grow.js"});  // no a.webm, no a.webm.tmp-*
}

TEST_F(Animation, AnUnwritablePathIsAUsageErrorBeforeTheRun) {
  write("grow.js", kGrowing);
  CliRun r = deco("run grow.js --steps 2 -o /nonexistent-dir/a.gif");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("/nonexistent-dir/a.gif"), std::string::npos) << r.err;
  r = deco("run grow.js --steps 2 -o grow.js/a.gif");  // a file where the folder should be
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("grow.js/a.gif"), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"grow.js"});
}

TEST_F(Animation, FpsIsCheckedAndOnlyForAnAnimation) {
  write("grow.js", kGrowing);
  CliRun r = deco("run grow.js --steps 2 --fps 0 -o a.gif");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--fps"), std::string::npos) << r.err;
  r = deco("run grow.js --steps 2 --fps 10 -o a.png");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--fps is for an animation output"), std::string::npos) << r.err;
  EXPECT_EQ(files(), std::vector<std::string>{"grow.js"});
}

}  // namespace
}  // namespace deco::test
