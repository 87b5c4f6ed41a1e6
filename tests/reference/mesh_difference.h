// Whether two triangle meshes are the same up to the numbering of their vertices: each vertex of
// one within a tolerance of exactly one of the other's, one to one, and the same triangles with
// the same winding. Shared by tests/script/loop_subdivision_test.cpp (the scriptal's OBJ against
// the half-edge reference) and bench/loop (the native vv-system against both); vertices are
// matched through a grid of cells, so meshes of a few hundred thousand vertices compare at once.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "half_edge_loop.h"

namespace loopref {

// Why `got` is not `expected` (empty if it is). `tolerance` (by coordinate) must be under the
// grid's cell, 1e-6.
inline std::string meshDifference(const Mesh& got, const Mesh& expected, double tolerance) {
  if (got.points.size() != expected.points.size() || got.faces.size() != expected.faces.size())
    return std::to_string(got.points.size()) + " vertices and " + std::to_string(got.faces.size()) + " triangles, expected " +
           std::to_string(expected.points.size()) + " and " + std::to_string(expected.faces.size());
  const double cell = 1e-6;
  auto cellOf = [&](double x) { return static_cast<int64_t>(std::floor(x / cell)); };
  auto key = [](int64_t x, int64_t y, int64_t z) { return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791); };
  std::unordered_multimap<int64_t, int> grid;
  for (size_t i = 0; i < expected.points.size(); ++i) {
    const auto& p = expected.points[i];
    grid.emplace(key(cellOf(p[0]), cellOf(p[1]), cellOf(p[2])), static_cast<int>(i));
  }
  std::vector<int> to(got.points.size());
  std::vector<char> used(expected.points.size(), 0);
  for (size_t i = 0; i < got.points.size(); ++i) {
    const auto& p = got.points[i];
    std::set<int> near;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto [b, e] = grid.equal_range(key(cellOf(p[0]) + dx, cellOf(p[1]) + dy, cellOf(p[2]) + dz));
          for (auto it = b; it != e; ++it) {
            const auto& q = expected.points[it->second];
            if (std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])}) <= tolerance)
              near.insert(it->second);
          }
        }
    if (near.size() != 1 || used[*near.begin()]++) {
      char within[32];
      std::snprintf(within, sizeof within, "%g", tolerance);
      return "vertex " + std::to_string(i + 1) + " has " + std::to_string(near.size()) + " expected vertices within " +
             within + (near.size() == 1 ? ", taken already" : "");
    }
    to[i] = *near.begin();
  }
  auto canonical = [](Tri f) {
    while (f[0] > f[1] || f[0] > f[2]) f = {f[1], f[2], f[0]};
    return f;
  };
  std::vector<Tri> a, b;
  for (const auto& f : got.faces) a.push_back(canonical({to[f[0]], to[f[1]], to[f[2]]}));
  for (const auto& f : expected.faces) b.push_back(canonical(f));
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b ? "" : "the triangles differ";
}

}  // namespace loopref
