// bench/studio: the studio server's pointer-event-to-updated-frame latency and bytes per frame
// (issue 5, "Benchmark"), for scenes of 10k and 100k primitives. See README.md.
//
// The scene: N / 100 Block modules that draw 100 lines each once (render returns kDontCallAgain,
// so later frames replay their saved calls) and a Marker that draws a circle where the Brush
// environment reports the pointer. Every pointer move thus changes one module of N + 1
// primitives.
//
// Measured through the real server (in this process, on a loopback port, with a Beast
// WebSocket client): the time from sending a pointer move to receiving the binary update it
// caused, and that update's size. Baselines in the same run: the full encoding of the same scene
// (the first update after open: what every frame would cost without per-module diffs) in bytes,
// and in time the server's own work per frame split into the model step and the
// flatten + diff + encode of the scene.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "host/session.h"
#include "studio/http_server.h"
#include "studio/scene_diff.h"
#include "studio/scene_flattener.h"
#include "studio_client.h"
#include "studio_test_server.h"

namespace {

using namespace deco;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string scriptal(int primitives) {
  return "// studio-bench.js: " + std::to_string(primitives) + R"( lines in blocks of 100, and a marker at the pointer
var kBlocks = )" + std::to_string(primitives / 100) + R"(
function Block(i) { this.i = i }
Block.prototype.produce = function () { return kDontCallAgain }
Block.prototype.render = function (api) {
  var y = Math.floor(this.i / 100), x0 = (this.i % 100) * 10
  for (var k = 0; k < 100; ++k) api.Line(x0 + k * 0.1, y, x0 + k * 0.1, y + 0.8)
  return kDontCallAgain
}
function Marker() {}
Marker.prototype.produce = function () { return kCallAgain }
Marker.prototype.render = function (api) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  api.Circle(info.mousepos, 2)
}
Engine.addEnvironment("Brush")
for (var i = 0; i < kBlocks; ++i) Engine.addModule(new Block(i))
Engine.addModule(new Marker())
Engine.setSceneBBox(0, 1000, 0, kBlocks / 100 + 1)
)";
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

template <class T>
T median(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
template <class T>
T percentile95(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, v.size() * 95 / 100)];
}

struct ServerWork {
  double step = 0, encode = 0, fullEncode = 0;
};

// The server's work per frame, in-process without the network: Session step, then flatten +
// diff + encode (against the previous frame), and the full encoding of the same scene.
ServerWork serverWork(const fs::path& file, int moves) {
  Session session;
  session.load(file);
  SceneFlattener flattener;
  SceneDiff diff;
  diff.encode(flattener.flatten(session.scene()), 0, session.scene().sceneBBox, false);
  GuiEvent down;
  down.type = GuiEvent::Type::PointerDown;
  session.pointer(down);
  std::vector<double> step, encode, full;
  for (int i = 0; i < moves; ++i) {
    GuiEvent move;
    move.type = GuiEvent::Type::PointerMove;
    move.position = {10.0 + i, 5, 0};
    auto t0 = Clock::now();
    session.pointer(move);
    session.tick();
    auto t1 = Clock::now();
    std::string update = diff.encode(flattener.flatten(session.scene()), static_cast<uint32_t>(i + 1),
                                     session.scene().sceneBBox, false);
    auto t2 = Clock::now();
    SceneDiff fresh;
    std::string all = fresh.encode(flattenScene(session.scene()), 0, session.scene().sceneBBox, false);
    auto t3 = Clock::now();
    step.push_back(ms(t1 - t0));
    encode.push_back(ms(t2 - t1));
    full.push_back(ms(t3 - t2));
  }
  return {median(step), median(encode), median(full)};
}

int run(int primitives, int moves, double goalMs) {
  fs::path dir = fs::temp_directory_path() / ("deco-studio-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::path file = dir / "studio-bench.js";
  std::ofstream(file) << scriptal(primitives);

  std::vector<double> latency;
  std::vector<size_t> bytes;
  size_t fullBytes = 0;
  {
    test::TestStudio server({dir}, [](StudioServerOptions& o) { o.stepTimeLimitSeconds = 20; });
    test::WsClient ws(server.port(), server.token());
    ws.send({{"type", "open"}, {"root", 0}, {"path", "studio-bench.js"}});
    auto full = ws.update(120);
    if (!full) {
      std::fprintf(stderr, "no scene from the server\n");
      return 2;
    }
    fullBytes = full->size();
    ws.send({{"type", "pointer"}, {"phase", "down"}, {"x", 5}, {"y", 5}});
    ws.update(60);
    for (int i = 0; i < moves; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a 50 Hz pointer
      while (ws.next(0)) {}  // nothing stale in the way
      auto t0 = Clock::now();
      ws.send({{"type", "pointer"}, {"phase", "move"}, {"x", 10.0 + i}, {"y", 5}});
      auto update = ws.update(60);
      auto t1 = Clock::now();
      if (!update) {
        std::fprintf(stderr, "no update after move %d\n", i);
        return 2;
      }
      latency.push_back(ms(t1 - t0));
      bytes.push_back(update->size());
    }
    ws.send({{"type", "pointer"}, {"phase", "up"}, {"x", 10.0 + moves}, {"y", 5}});
  }

  ServerWork work = serverWork(file, moves);
  fs::remove_all(dir);

  double med = median(latency);
  std::printf("%7d primitives: latency median %6.2f ms, p95 %6.2f ms (goal < %.0f ms: %s)\n", primitives, med,
              percentile95(latency), goalMs, med < goalMs ? "met" : "NOT met");
  std::printf("                   bytes per frame median %zu B; full scene %zu B; ratio %.5f (%.0fx fewer)\n",
              median(bytes), fullBytes, double(median(bytes)) / fullBytes, double(fullBytes) / median(bytes));
  std::printf("                   server work per frame: step %.2f ms + flatten/diff/encode %.2f ms; "
              "full encoding %.2f ms (ratio diff/full %.2f)\n",
              work.step, work.encode, work.fullEncode, work.encode / work.fullEncode);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int moves = argc > 1 ? std::atoi(argv[1]) : 60;
  if (moves < 1) {
    std::fprintf(stderr, "usage: studio_bench [MOVES]\n");
    return 2;
  }
  std::printf("studio: pointer move -> updated frame, %d moves per scene\n", moves);
  if (int rc = run(10'000, moves, 16)) return rc;
  return run(100'000, moves, 50);
}
