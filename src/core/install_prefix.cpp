#include "core/install_prefix.h"

#include <system_error>

namespace deco {

std::filesystem::path installPrefix() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe", ec);
  return ec ? std::filesystem::path("/usr/local") : exe.parent_path().parent_path();
}

}  // namespace deco
