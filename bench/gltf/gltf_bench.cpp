// glTF export benchmark (see README.md): renderGltf of a scene of about 1M triangles, as .gltf
// and .glb, against the OBJ export of the same scene in the same process; the median of REPS
// runs each and their ratio. The scene is bench/shaded's rippled surface recorded from C++ (no
// scriptal), two ways: as polygons (two triangles per grid cell, one module per row, as
// bench/shaded/surface.js draws it) and as one mesh per row (as genCylinder records its meshes).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "../common/timing.h"
#include "render/gltf_target.h"
#include "render/obj_target.h"
#include "render/scene.h"

namespace {

double height(double x, double y) { return 0.08 * std::sin(9 * x) * std::cos(7 * y); }

// The grid point (i, j) of a surface of `side` × `side` cells.
deco::Vector3 at(int i, int j, int side) {
  double x = static_cast<double>(i) / side * 2 - 1, y = static_cast<double>(j) / side * 2 - 1;
  return {x, height(x, y), y};
}

deco::Scene surface(int side, bool meshes) {
  deco::Scene scene;
  deco::SceneRecorder r(scene);
  for (int j = 0; j < side; ++j) {
    r.beginModule(static_cast<deco::ModuleId>(j + 1));
    if (!meshes) {
      for (int i = 1; i <= side; ++i) {
        std::vector<deco::Vector3> upper = {at(i - 1, j, side), at(i, j + 1, side), at(i - 1, j + 1, side)};
        std::vector<deco::Vector3> lower = {at(i - 1, j, side), at(i, j, side), at(i, j + 1, side)};
        r.polygon(upper);
        r.polygon(lower);
      }
    } else {
      std::vector<deco::Vector3> positions, normals;
      std::vector<uint32_t> triangles;
      for (int row : {j, j + 1})
        for (int i = 0; i <= side; ++i) {
          positions.push_back(at(i, row, side));
          normals.push_back({0, 1, 0});
        }
      auto below = [](int i) { return static_cast<uint32_t>(i); };
      auto above = [side](int i) { return static_cast<uint32_t>(side + 1 + i); };
      for (int i = 1; i <= side; ++i)
        triangles.insert(triangles.end(), {below(i - 1), above(i), above(i - 1), below(i - 1), below(i), above(i)});
      r.mesh({positions, normals, triangles});
    }
    r.endModule();
  }
  return scene;
}

// The median times of `reps` runs of `f`, and the size of what it wrote.
std::pair<deco::bench::Timing, size_t> timed(int reps, const std::function<std::string()>& f) {
  std::vector<deco::bench::Timing> times;
  size_t bytes = 0;
  for (int r = 0; r < reps; ++r) times.push_back(deco::bench::timeOnce([&] { bytes = f().size(); }));
  return {deco::bench::median(times), bytes};
}

}  // namespace

int main(int argc, char** argv) {
  long triangles = argc > 1 ? std::atol(argv[1]) : 1000000;
  int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  int side = std::max(1, static_cast<int>(std::lround(std::sqrt(triangles / 2.0))));
  std::printf("%d × %d cells × 2 = %d triangles; median of %d runs (this thread alone)\n", side, side,
              2 * side * side, reps);
  for (bool meshes : {false, true}) {
    deco::Scene scene = surface(side, meshes);
    auto [obj, objBytes] = timed(reps, [&] { return deco::renderObj(scene, {.normals = true}); });
    std::printf("%s:\n  baseline, OBJ with normals: %6.0f ms wall, %6.0f ms CPU (%zu MB)\n",
                meshes ? "one mesh per row" : "polygons", obj.wall * 1e3, obj.cpu * 1e3, objBytes >> 20);
    for (bool binary : {false, true}) {
      auto [gltf, bytes] = timed(reps, [&] { return deco::renderGltf(scene, {.binary = binary}); });
      std::printf("  %s:                     %6.0f ms wall, %6.0f ms CPU (%zu MB), %.2fx the OBJ (CPU); goal < 1 s: %s\n",
                  binary ? ".glb " : ".gltf", gltf.wall * 1e3, gltf.cpu * 1e3, bytes >> 20, gltf.cpu / obj.cpu,
                  gltf.wall < 1 ? "ok" : gltf.cpu < 1 ? "ok in CPU time, MISS in wall time (load)" : "MISS");
    }
  }
  return 0;
}
