// Random short segments for the geometry benchmarks (bench/collision, bench/biggest_circle):
// `count` segments with a start uniform in [0, size]² and a direction and length uniform in
// [0, 2π) × [0, length], from a seeded std::mt19937, so every run draws the same input.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "env/collision_shape.h"

namespace deco::bench {

inline std::vector<Segment> randomSegments(int count, double size, double length, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0, size), angle(0, 2 * std::numbers::pi), len(0, length);
  std::vector<Segment> out;
  for (int i = 0; i < count; ++i) {
    Vector2 a{pos(rng), pos(rng)};
    double t = angle(rng), l = len(rng);
    out.push_back({a, a + Vector2{std::cos(t), std::sin(t)} * l});
  }
  return out;
}

}  // namespace deco::bench
