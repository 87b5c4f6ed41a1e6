// GL functions: EGL and OpenGL ES 3 opened on first use (dlopen of libEGL.so.1 and
// libGLESv2.so.2, Debian's libegl1 and libgles2) instead of linked, so that a run drawing no
// shaded PNG never loads them, nor the libraries they pull in (start-up, issue 16). A file that
// calls them (render/gl_target.cpp) includes this header instead of the EGL and GLES headers and
// calls loadGlFunctions() first; the names below then stand for the loaded functions. A function
// used anywhere must be listed here (an unlisted one fails to link: deco does not link libEGL).
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <string>

namespace deco::gl {

#define DECO_EGL_FUNCTIONS(X) \
  X(eglBindAPI) \
  X(eglChooseConfig) \
  X(eglCreateContext) \
  X(eglDestroyContext) \
  X(eglGetError) \
  X(eglGetProcAddress) \
  X(eglInitialize) \
  X(eglMakeCurrent) \
  X(eglQueryString) \
  X(eglTerminate)
#define DECO_GLES_FUNCTIONS(X) \
  X(glActiveTexture) \
  X(glAttachShader) \
  X(glBindBuffer) \
  X(glBindFramebuffer) \
  X(glBindRenderbuffer) \
  X(glBindTexture) \
  X(glBlitFramebuffer) \
  X(glCheckFramebufferStatus) \
  X(glClear) \
  X(glClearColor) \
  X(glClearDepthf) \
  X(glCompileShader) \
  X(glCreateProgram) \
  X(glCreateShader) \
  X(glDepthFunc) \
  X(glDrawArrays) \
  X(glEnable) \
  X(glEnableVertexAttribArray) \
  X(glFinish) \
  X(glFramebufferRenderbuffer) \
  X(glGenFramebuffers) \
  X(glGenRenderbuffers) \
  X(glGenTextures) \
  X(glGetError) \
  X(glGetIntegerv) \
  X(glGetProgramiv) \
  X(glGetShaderInfoLog) \
  X(glGetShaderiv) \
  X(glGetUniformLocation) \
  X(glLinkProgram) \
  X(glPixelStorei) \
  X(glReadPixels) \
  X(glRenderbufferStorageMultisample) \
  X(glShaderSource) \
  X(glTexImage2D) \
  X(glTexParameteri) \
  X(glUniform1i) \
  X(glUniform3f) \
  X(glUniform3fv) \
  X(glUniform4fv) \
  X(glUniformMatrix4fv) \
  X(glUseProgram) \
  X(glVertexAttribIPointer) \
  X(glVertexAttribPointer) \
  X(glViewport)

struct Functions {
#define DECO_GL_POINTER(name) decltype(&::name) name = nullptr;
  DECO_EGL_FUNCTIONS(DECO_GL_POINTER)
  DECO_GLES_FUNCTIONS(DECO_GL_POINTER)
#undef DECO_GL_POINTER
};
extern Functions functions;

}  // namespace deco::gl

namespace deco {
// Opens the libraries and looks up every function, once; the later calls answer as the first.
// False with the reason in `error` (a library or a function missing).
bool loadGlFunctions(std::string& error);
}  // namespace deco

#ifndef DECO_GL_FUNCTIONS_DEFINITION
#define eglBindAPI ::deco::gl::functions.eglBindAPI
#define eglChooseConfig ::deco::gl::functions.eglChooseConfig
#define eglCreateContext ::deco::gl::functions.eglCreateContext
#define eglDestroyContext ::deco::gl::functions.eglDestroyContext
#define eglGetError ::deco::gl::functions.eglGetError
#define eglGetProcAddress ::deco::gl::functions.eglGetProcAddress
#define eglInitialize ::deco::gl::functions.eglInitialize
#define eglMakeCurrent ::deco::gl::functions.eglMakeCurrent
#define eglQueryString ::deco::gl::functions.eglQueryString
#define eglTerminate ::deco::gl::functions.eglTerminate
#define glActiveTexture ::deco::gl::functions.glActiveTexture
#define glAttachShader ::deco::gl::functions.glAttachShader
#define glBindBuffer ::deco::gl::functions.glBindBuffer
#define glBindFramebuffer ::deco::gl::functions.glBindFramebuffer
#define glBindRenderbuffer ::deco::gl::functions.glBindRenderbuffer
#define glBindTexture ::deco::gl::functions.glBindTexture
#define glBlitFramebuffer ::deco::gl::functions.glBlitFramebuffer
#define glCheckFramebufferStatus ::deco::gl::functions.glCheckFramebufferStatus
#define glClear ::deco::gl::functions.glClear
#define glClearColor ::deco::gl::functions.glClearColor
#define glClearDepthf ::deco::gl::functions.glClearDepthf
#define glCompileShader ::deco::gl::functions.glCompileShader
#define glCreateProgram ::deco::gl::functions.glCreateProgram
#define glCreateShader ::deco::gl::functions.glCreateShader
#define glDepthFunc ::deco::gl::functions.glDepthFunc
#define glDrawArrays ::deco::gl::functions.glDrawArrays
#define glEnable ::deco::gl::functions.glEnable
#define glEnableVertexAttribArray ::deco::gl::functions.glEnableVertexAttribArray
#define glFinish ::deco::gl::functions.glFinish
#define glFramebufferRenderbuffer ::deco::gl::functions.glFramebufferRenderbuffer
#define glGenFramebuffers ::deco::gl::functions.glGenFramebuffers
#define glGenRenderbuffers ::deco::gl::functions.glGenRenderbuffers
#define glGenTextures ::deco::gl::functions.glGenTextures
#define glGetError ::deco::gl::functions.glGetError
#define glGetIntegerv ::deco::gl::functions.glGetIntegerv
#define glGetProgramiv ::deco::gl::functions.glGetProgramiv
#define glGetShaderInfoLog ::deco::gl::functions.glGetShaderInfoLog
#define glGetShaderiv ::deco::gl::functions.glGetShaderiv
#define glGetUniformLocation ::deco::gl::functions.glGetUniformLocation
#define glLinkProgram ::deco::gl::functions.glLinkProgram
#define glPixelStorei ::deco::gl::functions.glPixelStorei
#define glReadPixels ::deco::gl::functions.glReadPixels
#define glRenderbufferStorageMultisample ::deco::gl::functions.glRenderbufferStorageMultisample
#define glShaderSource ::deco::gl::functions.glShaderSource
#define glTexImage2D ::deco::gl::functions.glTexImage2D
#define glTexParameteri ::deco::gl::functions.glTexParameteri
#define glUniform1i ::deco::gl::functions.glUniform1i
#define glUniform3f ::deco::gl::functions.glUniform3f
#define glUniform3fv ::deco::gl::functions.glUniform3fv
#define glUniform4fv ::deco::gl::functions.glUniform4fv
#define glUniformMatrix4fv ::deco::gl::functions.glUniformMatrix4fv
#define glUseProgram ::deco::gl::functions.glUseProgram
#define glVertexAttribIPointer ::deco::gl::functions.glVertexAttribIPointer
#define glVertexAttribPointer ::deco::gl::functions.glVertexAttribPointer
#define glViewport ::deco::gl::functions.glViewport
#endif
