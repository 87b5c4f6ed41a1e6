// How many pages of a range of this process's memory are in RAM (mincore), for tests that pin
// memory a run does not touch.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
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

}  // namespace deco::test
