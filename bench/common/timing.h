// Wall and CPU time of a piece of a benchmark (bench/gencylinder, bench/gltf): on a loaded
// machine the wall time grows with the other processes, the CPU time of the thread much less, so
// both are reported. Medians over repetitions.
#pragma once

#include <time.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace deco::bench {

struct Timing {
  double wall = 0, cpu = 0;  // seconds; cpu: of the calling thread
};

inline double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Times one call of `f`.
template <class F>
Timing timeOnce(F&& f) {
  auto start = std::chrono::steady_clock::now();
  double cpu = threadCpuSeconds();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), threadCpuSeconds() - cpu};
}

// The medians of the wall and of the CPU times, each on its own.
inline Timing median(std::vector<Timing> times) {
  auto at = [&](double Timing::*field) {
    std::vector<double> v;
    for (const Timing& t : times) v.push_back(t.*field);
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  return {at(&Timing::wall), at(&Timing::cpu)};
}

}  // namespace deco::bench
