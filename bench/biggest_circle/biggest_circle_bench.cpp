// Query time of the largest empty circle (src/env/biggest_circle.h) at N obstacle segments (see
// README.md): random short segments, which cross each other now and then, and disjoint disc
// outlines such as an ornament's elements, each searched from scratch; and an ornament's growth
// through the incremental search, as the BiggestCircle environment runs it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <vector>

#include "env/biggest_circle.h"
#include "../common/random_segments.h"

using namespace deco;
using deco::bench::randomSegments;

namespace {

// Outlines of 16-gons on a jittered grid, no two touching: count segments in all.
std::vector<Segment> discOutlines(int count, double size, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  int discs = std::max(1, count / 16), side = static_cast<int>(std::ceil(std::sqrt(discs)));
  double cell = size / side;
  std::vector<Segment> out;
  for (int d = 0; d < discs; ++d) {
    Vector2 c{(d % side + 0.5 + jitter(rng)) * cell, (d / side + 0.5 + jitter(rng)) * cell};
    double r = 0.25 * cell;
    for (int i = 0; i < 16; ++i) {
      double a = 2 * std::numbers::pi * i / 16, b = 2 * std::numbers::pi * (i + 1) / 16;
      out.push_back({c + Vector2{std::cos(a), std::sin(a)} * r, c + Vector2{std::cos(b), std::sin(b)} * r});
    }
  }
  return out;
}

double bestSeconds(const std::vector<Segment>& obstacles, const Polygon& box, int reps, double& radius) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    auto start = std::chrono::steady_clock::now();
    auto circle = largestEmptyCircle(obstacles, box);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    radius = circle ? circle->radius : 0;
  }
  return best;
}

// An ornament's growth: each circle found gets a 16-gon 0.9 times its size, until `count`
// segments; returns the mean time of the incremental searches over the last tenth of them.
double fillSeconds(int count, double size, double& radius) {
  Polygon box{{{0, 0}, {size, 0}, {size, size}, {0, size}}};
  EmptyCircleSearch search(box);
  int discs = count / 16, timed = 0;
  double total = 0;
  for (int d = 0; d < discs; ++d) {
    auto start = std::chrono::steady_clock::now();
    auto circle = search.find();
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (d >= discs - std::max(1, discs / 10)) total += t, ++timed;
    if (!circle) break;
    radius = circle->radius;
    double r = 0.9 * circle->radius;
    for (int i = 0; i < 16; ++i) {
      double a = 2 * std::numbers::pi * i / 16, b = 2 * std::numbers::pi * (i + 1) / 16;
      search.add({circle->center + Vector2{std::cos(a), std::sin(a)} * r,
                  circle->center + Vector2{std::cos(b), std::sin(b)} * r});
    }
  }
  return total / std::max(timed, 1);
}

}  // namespace

int main(int argc, char** argv) {
  int largest = argc > 1 ? std::atoi(argv[1]) : 100000;
  const double size = 1000;
  Polygon box{{{0, 0}, {size, 0}, {size, size}, {0, size}}};
  for (int n = 100; n <= largest; n *= 10) {
    int reps = n >= 100000 ? 3 : 5;
    double r1, r2;
    double random = bestSeconds(randomSegments(n, size, 4, 1), box, reps, r1);
    double discs = bestSeconds(discOutlines(n, size, 2), box, reps, r2);
    std::printf("%7d segments: from scratch: random short %8.2f ms (r = %.3f), disc outlines %8.2f ms (r = %.3f)\n",
                n, random * 1e3, r1, discs * 1e3, r2);
    if (n <= 10000) {
      double r3 = 0, fill = fillSeconds(n, size, r3);
      std::printf("%7d segments: incremental, filling circles with discs: %8.3f ms per search (r = %.3f)\n", n,
                  fill * 1e3, r3);
    }
  }
}
