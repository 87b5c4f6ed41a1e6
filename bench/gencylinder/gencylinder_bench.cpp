// Generalized cylinder benchmark (see README.md): triangles per second out of
// RenderAPI.genCylinder — the scriptal's description, the native tessellator and the recording
// of each mesh into the Scene, one engine step — against a plain C++ sweep of the same circles
// along the same axes (no profiles, no contour interpolation, analytic normals) into vectors, in
// the same process; the median of REPS runs each and their ratio. Both keep their memory from run
// to run (the mesh store recycles released meshes, the sweep clears its vectors): the first run
// of each, which touches fresh memory, is printed apart.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "../common/timing.h"
#include "core/bezier.h"
#include "engine/engine.h"
#include "render/scene.h"
#include "script/runtime.h"

namespace {

constexpr int kCylinders = 120, kRing = 128, kStrips = 64;  // as sweep.js

struct Plain {
  std::vector<deco::Vector3> positions, normals;
  std::vector<uint32_t> triangles;
};

// The plain sweep of one cylinder: axis Bézier from a (heading +y) to b (heading (1,1,1)/√3),
// frames from the tangent and the interpolated up, a circle of radius 0.2.
void sweep(Plain& out, deco::Vector3 a, deco::Vector3 b) {
  using deco::Vector3;
  Vector3 h1{0, 1, 0}, h2 = Vector3{1, 1, 1} / std::sqrt(3.0);
  Vector3 up1{0, 0, 1}, up2 = Vector3{-1, -1, 2} / std::sqrt(6.0);
  std::array<Vector3, 4> axis{a, a + h1, b - h2, b};
  static std::array<double, kRing> cs, sn;
  for (int k = 0; k < kRing; ++k)
    cs[k] = std::cos(2 * std::numbers::pi * k / kRing), sn[k] = std::sin(2 * std::numbers::pi * k / kRing);
  uint32_t base = static_cast<uint32_t>(out.positions.size());
  for (int j = 0; j <= kStrips; ++j) {
    double t = static_cast<double>(j) / kStrips;
    Vector3 p = deco::bezierPoint(axis, t);
    Vector3 h = deco::bezierDerivative(axis, t);
    h = h / h.length();
    Vector3 right = h.cross(up1 + (up2 - up1) * t);
    right = right / right.length();
    Vector3 up = right.cross(h);
    for (int k = 0; k < kRing; ++k) {
      Vector3 n = right * cs[k] + up * sn[k];
      out.positions.push_back(p + n * 0.2);
      out.normals.push_back(n);
    }
  }
  for (uint32_t j = 0; j < kStrips; ++j)
    for (uint32_t k = 0; k < kRing; ++k) {
      uint32_t v0 = base + j * kRing + k, v1 = base + j * kRing + (k + 1) % kRing;
      out.triangles.insert(out.triangles.end(), {v0, v0 + kRing, v1, v1, v0 + kRing, v1 + kRing});
    }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: gencylinder_bench SWEEP_JS [REPS]\n");
    return 2;
  }
  std::string scriptal = argv[1];
  int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  std::vector<deco::bench::Timing> scripted, plain;
  size_t triangles = 0, plainTriangles = 0;
  Plain out;
  for (int r = 0; r < reps; ++r) {
    {
      deco::Engine engine;
      deco::RuntimeOptions options;
      options.files.allowReadingFolder(std::filesystem::path(scriptal).parent_path());
      deco::ScriptRuntime runtime(engine, options);
      runtime.load(scriptal);
      deco::Scene scene;
      deco::SceneRecorder recorder(scene);
      recorder.beginFrame();
      scripted.push_back(deco::bench::timeOnce([&] { engine.step(recorder); }));
      triangles = 0;
      const auto& d = scene.frame.data;
      for (size_t i = 0; i < d.size(); i += deco::commandLength(d, i))
        if (static_cast<deco::Op>(static_cast<int>(d[i])) == deco::Op::Mesh)
          triangles += deco::meshAt(scene.frame.meshes, d[i + 1])->triangles.size() / 3;
    }
    out.positions.clear(), out.normals.clear(), out.triangles.clear();
    plain.push_back(deco::bench::timeOnce([&] {
      for (int i = 0; i < kCylinders; ++i) {
        deco::Vector3 a{static_cast<double>(i % 12), static_cast<double>(i / 12), 0};
        sweep(out, a, a + deco::Vector3{0.5, 1, 0.5});
      }
    }));
    plainTriangles = out.triangles.size() / 3;
  }
  if (triangles != plainTriangles) {
    std::fprintf(stderr, "genCylinder made %zu triangles, the plain sweep %zu\n", triangles, plainTriangles);
    return 2;
  }
  std::printf("first run (fresh memory): genCylinder %.1f M triangles/s (%.0f ms CPU), plain sweep %.1f M/s (%.0f ms CPU)\n",
              triangles / scripted[0].cpu / 1e6, scripted[0].cpu * 1e3, plainTriangles / plain[0].cpu / 1e6,
              plain[0].cpu * 1e3);
  deco::bench::Timing g = deco::bench::median(scripted), q = deco::bench::median(plain);
  double s = triangles / g.cpu / 1e6, p = plainTriangles / q.cpu / 1e6;  // per CPU second
  std::printf("%d cylinders × %d strips × %d contour segments × 2 = %zu triangles; median of %d runs\n", kCylinders,
              kStrips, kRing, triangles, reps);
  std::printf("genCylinder (scriptal, one engine step into a Scene): %5.1f M triangles/s (%5.1f ms CPU, %4.0f ms wall)\n", s,
              g.cpu * 1e3, g.wall * 1e3);
  std::printf("plain C++ sweep:                                     %5.1f M triangles/s (%5.1f ms CPU, %4.0f ms wall)\n", p,
              q.cpu * 1e3, q.wall * 1e3);
  std::printf("ratio %.2fx %s; %s (per CPU second; in wall time %.1f M triangles/s, %.2fx)\n", s / p,
              s / p >= 0.5 ? "(goal >= 0.5x: ok)" : "(goal >= 0.5x: MISS)",
              s >= 20 ? "goal >= 20 M triangles/s: ok" : "goal >= 20 M triangles/s: MISS", triangles / g.wall / 1e6,
              (triangles / g.wall) / (plainTriangles / q.wall));
  return 0;
}
