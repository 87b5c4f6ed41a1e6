// Insert-and-query benchmark of CollisionIndex (see README.md): random short segments, each
// queried against the stored ones and then stored, as a growing tree does; the same inputs
// against a brute-force scan at a smaller count give the speed-up ratio.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Run {
  double time;
  int collisions;
};

// owners: how many consecutive segments share an owner (and so are not tested together).
Run runGrid(const std::vector<Segment>& segments, size_t count, size_t owners = 1) {
  auto start = std::chrono::steady_clock::now();
  CollisionIndex index;
  int collisions = 0;
  for (size_t i = 0; i < count; ++i) {
    uint64_t owner = i / owners + 1;
    collisions += index.query(segments[i], owner);
    index.insert(segments[i], owner);
  }
  return {seconds(start), collisions};
}

Run runBruteForce(const std::vector<Segment>& segments, size_t count) {
  auto start = std::chrono::steady_clock::now();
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
  return {seconds(start), collisions};
}

template <class F>
Run best(int repeats, F&& f) {
  Run r = f();
  for (int i = 1; i < repeats; ++i) {
    Run next = f();
    r.time = std::min(r.time, next.time);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int count = argc > 1 ? std::atoi(argv[1]) : 100000;
  int small = argc > 2 ? std::atoi(argv[2]) : 10000;
  double size = 1000, length = 4;  // a 1000 × 1000 scene, lengths uniform in [0, 4]
  auto segments = randomSegments(count, size, length, 2012);

  Run grid = best(5, [&] { return runGrid(segments, segments.size()); });
  std::printf("grid, %d segments: %.3f s, %.2f M insert-and-query/s, %.1f %% collide\n", count,
              grid.time, count / grid.time / 1e6, 100.0 * grid.collisions / count);

  auto walks = randomWalks(count, size, length, 2012);
  Run walk = best(5, [&] { return runGrid(walks, walks.size(), 100); });
  std::printf("grid, %d segments in walks of 100: %.3f s, %.2f M insert-and-query/s, %.1f %% collide\n",
              count, walk.time, count / walk.time / 1e6, 100.0 * walk.collisions / count);

  size_t n = std::min<size_t>(small, segments.size());
  Run gridSmall = best(5, [&] { return runGrid(segments, n); });
  Run brute = best(3, [&] { return runBruteForce(segments, n); });
  std::printf("at %zu segments: grid %.4f s, brute force %.4f s, ratio %.0f×%s\n", n,
              gridSmall.time, brute.time, brute.time / gridSmall.time,
              gridSmall.collisions == brute.collisions ? "" : "  ANSWERS DIFFER");
  return gridSmall.collisions == brute.collisions ? 0 : 1;
}
