#include "core/resident_memory.h"

#include <unistd.h>

#include <fstream>
#include <string>

namespace deco {

std::optional<size_t> residentMemoryBytes(int pid) {
  std::ifstream statm("/proc/" + std::to_string(pid) + "/statm");
  size_t size = 0, resident = 0;  // in pages
  if (!(statm >> size >> resident)) return std::nullopt;
  return resident * static_cast<size_t>(sysconf(_SC_PAGESIZE));
}

}  // namespace deco
