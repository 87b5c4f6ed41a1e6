// bench/topology/loop_bench.cpp: the Loop subdivision of loop-torus.js (Listing 6 on the same
// torus, in the same order) on the C++ Topology, with positions and the processed flags in
// vectors by module id: the native reference that bench/topology/run compares the scriptal to.
// Prints the same lines as the scriptal (triangles and position checksum after each pass).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "reference/topology.h"

namespace {

using deco::ModuleId;
using deco::Topology;

struct Vec3 {
  double x, y, z;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }

const deco::Label kVertex = std::string("vertex");

class Mesh {
 public:
  explicit Mesh(int n) {
    std::vector<ModuleId> grid;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / n, r = 3 + std::cos(v);
        grid.push_back(create({r * std::cos(u), r * std::sin(u), std::sin(v)}));
      }
    }
    auto at = [&](int i, int j) { return grid[((i + n) % n) * n + (j + n) % n]; };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        topology.setAll(at(i, j), kVertex,
                        {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), at(i - 1, j), at(i - 1, j - 1), at(i, j - 1)});
    vertices_ = std::move(created_);
  }

  // One produce pass: every vertex of the last pass, in creation order, then the removals.
  void pass() {
    topology.beginStep();
    std::vector<ModuleId> list = std::move(vertices_);
    created_.clear();
    for (ModuleId v : list) processed_[v] = 0;
    for (ModuleId v : list) {
      processed_[v] = 1;
      produce(v);
    }
    for (ModuleId m : topology.takeDelayedRemovals()) topology.removeModule(m);
    vertices_ = std::move(created_);
  }

  std::string summary() const {
    size_t degrees = 0;
    double sum = 0;
    for (ModuleId m : vertices_) {
      degrees += topology.getAll(m, kVertex).size();
      sum += pos_[m].x + 2 * pos_[m].y * pos_[m].y + 3 * pos_[m].z * pos_[m].z;
    }
    char text[96];
    std::snprintf(text, sizeof text, "triangles=%zu checksum=%.6f", degrees / 3, sum);
    return text;
  }
  size_t vertexCount() const { return vertices_.size(); }

  Topology topology;

 private:
  ModuleId create(Vec3 p) {
    ModuleId id = pos_.size();
    pos_.push_back(p);
    processed_.push_back(1);  // created in this pass: not produced in it
    created_.push_back(id);
    return id;
  }

  void insert(ModuleId v, ModuleId p, ModuleId q) {
    topology.setAll(v, kVertex, {p, q});
    topology.replace(q, kVertex, p, v);
    topology.replace(p, kVertex, q, v);
  }

  void produce(ModuleId self) {
    Topology::Neighbours neighbours = topology.getAllOld(self, kVertex);
    size_t n = neighbours.size();
    double c = 3.0 / 8.0 + 0.25 * std::cos(2 * std::numbers::pi / static_cast<double>(n));
    double w = (5.0 / 8.0) / static_cast<double>(n) - c * c / static_cast<double>(n);
    ModuleId newVertex = create((1 - static_cast<double>(n) * w) * pos_[self]);
    topology.move(newVertex, self);
    for (ModuleId q : neighbours) {
      pos_[newVertex] = pos_[newVertex] + w * pos_[q];
      if (processed_[q]) continue;
      Vec3 vpos = 3.0 / 8.0 * pos_[self] + 3.0 / 8.0 * pos_[q] + 1.0 / 8.0 * pos_[topology.getPreviousOld(self, kVertex, q)] +
                  1.0 / 8.0 * pos_[topology.getNextOld(self, kVertex, q)];
      insert(create(vpos), newVertex, q);
    }
    for (ModuleId midEdge : topology.getAll(newVertex, kVertex)) {
      ModuleId edgeNeighbour = topology.getPrevious(midEdge, kVertex, newVertex);
      if (!processed_[edgeNeighbour]) continue;
      topology.setAll(midEdge, kVertex,
                      {newVertex, topology.getPrevious(newVertex, kVertex, midEdge),
                       topology.getNext(edgeNeighbour, kVertex, midEdge), edgeNeighbour,
                       topology.getPrevious(edgeNeighbour, kVertex, midEdge), topology.getNext(newVertex, kVertex, midEdge)});
    }
    topology.delayRemoval(self);
  }

  std::vector<Vec3> pos_{{0, 0, 0}};     // by id; id 0 is no module
  std::vector<char> processed_{1};
  std::vector<ModuleId> vertices_, created_;
};

}  // namespace

int main(int argc, char** argv) {
  int cells = argc > 1 ? std::atoi(argv[1]) : 72, passes = argc > 2 ? std::atoi(argv[2]) : 2;
  Mesh mesh(cells);
  std::printf("bench-topology start vertices=%zu %s\n", mesh.vertexCount(), mesh.summary().c_str());
  for (int p = 1; p <= passes; ++p) {
    auto t0 = std::chrono::steady_clock::now();
    mesh.pass();
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("bench-topology pass=%d ms=%.0f vertices=%zu %s\n", p, ms, mesh.vertexCount(), mesh.summary().c_str());
  }
}
