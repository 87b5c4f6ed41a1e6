#include "render/shared_library.h"

namespace deco {

void* openSharedLibrary(const char* name, std::string& error) {
  void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
  if (!handle) error = std::string("cannot load ") + name + ": " + dlerror();
  return handle;
}

}  // namespace deco
