// Loop subdivision benchmark (see README.md): a torus of 10,240 triangles subdivided twice, to
// 163,840, by scriptals/paper/loop-subdivision.js under deco (the vv-system of Listing 6, its
// rules in the scriptal, Topology in the JS prelude), by the native half-edge reference of
// tests/reference/half_edge_loop.h and by the native vv-system of vv_loop.h (the scriptal's
// algorithm in C++), in the same run; time per step and their ratios. The native vv-system's
// meshes are checked against the half-edge reference's and the scriptal's OBJ (exit 2 if not).
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "reference/half_edge_loop.h"
#include "reference/mesh_difference.h"
#include "reference/obj_triangles.h"
#include "vv_loop.h"

namespace {

// A torus around z: `around` × `tube` quads, each split in two, wound outwards.
loopref::Mesh torus(int around, int tube, double major, double minor) {
  loopref::Mesh m;
  for (int i = 0; i < around; ++i) {
    double u = 2 * std::numbers::pi * i / around;
    for (int j = 0; j < tube; ++j) {
      double v = 2 * std::numbers::pi * j / tube;
      double r = major + minor * std::cos(v);
      m.points.push_back({r * std::cos(u), r * std::sin(u), minor * std::sin(v)});
    }
  }
  auto at = [&](int i, int j) { return (i % around) * tube + (j % tube); };
  for (int i = 0; i < around; ++i) {
    for (int j = 0; j < tube; ++j) {
      int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      m.faces.push_back({a, b, c});
      m.faces.push_back({a, c, d});
    }
  }
  return m;
}

// The torus without its last ring of quads around the tube (two boundary loops), with the
// edges of the tube's first circle from boundary to boundary as creases (so its ends are
// corners): for the native vv-system's boundary and crease rules.
loopref::Mesh openCreasedBand(int around, int tube) {
  loopref::Mesh closed = torus(around, tube, 2.0, 0.7), m;
  m.points = closed.points;
  for (size_t f = 0; f < closed.faces.size(); ++f)
    if (static_cast<int>(f / 2) % tube != tube - 1) m.faces.push_back(closed.faces[f]);
  for (int j = 0; j + 1 < tube; ++j) m.creases.push_back({j, j + 1});
  return m;
}

void writeObj(const loopref::Mesh& m, const std::string& path) {
  std::ofstream out(path);
  char line[128];
  for (const auto& p : m.points) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    out << line;
  }
  for (const auto& f : m.faces) out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct DecoRun {
  std::map<int, double> produce, render;  // ms per step, wall clock (Date.now in the scriptal)
  double wall = 0;                        // s, the whole process
  double cpu = 0;                         // ms, user + system time of the process (all threads)
  bool ok = false;
};

double childrenCpuMs() {
  rusage u;
  getrusage(RUSAGE_CHILDREN, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

long minorFaults() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

double processCpuMs() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

constexpr int kSteps = 2;  // subdivisions of the torus

// One native side's steps, timed per step by wall clock, process CPU clock and minor page faults.
struct StepTimes {
  double wall[kSteps], cpu[kSteps], faults[kSteps];
};

// The median over `runs` of one of their figures at step s.
double medianOf(const std::vector<StepTimes>& runs, double (StepTimes::*figure)[kSteps], int s) {
  std::vector<double> v;
  for (const StepTimes& r : runs) v.push_back((r.*figure)[s]);
  return median(v);
}

// Runs `setUp()` and then `step(state)` once a step in a child process of its own (fork), timing
// the steps, and returns the times (false if the child failed). Each repetition of a native side
// so starts from fresh memory, as the scriptal does in the deco process of each of its runs: run
// in this process, the second and later repetitions reused the pages the first had freed (no
// page faults at all from the third on) and took half the time or less of the first.
template <class SetUp, class Step>
bool timeInChild(SetUp&& setUp, Step&& step, StepTimes& out) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  pid_t child = fork();
  if (child < 0) return false;
  if (child == 0) {
    close(fds[0]);
    StepTimes t{};
    auto state = setUp();
    for (int s = 0; s < kSteps; ++s) {
      auto start = std::chrono::steady_clock::now();
      double cpu = processCpuMs();
      long faults = minorFaults();
      step(state);
      t.cpu[s] = processCpuMs() - cpu;
      t.faults[s] = static_cast<double>(minorFaults() - faults);
      t.wall[s] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    bool written = write(fds[1], &t, sizeof t) == static_cast<ssize_t>(sizeof t);
    _exit(written ? 0 : 1);
  }
  close(fds[1]);
  bool read_ = read(fds[0], &out, sizeof out) == static_cast<ssize_t>(sizeof out);
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return read_ && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

DecoRun runDeco(const std::string& deco, const std::string& timed, const std::string& mesh, int steps,
                const std::string& output) {
  // timed.js reads bench/scriptals/timing.js, scriptals/paper/loop-subdivision.js (which a deco
  // outside the repository's build folder does not allow by itself) and the mesh.
  std::filesystem::path bench = std::filesystem::path(timed).parent_path().parent_path();
  std::string command = "'" + deco + "' run '" + timed + "'";
  for (const auto& folder : {bench / "scriptals", bench.parent_path() / "scriptals", std::filesystem::path(mesh).parent_path()})
    command += " --allow-read '" + folder.string() + "'";
  command += " --set mesh='" + mesh + "' --set steps=" + std::to_string(steps) + " -o '" + output + "' 2>&1";
  DecoRun run;
  double cpuBefore = childrenCpuMs();
  auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  static const std::regex pass(R"(bench-pass step=(\d+) produce_ms=(\d+) render_ms=(\d+))");
  char buffer[4096];
  std::string all;
  while (std::fgets(buffer, sizeof buffer, pipe)) {
    std::string line = buffer;
    all += line;
    std::smatch m;
    if (std::regex_search(line, m, pass)) {
      run.produce[std::stoi(m[1])] = std::stod(m[2]);
      run.render[std::stoi(m[1])] = std::stod(m[3]);
    }
  }
  int status = pclose(pipe);
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.cpu = childrenCpuMs() - cpuBefore;
  run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!run.ok) std::fprintf(stderr, "deco failed:\n%s", all.c_str());
  return run;
}

// The native vv-system against the half-edge reference, `steps` steps of `input`: its last mesh,
// or nothing (with a message) if a step's differs.
std::optional<loopref::Mesh> vvMatchingHalfEdges(const loopref::Mesh& input, int steps, const char* what) {
  loopref::Mesh reference = input;
  vvloop::LoopSystem vv(input);
  for (int s = 1; s <= steps; ++s) {
    reference = loopref::subdivide(reference);
    vv.step();
    std::string why = loopref::meshDifference(vv.mesh(), reference, 1e-12);
    if (!why.empty()) {
      std::fprintf(stderr, "%s, step %d: the native vv-system's mesh is not the half-edge reference's: %s\n", what, s,
                   why.c_str());
      return std::nullopt;
    }
  }
  return vv.mesh();
}

}  // namespace

int main(int argc, char** argv) {
  loopref::Mesh input = torus(80, 64, 2.0, 0.7);
  if (argc == 3 && std::string(argv[1]) == "--torus") {  // the input only, for bench/loop/profile
    writeObj(input, argv[2]);
    return 0;
  }
  if (argc < 4) {
    std::fprintf(stderr, "usage: loop_bench DECO TIMED_JS WORK_DIR [REPS], or loop_bench --torus OBJ\n");
    return 2;
  }
  std::string deco = argv[1], timed = argv[2], work = argv[3];
  int reps = argc > 4 ? std::max(1, std::atoi(argv[4])) : 3;
  const int steps = kSteps;

  std::string meshFile = work + "/torus.obj";
  writeObj(input, meshFile);
  std::printf("input: torus, %zu vertices, %zu triangles; %d steps to %zu triangles; median of %d runs\n",
              input.points.size(), input.faces.size(), steps, input.faces.size() << (2 * steps), reps);

  // Native and scriptal runs take turns, so that a change of the machine's load affects both.
  std::vector<StepTimes> halfEdge, vv;  // the native sides' runs: the half-edge reference, the vv-system
  std::vector<std::vector<double>> produce(steps), render(steps);
  std::vector<std::vector<double>> cpuUpTo(steps + 1);  // deco process CPU, run with `steps` = k
  std::vector<double> wall;
  std::string output = work + "/torus-subdivided.obj";
  for (int r = 0; r < reps; ++r) {
    StepTimes half, vvTimes;
    bool ran = timeInChild([&] { return input; }, [](loopref::Mesh& m) { m = loopref::subdivide(m); }, half) &&
               // MeshLoader's part, the system's set-up, is not timed, as in the scriptal's passes.
               timeInChild([&] { return vvloop::LoopSystem(input); }, [](vvloop::LoopSystem& v) { v.step(); }, vvTimes);
    if (!ran) {
      std::fprintf(stderr, "a native run's child process failed\n");
      return 2;
    }
    halfEdge.push_back(half);
    vv.push_back(vvTimes);
    for (int k = 0; k < steps; ++k) {
      DecoRun partial = runDeco(deco, timed, meshFile, k, work + "/partial.obj");
      if (!partial.ok) return 2;
      cpuUpTo[k].push_back(partial.cpu);
    }
    DecoRun run = runDeco(deco, timed, meshFile, steps, output);
    if (!run.ok || static_cast<int>(run.produce.size()) < steps) return 2;
    for (int s = 0; s < steps; ++s) {
      produce[s].push_back(run.produce.at(s + 1));
      render[s].push_back(run.render.at(s + 1));
    }
    cpuUpTo[steps].push_back(run.cpu);
    wall.push_back(run.wall);
  }
  loopref::Mesh scriptal = loopref::readObjTriangles(output).mesh;
  size_t faces = scriptal.faces.size();
  if (faces != input.faces.size() << (2 * steps)) {
    std::fprintf(stderr, "the scriptal's OBJ has %zu faces, expected %zu\n", faces, input.faces.size() << (2 * steps));
    return 2;
  }
  std::optional<loopref::Mesh> vvTorus = vvMatchingHalfEdges(input, steps, "the torus");
  if (!vvTorus || !vvMatchingHalfEdges(openCreasedBand(12, 8), 3, "an open band with a crease")) return 2;
  if (std::string why = loopref::meshDifference(*vvTorus, scriptal, 1e-12); !why.empty()) {
    std::fprintf(stderr, "the native vv-system's mesh is not the scriptal's: %s\n", why.c_str());
    return 2;
  }

  size_t trianglesBefore = input.faces.size();
  for (int s = 0; s < steps; ++s) {
    double n = medianOf(halfEdge, &StepTimes::wall, s), p = median(produce[s]);
    double nc = medianOf(halfEdge, &StepTimes::cpu, s), pc = median(cpuUpTo[s + 1]) - median(cpuUpTo[s]);
    std::printf("step %d (%zu -> %zu triangles):\n", s + 1, trianglesBefore, trianglesBefore * 4);
    std::printf("  wall: scriptal produce pass %.0f ms (its render pass %.0f ms), native %.1f ms: ratio %.1fx %s\n", p,
                median(render[s]), n, p / n, p / n <= 5 ? "(goal <= 5x: ok)" : "(goal <= 5x: MISS)");
    std::printf("  cpu:  scriptal step (produce + render + the larger export, all threads) %.0f ms, native %.1f ms: "
                "ratio %.1fx\n", pc, nc, pc / nc);
    double v = medianOf(vv, &StepTimes::wall, s), vc = medianOf(vv, &StepTimes::cpu, s);
    std::printf("  native vv-system (vv_loop.h): wall %.1f ms, cpu %.1f ms; vv / half-edge %.2fx wall, %.2fx cpu; "
                "scriptal / vv %.1fx wall (produce pass), %.1fx cpu\n", v, vc, v / n, vc / nc, p / v, pc / vc);
    std::printf("  native runs one by one, cpu ms (minor page faults): half-edge");
    for (const StepTimes& r : halfEdge) std::printf(" %.1f (%.0f)", r.cpu[s], r.faults[s]);
    std::printf(", vv");
    for (const StepTimes& r : vv) std::printf(" %.1f (%.0f)", r.cpu[s], r.faults[s]);
    std::printf("\n");
    trianglesBefore *= 4;
  }
  std::printf("deco run, whole process (load, %d steps, OBJ export of %zu faces): %.2f s\n", steps, faces,
              median(wall));
  return 0;
}
