#include "geometry/vv_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

namespace deco {
namespace {

struct Triangle {
  std::array<uint32_t, 3> v;  // OBJ indices
  const ObjFace* face;
  Vector3 normal;             // not normalised: twice the area
};

// The faces along one undirected edge: the triangles and whether each runs low → high.
struct EdgeFaces {
  uint32_t count = 0;
  uint32_t triangle[2] = {0, 0};
  bool forward[2] = {false, false};
};

uint64_t edgeKey(uint32_t a, uint32_t b) {
  return (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

std::string vertexName(uint32_t objIndex) { return "vertex " + std::to_string(objIndex + 1); }

[[noreturn]] void fail(const ObjMesh& mesh, const std::string& message) {
  throw MeshError(mesh.source + ": " + message);
}
[[noreturn]] void failAt(const ObjMesh& mesh, const ObjFace& face, const std::string& message) {
  throw MeshError(mesh.source + ":" + std::to_string(face.line) + ": " + message);
}

std::vector<Triangle> triangulate(const ObjMesh& mesh) {
  std::vector<Triangle> triangles;
  for (const ObjFace& face : mesh.faces) {
    const auto& v = face.vertices;
    for (size_t i = 0; i < v.size(); ++i) {
      if (std::find(v.begin() + static_cast<long>(i) + 1, v.end(), v[i]) != v.end())
        failAt(mesh, face, "degenerate face: " + vertexName(v[i]) + " appears twice");
    }
    for (size_t i = 1; i + 1 < v.size(); ++i) {
      Triangle t{{v[0], v[i], v[i + 1]}, &face, {}};
      Vector3 a = mesh.positions[v[0]], e1 = mesh.positions[v[i]] - a, e2 = mesh.positions[v[i + 1]] - a;
      t.normal = e1.cross(e2);
      double scale = e1.length() * e2.length();
      if (!(t.normal.length() > 1e-12 * scale))
        failAt(mesh, face, "degenerate face: the triangle of " + vertexName(v[0]) + ", " + vertexName(v[i]) +
                               " and " + vertexName(v[i + 1]) + " has no area");
      triangles.push_back(t);
    }
  }
  return triangles;
}

std::unordered_map<uint64_t, EdgeFaces> edgesOf(const ObjMesh& mesh, const std::vector<Triangle>& triangles) {
  std::unordered_map<uint64_t, EdgeFaces> edges;
  edges.reserve(triangles.size() * 2);
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    for (int i = 0; i < 3; ++i) {
      uint32_t a = triangles[t].v[i], b = triangles[t].v[(i + 1) % 3];
      EdgeFaces& e = edges[edgeKey(a, b)];
      if (e.count == 2) {
        fail(mesh, "non-manifold edge between " + vertexName(a) + " and " + vertexName(b) +
                       ": it lies on more than two faces (lines " + std::to_string(triangles[e.triangle[0]].face->line) +
                       ", " + std::to_string(triangles[e.triangle[1]].face->line) + " and " +
                       std::to_string(triangles[t].face->line) + ")");
      }
      e.triangle[e.count] = t;
      e.forward[e.count] = a < b;
      ++e.count;
      if (e.count == 2 && e.forward[0] == e.forward[1]) {
        fail(mesh, "the faces on lines " + std::to_string(triangles[e.triangle[0]].face->line) + " and " +
                       std::to_string(triangles[t].face->line) + " run the same way along the edge between " +
                       vertexName(a) + " and " + vertexName(b) +
                       " (inconsistently oriented, or a non-manifold edge)");
      }
    }
  }
  return edges;
}

// Normals further apart than `limit` radians (plus 1e-9, so that a right angle is no crease at
// 90°) make a crease.
bool isCrease(const EdgeFaces& e, const std::vector<Triangle>& triangles, double limit, bool anyAngle) {
  if (e.count != 2) return false;
  const Triangle& t0 = triangles[e.triangle[0]];
  const Triangle& t1 = triangles[e.triangle[1]];
  if (t0.face->smoothingGroup != t1.face->smoothingGroup) return true;
  if (!anyAngle) return false;
  double between = std::atan2(t0.normal.cross(t1.normal).length(), t0.normal.dot(t1.normal));
  return between > limit + 1e-9;
}

}  // namespace

VvMesh buildVvMesh(const ObjMesh& mesh, const VvOptions& options) {
  double angle = options.creaseAngleDegrees;
  if (!(angle >= 0 && angle <= 180))
    throw MeshError(mesh.source + ": creaseAngle " + std::to_string(angle) + " is not between 0 and 180 degrees");
  double limit = angle * std::numbers::pi / 180;
  bool anyAngle = angle < 180;

  std::vector<Triangle> triangles = triangulate(mesh);
  auto edges = edgesOf(mesh, triangles);

  // Around vertex v of triangle (v, a, b), b follows a.
  struct Link {
    uint32_t from, to;
  };
  std::vector<std::vector<Link>> links(mesh.positions.size());
  for (const Triangle& t : triangles) {
    for (int i = 0; i < 3; ++i) links[t.v[i]].push_back({t.v[(i + 1) % 3], t.v[(i + 2) % 3]});
  }

  VvMesh vv;
  std::vector<uint32_t> meshIndex(mesh.positions.size(), UINT32_MAX);
  for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
    if (links[v].empty()) continue;
    meshIndex[v] = static_cast<uint32_t>(vv.objIndex.size());
    vv.objIndex.push_back(v);
    vv.positions.push_back(mesh.positions[v]);
  }
  size_t n = vv.objIndex.size();
  vv.vertex.resize(n);
  vv.boundary.resize(n);
  vv.crease.resize(n);

  std::unordered_map<uint32_t, uint32_t> follows, precedes;
  for (size_t m = 0; m < n; ++m) {
    uint32_t v = vv.objIndex[m];
    follows.clear();
    precedes.clear();
    for (const Link& l : links[v]) {
      follows[l.from] = l.to;
      precedes[l.to] = l.from;
    }
    // An open fan starts at the neighbour nothing precedes; a closed one at the smallest.
    uint32_t start = UINT32_MAX;
    bool open = false;
    for (const Link& l : links[v]) {
      if (!precedes.contains(l.from)) {
        if (!open || l.from < start) start = l.from;
        open = true;
      } else if (!open) {
        start = std::min(start, l.from);
      }
    }
    std::vector<uint32_t> ring{start};
    for (auto it = follows.find(start); it != follows.end() && it->second != start; it = follows.find(it->second))
      ring.push_back(it->second);
    size_t expected = follows.size();
    for (const auto& [to, from] : precedes) expected += follows.contains(to) ? 0 : 1;
    if (ring.size() != expected) {
      fail(mesh, vertexName(v) + " is non-manifold: its faces form more than one fan around it (" +
                     std::to_string(ring.size()) + " of its " + std::to_string(expected) +
                     " neighbours lie on one fan)");
    }
    std::vector<uint32_t>& out = vv.vertex[m];
    out.reserve(ring.size());
    for (uint32_t q : ring) {
      out.push_back(meshIndex[q]);
      if (isCrease(edges.at(edgeKey(v, q)), triangles, limit, anyAngle)) vv.crease[m].push_back(meshIndex[q]);
    }
    if (open) vv.boundary[m] = {out.front(), out.back()};
  }

  vv.triangles.reserve(triangles.size());
  for (const Triangle& t : triangles) vv.triangles.push_back({meshIndex[t.v[0]], meshIndex[t.v[1]], meshIndex[t.v[2]]});
  return vv;
}

}  // namespace deco
