// Insert-and-query benchmark of CollisionIndex (see README.md): random short segments, each
// queried against the stored ones and then stored, as a growing tree does, against a plain
// uniform grid on the same segments (the baseline: scene and cell size known in advance, a
// vector of segment numbers per cell); the same inputs against a brute-force scan at a smaller
// count give the speed-up ratio.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <random>
#include <vector>

#include "env/collision_index.h"
#include "../common/random_segments.h"

using namespace deco;
using deco::bench::randomSegments;

namespace {

// Spatially coherent input, closer to a growing tree: random walks of 100 segments from random
// starting points, each segment starting where the previous one ended.
std::vector<Segment> randomWalks(int count, double size, double length, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0, size), angle(0, 2 * std::numbers::pi),
      len(0, length);
  std::vector<Segment> out;
  Vector2 at;
  for (int i = 0; i < count; ++i) {
    if (i % 100 == 0) at = {pos(rng), pos(rng)};
    double t = angle(rng), l = len(rng);
    Vector2 next = at + Vector2{std::cos(t), std::sin(t)} * l;
    out.push_back({at, next});
    at = next;
  }
  return out;
}

// Wall-clock and process CPU seconds since a start.
struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
};

struct Run {
  double time, cpu;
  int collisions;
};

Run finished(const Clock& start, int collisions) {
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start.wall).count(),
          double(std::clock() - start.cpu) / CLOCKS_PER_SEC, collisions};
}

// owners: how many consecutive segments share an owner (and so are not tested together).
Run runGrid(const std::vector<Segment>& segments, size_t count, size_t owners = 1) {
  Clock start;
  CollisionIndex index;
  int collisions = 0;
  for (size_t i = 0; i < count; ++i) {
    uint64_t owner = i / owners + 1;
    collisions += index.query(segments[i], owner);
    index.insert(segments[i], owner);
  }
  return finished(start, collisions);
}

// The baseline: a fixed grid of `cell`-sized cells over [0, size]², each cell a vector of the
// stored segments' numbers, a pair tested once through a per-segment stamp of the last query
// that saw it; the same predicate and epsilon as the index.
Run runPlainGrid(const std::vector<Segment>& segments, size_t count, double size, double cell) {
  Clock start;
  int n = static_cast<int>(std::ceil(size / cell));
  std::vector<std::vector<uint32_t>> cells(size_t(n) * n);
  std::vector<uint32_t> stamp(count, UINT32_MAX);
  Box scene;
  auto cellOf = [&](double v) { return std::clamp(static_cast<int>(std::floor(v / cell)), 0, n - 1); };
  int collisions = 0;
  for (uint32_t i = 0; i < count; ++i) {
    const Segment& s = segments[i];
    Box box = bounds(s);
    double eps = CollisionIndex::kRelativeEpsilon * std::max(scene.magnitude(), box.magnitude());
    Box range = box.expanded(2 * eps);
    int x0 = cellOf(range.min.x), x1 = cellOf(range.max.x);
    int y0 = cellOf(range.min.y), y1 = cellOf(range.max.y);
    bool hit = false;
    for (int y = y0; y <= y1 && !hit; ++y)
      for (int x = x0; x <= x1 && !hit; ++x)
        for (uint32_t j : cells[size_t(y) * n + x]) {
          if (stamp[j] == i) continue;
          stamp[j] = i;
          if (bounds(segments[j]).overlaps(range) && segmentsIntersect(s, segments[j], eps)) {
            hit = true;
            break;
          }
        }
    collisions += hit;
    x0 = cellOf(box.min.x), x1 = cellOf(box.max.x), y0 = cellOf(box.min.y), y1 = cellOf(box.max.y);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cells[size_t(y) * n + x].push_back(i);
    scene.add(box);
  }
  return finished(start, collisions);
}

Run runBruteForce(const std::vector<Segment>& segments, size_t count) {
  Clock start;
  std::vector<Shape> stored;
  Box scene;
  int collisions = 0;
  for (size_t i = 0; i < count; ++i) {
    const Segment& s = segments[i];
    Box box = bounds(s);
    // The index's epsilon: relative to the largest |coordinate| seen, the query's included.
    double eps = CollisionIndex::kRelativeEpsilon * std::max(scene.magnitude(), box.magnitude());
    Shape q = s;
    collisions += std::any_of(stored.begin(), stored.end(),
                              [&](const Shape& t) { return intersects(q, t, eps); });
    stored.push_back(s);
    scene.add(box);
  }
  return finished(start, collisions);
}

template <class F>
Run best(int repeats, F&& f) {
  Run r = f();
  for (int i = 1; i < repeats; ++i) {
    Run next = f();
    r.time = std::min(r.time, next.time);
    r.cpu = std::min(r.cpu, next.cpu);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int count = argc > 1 ? std::atoi(argv[1]) : 100000;
  int small = argc > 2 ? std::atoi(argv[2]) : 10000;
  double size = 1000, length = 4;  // a 1000 × 1000 scene, lengths uniform in [0, 4]
  auto segments = randomSegments(count, size, length, 2012);

  // Rates in M insert-and-query/s, by wall-clock and by CPU time (the steadier one on a
  // shared machine).
  auto rates = [&](const Run& r) {
    static char text[96];
    std::snprintf(text, sizeof text, "%.3f s wall, %.3f s CPU: %.2f M/s wall, %.2f M/s CPU", r.time,
                  r.cpu, count / r.time / 1e6, count / r.cpu / 1e6);
    return text;
  };
  Run grid = best(5, [&] { return runGrid(segments, segments.size()); });
  std::printf("index, %d segments: %s, %.1f %% collide\n", count, rates(grid),
              100.0 * grid.collisions / count);
  Run plain = best(5, [&] { return runPlainGrid(segments, segments.size(), size, length); });
  std::printf("plain grid (baseline), same segments: %s%s\n", rates(plain),
              plain.collisions == grid.collisions ? "" : "  ANSWERS DIFFER");
  double ratio = plain.cpu / grid.cpu;
  std::printf("index / plain grid (CPU): %.2f×; goal ≥ 3 M/s and ≥ 0.75×: %s\n", ratio,
              count / grid.cpu >= 3e6 && ratio >= 0.75 ? "met" : "not met");

  auto walks = randomWalks(count, size, length, 2012);
  Run walk = best(5, [&] { return runGrid(walks, walks.size(), 100); });
  std::printf("index, %d segments in walks of 100: %s, %.1f %% collide\n", count, rates(walk),
              100.0 * walk.collisions / count);

  size_t n = std::min<size_t>(small, segments.size());
  Run gridSmall = best(5, [&] { return runGrid(segments, n); });
  Run brute = best(3, [&] { return runBruteForce(segments, n); });
  std::printf("at %zu segments: index %.4f s CPU, brute force %.4f s CPU, ratio %.0f×%s\n", n,
              gridSmall.cpu, brute.cpu, brute.cpu / gridSmall.cpu,
              gridSmall.collisions == brute.collisions ? "" : "  ANSWERS DIFFER");
  return gridSmall.collisions == brute.collisions && plain.collisions == grid.collisions ? 0 : 1;
}
