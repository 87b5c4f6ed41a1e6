#include "core/resident_memory.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace deco {

std::optional<size_t> residentMemoryBytes(int pid) {
  std::string path = pid == 0 ? "/proc/self/statm" : "/proc/" + std::to_string(pid) + "/statm";
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return std::nullopt;
  unsigned long long size = 0, resident = 0;
  int read = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  long page = sysconf(_SC_PAGESIZE);
  if (read != 2 || page <= 0) return std::nullopt;
  return static_cast<size_t>(resident) * static_cast<size_t>(page);
}

}  // namespace deco
