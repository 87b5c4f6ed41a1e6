// How many pages of a range of this process's memory are in RAM (mincore), for tests that pin
// memory a run does not touch, or that another thread makes resident.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

namespace deco::test {

// The resident pages among those holding [data, data + bytes).
inline size_t residentPages(const void* data, size_t bytes) {
  const auto page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
  uintptr_t start = reinterpret_cast<uintptr_t>(data) & ~(page - 1);
  uintptr_t end = reinterpret_cast<uintptr_t>(data) + bytes;
  std::vector<unsigned char> in((end - start + page - 1) / page);
  if (mincore(reinterpret_cast<void*>(start), end - start, in.data()) != 0) throw std::runtime_error("mincore failed");
  size_t n = 0;
  for (unsigned char c : in) n += c & 1;
  return n;
}

// Whether all the pages holding [data, data + bytes) become resident (another thread populates
// them), waiting for at most ten seconds.
inline bool becomeResident(const void* data, size_t bytes) {
  const auto page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  size_t all = (reinterpret_cast<uintptr_t>(data) % page + bytes + page - 1) / page;
  for (int tries = 0; tries < 10000; ++tries) {
    if (residentPages(data, bytes) == all) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace deco::test
