#define DECO_CAIRO_FUNCTIONS_DEFINITION
#include "render/cairo_functions.h"

#include <stdexcept>
#include <string>

#include "render/shared_library.h"

namespace deco::cairo {

const Functions& functions() {
  static const Functions loaded = [] {
    constexpr const char* kLibrary = "libcairo.so.2";
    Functions f;
    std::string error;
    void* library = openSharedLibrary(kLibrary, error);
#define DECO_CAIRO_FIND(name) library && findFunction(library, kLibrary, #name, f.name, error);
    DECO_CAIRO_FUNCTIONS(DECO_CAIRO_FIND)
#undef DECO_CAIRO_FIND
    if (!error.empty()) throw std::runtime_error(error + " (Cairo draws PNG and PDF output: Debian's libcairo2)");
    return f;
  }();
  return loaded;
}

}  // namespace deco::cairo
