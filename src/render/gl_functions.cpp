#define DECO_GL_FUNCTIONS_DEFINITION
#include "render/gl_functions.h"

#include <dlfcn.h>

#include <mutex>

namespace deco {

gl::Functions gl::functions;

namespace {

void* open(const char* library, std::string& error) {
  void* handle = dlopen(library, RTLD_NOW | RTLD_LOCAL);
  if (!handle) error = std::string("cannot load ") + library + ": " + dlerror();
  return handle;
}

template <class Pointer>
bool find(void* library, const char* libraryName, const char* name, Pointer& pointer, std::string& error) {
  pointer = reinterpret_cast<Pointer>(dlsym(library, name));
  if (!pointer && error.empty()) error = std::string(libraryName) + " has no " + name;
  return pointer != nullptr;
}

}  // namespace

bool loadGlFunctions(std::string& error) {
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] {
    void* egl = open("libEGL.so.1", failure);
    void* gles = egl ? open("libGLESv2.so.2", failure) : nullptr;
    if (!gles) return;
#define DECO_GL_FIND_EGL(name) find(egl, "libEGL.so.1", #name, gl::functions.name, failure);
#define DECO_GL_FIND_GLES(name) find(gles, "libGLESv2.so.2", #name, gl::functions.name, failure);
    DECO_EGL_FUNCTIONS(DECO_GL_FIND_EGL)
    DECO_GLES_FUNCTIONS(DECO_GL_FIND_GLES)
#undef DECO_GL_FIND_EGL
#undef DECO_GL_FIND_GLES
  });
  error = failure;
  return failure.empty();
}

}  // namespace deco
