#define DECO_GL_FUNCTIONS_DEFINITION
#include "render/gl_functions.h"

#include <mutex>

#include "render/shared_library.h"

namespace deco {

gl::Functions gl::functions;

bool loadGlFunctions(std::string& error) {
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] {
    void* egl = openSharedLibrary("libEGL.so.1", failure);
    void* gles = egl ? openSharedLibrary("libGLESv2.so.2", failure) : nullptr;
    if (!gles) return;
#define DECO_GL_FIND_EGL(name) findFunction(egl, "libEGL.so.1", #name, gl::functions.name, failure);
#define DECO_GL_FIND_GLES(name) findFunction(gles, "libGLESv2.so.2", #name, gl::functions.name, failure);
    DECO_EGL_FUNCTIONS(DECO_GL_FIND_EGL)
    DECO_GLES_FUNCTIONS(DECO_GL_FIND_GLES)
#undef DECO_GL_FIND_EGL
#undef DECO_GL_FIND_GLES
  });
  error = failure;
  return failure.empty();
}

}  // namespace deco
