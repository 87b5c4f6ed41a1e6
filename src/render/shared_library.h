// A system library opened on first use (dlopen) instead of linked, so that a run that does not
// need it never loads it nor the libraries it pulls in (start-up, issue 16): the function tables
// of render/gl_functions.h (EGL, OpenGL ES) and render/cairo_functions.h (Cairo) are filled
// through these two calls.
#pragma once

#include <dlfcn.h>

#include <string>

namespace deco {

// dlopen(name, RTLD_NOW | RTLD_LOCAL); null, with "cannot load NAME: reason" in `error`.
void* openSharedLibrary(const char* name, std::string& error);

// `pointer` = the function `name` of `library` (opened as `libraryName`); false when it has
// none, and then "LIBRARY has no NAME" in `error` unless an earlier failure is there already.
template <class Pointer>
bool findFunction(void* library, const char* libraryName, const char* name, Pointer& pointer, std::string& error) {
  pointer = reinterpret_cast<Pointer>(dlsym(library, name));
  if (!pointer && error.empty()) error = std::string(libraryName) + " has no " + name;
  return pointer != nullptr;
}

}  // namespace deco
