// An independent reference of Loop subdivision on a half-edge mesh, with boundary and crease
// rules, shared by tests/script/loop_subdivision_test.cpp and bench/loop. It shares nothing
// with src/ on purpose: it is what the vv-system scriptal (scriptals/paper/loop-subdivision.js)
// is checked and timed against.
//
// Rules (Loop 1987; boundaries and creases as in Hoppe et al. 1994): an edge is sharp if it
// is on the boundary (one face) or a crease. A vertex with fewer than two sharp edges moves to
// (1 - n w) p + w Σ q over its n neighbours, w = (5/8 - (3/8 + cos(2π/n)/4)²) / n; with
// exactly two, to 3/4 p + 1/8 (a + b) over the two sharp neighbours; with more it stays. A
// smooth edge p–q gets 3/8 (p + q) + 1/8 (r + s), r and s opposite it; a sharp one 1/2 (p + q).
// Old vertex i stays vertex i; the edge points follow in order of their first half-edge. Each
// face (a, b, c) becomes (a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca); the halves of a
// crease are creases.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace loopref {

using Vec = std::array<double, 3>;
using Tri = std::array<int, 3>;

inline Vec add(Vec a, Vec b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec scale(double s, Vec a) { return {s * a[0], s * a[1], s * a[2]}; }

inline uint64_t key(int a, int b) { return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b); }
inline uint64_t undirectedKey(int a, int b) { return a < b ? key(a, b) : key(b, a); }

struct Mesh {
  std::vector<Vec> points;
  std::vector<Tri> faces;  // counter-clockwise seen from outside
  std::vector<std::pair<int, int>> creases;
};

// Half-edge h runs from origin[h] to origin[next(h)] in face h / 3; twin[h] = -1 on a boundary.
struct HalfEdges {
  std::vector<int> origin, twin;
  static int next(int h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static int prev(int h) { return h % 3 == 0 ? h + 2 : h - 1; }
  int target(int h) const { return origin[next(h)]; }

  explicit HalfEdges(const Mesh& m) {
    origin.reserve(3 * m.faces.size());
    for (const Tri& f : m.faces) origin.insert(origin.end(), f.begin(), f.end());
    std::unordered_map<uint64_t, int> byEnds;
    byEnds.reserve(origin.size());
    for (int h = 0; h < static_cast<int>(origin.size()); ++h) byEnds.emplace(key(origin[h], target(h)), h);
    twin.assign(origin.size(), -1);
    for (int h = 0; h < static_cast<int>(origin.size()); ++h) {
      auto it = byEnds.find(key(target(h), origin[h]));
      if (it != byEnds.end()) twin[h] = it->second;
    }
  }
};

inline Mesh subdivide(const Mesh& m) {
  HalfEdges he(m);
  const int halfEdges = static_cast<int>(he.origin.size());
  std::unordered_set<uint64_t> creaseSet;
  for (auto [a, b] : m.creases) creaseSet.insert(undirectedKey(a, b));

  size_t nv = m.points.size();
  std::vector<Vec> sum(nv, Vec{0, 0, 0}), sharpSum(nv, Vec{0, 0, 0});
  std::vector<int> valence(nv, 0), sharpCount(nv, 0);
  std::vector<char> sharp(halfEdges, 0);
  for (int h = 0; h < halfEdges; ++h) {
    int a = he.origin[h], b = he.target(h);
    sum[a] = add(sum[a], m.points[b]);
    ++valence[a];
    if (he.twin[h] < 0) {  // b's edge to a has no half-edge of its own
      sum[b] = add(sum[b], m.points[a]);
      ++valence[b];
    }
    sharp[h] = he.twin[h] < 0 || (!creaseSet.empty() && creaseSet.contains(undirectedKey(a, b)));
    if (sharp[h] && (he.twin[h] < 0 || h < he.twin[h])) {
      sharpSum[a] = add(sharpSum[a], m.points[b]);
      sharpSum[b] = add(sharpSum[b], m.points[a]);
      ++sharpCount[a];
      ++sharpCount[b];
    }
  }

  Mesh out;
  out.points.reserve(nv + halfEdges / 2 + 1);
  for (size_t v = 0; v < nv; ++v) {
    const Vec& p = m.points[v];
    if (sharpCount[v] == 2) {
      out.points.push_back(add(scale(0.75, p), scale(0.125, sharpSum[v])));
    } else if (sharpCount[v] > 2) {
      out.points.push_back(p);
    } else {
      double n = valence[v];
      double c = 0.375 + 0.25 * std::cos(2 * std::numbers::pi / n);
      double w = (0.625 - c * c) / n;
      out.points.push_back(add(scale(1 - n * w, p), scale(w, sum[v])));
    }
  }

  std::vector<int> edgePoint(halfEdges, -1);
  for (int h = 0; h < halfEdges; ++h) {
    int t = he.twin[h];
    if (t >= 0 && t < h) continue;  // its twin made the point
    int a = he.origin[h], b = he.target(h);
    Vec p = add(m.points[a], m.points[b]);
    if (sharp[h]) {
      p = scale(0.5, p);
    } else {
      Vec opposite = add(m.points[he.origin[HalfEdges::prev(h)]], m.points[he.origin[HalfEdges::prev(t)]]);
      p = add(scale(0.375, p), scale(0.125, opposite));
    }
    edgePoint[h] = static_cast<int>(out.points.size());
    if (t >= 0) edgePoint[t] = edgePoint[h];
    out.points.push_back(p);
  }

  out.faces.reserve(4 * m.faces.size());
  for (size_t f = 0; f < m.faces.size(); ++f) {
    int h = static_cast<int>(3 * f);
    int a = he.origin[h], b = he.origin[h + 1], c = he.origin[h + 2];
    int ab = edgePoint[h], bc = edgePoint[h + 1], ca = edgePoint[h + 2];
    out.faces.push_back({a, ab, ca});
    out.faces.push_back({b, bc, ab});
    out.faces.push_back({c, ca, bc});
    out.faces.push_back({ab, bc, ca});
  }
  if (!creaseSet.empty()) {
    for (int h = 0; h < halfEdges; ++h) {
      int t = he.twin[h];
      if (t < 0 || t < h || !sharp[h]) continue;  // interior creases, once each
      out.creases.push_back({he.origin[h], edgePoint[h]});
      out.creases.push_back({edgePoint[h], he.target(h)});
    }
  }
  return out;
}

}  // namespace loopref
