#include "render/gl_target.h"

#include <cstring>
#include <exception>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "image/image.h"
#include "render/gl_functions.h"
#include "render/shading.h"

namespace deco {
namespace {

constexpr int kMaterialsPerRow = 256, kTexelsPerMaterial = 8;

const char* kVertexShader = R"(#version 300 es
uniform mat4 clip;
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in uint material;
out vec3 scenePosition;
out vec3 sceneNormal;
flat out uint materialIndex;
void main() {
  scenePosition = position;
  sceneNormal = normal;
  materialIndex = material;
  gl_Position = clip * vec4(position, 1.0);
}
)";

// render/shading.h's equation, per pixel (kLightingGlsl): the head, the lights' constants
// (fragmentShader), the equation, then kFragmentShaderMain.
const char* kFragmentShaderHead = R"(#version 300 es
precision highp float;
precision highp int;
uniform highp sampler2D materials;
uniform vec3 eye;
uniform bool unlit;
in vec3 scenePosition;
in vec3 sceneNormal;
flat in uint materialIndex;
out vec4 color;
)";
const char* kFragmentShaderMain = R"(
vec4 fetch(int k) {
  int i = int(materialIndex);
  return texelFetch(materials, ivec2((i % 256) * 8 + k, i / 256), 0);
}
void main() {
  int face = gl_FrontFacing ? 0 : 4;
  vec3 ambient = fetch(face).rgb, diffuse = fetch(face + 1).rgb, specular = fetch(face + 2).rgb;
  vec4 shininessEmission = fetch(face + 3);
  float shininess = shininessEmission.r;
  if (unlit) {
    color = vec4(diffuse, 1.0);
    return;
  }
  vec3 n = normalize(sceneNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 toEye = normalize(eye - scenePosition);
  color = vec4(lit(scenePosition, n, toEye, ambient, diffuse, specular, shininessEmission.gba, shininess), 1.0);
}
)";

// The fragment shader for `lights`: their number and which are point lights as constants
// (render/shading.h: LIGHT_COUNT, LIGHT_IS_POINT), so that the compiler unrolls the loop over them.
std::string fragmentShader(std::span<const SceneLight> lights) {
  std::string points = "false";
  for (size_t i = 0; i < lights.size(); ++i)
    if (!lights[i].light.directional()) points += " || (i) == " + std::to_string(i);
  return std::string(kFragmentShaderHead) + "#define LIGHT_COUNT " + std::to_string(lights.size()) +
         "\n#define LIGHT_IS_POINT(i) (" + points + ")\n" + kLightingGlsl + kFragmentShaderMain;
}

[[noreturn]] void unavailable(const std::string& what) {
  char code[32] = "";
  if (eglGetError) std::snprintf(code, sizeof code, " (EGL error 0x%04x)", static_cast<unsigned>(eglGetError()));
  throw GlUnavailable("shaded PNG output needs OpenGL ES 3 through EGL on the surfaceless platform "
                      "(EGL_PLATFORM_SURFACELESS_MESA; on Debian: libegl1, libgles2, libegl-mesa0, libgl1-mesa-dri): " +
                      what + code + "; write .svg or .pdf for the projected drawing instead");
}

// The surfaceless EGL display is one for the process (eglGetPlatformDisplay gives the same one
// each time) and eglTerminate ends every context on it: the last GlContext to go terminates it.
std::mutex displayUsers;
int displayUserCount = 0;

// An EGL display and an OpenGL ES 3 context made current without a surface.
class GlContext {
 public:
  GlContext() {
    if (std::string why; !loadGlFunctions(why)) unavailable(why);
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client || !std::strstr(client, "EGL_MESA_platform_surfaceless"))
      unavailable("libEGL offers no surfaceless platform (EGL_MESA_platform_surfaceless)");
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) unavailable("libEGL has no eglGetPlatformDisplayEXT");
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) unavailable("no EGL display on the surfaceless platform");
    {
      std::lock_guard<std::mutex> lock(displayUsers);
      if (!eglInitialize(display_, nullptr, nullptr)) {
        display_ = EGL_NO_DISPLAY;
        unavailable("the surfaceless EGL display does not initialize");
      }
      ++displayUserCount;
    }
    if (!eglBindAPI(EGL_OPENGL_ES_API)) unavailable("EGL offers no OpenGL ES");
    const EGLint attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};  // no surface
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display_, attributes, &config, 1, &count) || count < 1)
      unavailable("EGL has no OpenGL ES 3 configuration");
    const EGLint version[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, version);
    if (context_ == EGL_NO_CONTEXT) unavailable("no OpenGL ES 3 context");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      unavailable("the OpenGL ES 3 context cannot be made current without a surface");
  }
  // Made current on this thread (after release() on the thread that made it).
  void makeCurrent() {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      unavailable("the OpenGL ES 3 context cannot be made current on the drawing thread");
  }
  void release() { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }
  ~GlContext() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    std::lock_guard<std::mutex> lock(displayUsers);
    if (--displayUserCount == 0) eglTerminate(display_);
  }
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

void checkGl(const char* what) {
  if (GLenum error = glGetError(); error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", error);
    throw std::runtime_error(std::string("OpenGL ES failed ") + what + " (error " + code + ")");
  }
}

GLuint compile(GLenum kind, const char* source) {
  GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("OpenGL ES shader does not compile: ") + log);
  }
  return shader;
}

GLuint program(std::span<const SceneLight> lights) {
  GLuint p = glCreateProgram();
  glAttachShader(p, compile(GL_VERTEX_SHADER, kVertexShader));
  glAttachShader(p, compile(GL_FRAGMENT_SHADER, fragmentShader(lights).c_str()));
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("OpenGL ES shaders do not link");
  return p;
}

ShadedVertex segmentEnd(Vector3 p, uint32_t material) {
  return {{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)}, {0, 0, 0}, material};
}

// The vertex attributes read from `vertices` (a client-side array of the default vertex array object).
void pointAt(const ShadedVertex* vertices) {
  const char* base = reinterpret_cast<const char*>(vertices);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ShadedVertex), base + offsetof(ShadedVertex, position));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(ShadedVertex), base + offsetof(ShadedVertex, normal));
  glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, sizeof(ShadedVertex), base + offsetof(ShadedVertex, material));
}

// The materials as a float texture: kTexelsPerMaterial texels each (front ambient, diffuse,
// specular, shininess and emission; then the back's), kMaterialsPerRow a row. Segments' colours follow the
// scene's materials, as unlit diffuse colours.
GLuint materialTexture(const Scene3D& scene) {
  size_t count = scene.materials.size() + scene.segments.size();
  size_t rows = std::max<size_t>(1, (count + kMaterialsPerRow - 1) / kMaterialsPerRow);
  GLint maxSide = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSide);
  if (rows > static_cast<size_t>(maxSide))
    throw std::invalid_argument("a shaded PNG can draw at most " + std::to_string(size_t(maxSide) * kMaterialsPerRow) +
                                " different materials and segment colours, not " + std::to_string(count));
  std::vector<float> texels(rows * kMaterialsPerRow * kTexelsPerMaterial * 4, 0.0f);
  auto set = [&](size_t index, int k, Color c, double w) {
    float* t = &texels[(index * kTexelsPerMaterial + k) * 4];
    t[0] = static_cast<float>(c.r), t[1] = static_cast<float>(c.g), t[2] = static_cast<float>(c.b);
    t[3] = static_cast<float>(w);
  };
  auto setMaterial = [&](size_t index, int face, const Material& m) {
    set(index, face, m.ambient, 1);
    set(index, face + 1, m.diffuse, 1);
    set(index, face + 2, m.specular, 1);
    set(index, face + 3, {m.shininess, m.emission.r, m.emission.g, 1}, m.emission.b);
  };
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    setMaterial(i, 0, scene.materials[i].front);
    setMaterial(i, 4, scene.materials[i].back);
  }
  for (size_t i = 0; i < scene.segments.size(); ++i) {
    Material m;
    m.diffuse = scene.segments[i].color;
    setMaterial(scene.materials.size() + i, 0, m);
    setMaterial(scene.materials.size() + i, 4, m);
  }
  GLuint texture;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kMaterialsPerRow * kTexelsPerMaterial, static_cast<GLsizei>(rows), 0,
               GL_RGBA, GL_FLOAT, texels.data());
  checkGl("storing the materials");
  return texture;
}

void setLights(GLuint p, std::span<const SceneLight> lights, const Camera& camera) {
  int n = static_cast<int>(lights.size());
  std::vector<float> position, ambient, diffuse, specular, attenuation;
  auto put3 = [](std::vector<float>& out, double x, double y, double z) {
    for (double v : {x, y, z}) out.push_back(static_cast<float>(v));
  };
  for (const SceneLight& sl : lights) {
    const Light& l = sl.light;
    put3(position, sl.where.x, sl.where.y, sl.where.z);
    position.push_back(l.directional() ? 0.0f : 1.0f);
    put3(ambient, l.ambient.r, l.ambient.g, l.ambient.b);
    put3(diffuse, l.diffuse.r, l.diffuse.g, l.diffuse.b);
    put3(specular, l.specular.r, l.specular.g, l.specular.b);
    put3(attenuation, l.attenuation.x, l.attenuation.y, l.attenuation.z);
  }
  glUniform1i(glGetUniformLocation(p, "lightCount"), n);
  if (n > 0) {
    glUniform4fv(glGetUniformLocation(p, "lightPosition"), n, position.data());
    glUniform3fv(glGetUniformLocation(p, "lightAmbient"), n, ambient.data());
    glUniform3fv(glGetUniformLocation(p, "lightDiffuse"), n, diffuse.data());
    glUniform3fv(glGetUniformLocation(p, "lightSpecular"), n, specular.data());
    glUniform3fv(glGetUniformLocation(p, "lightAttenuation"), n, attenuation.data());
  }
  Vector3 eye = camera.eye();
  glUniform3f(glGetUniformLocation(p, "eye"), static_cast<float>(eye.x), static_cast<float>(eye.y), static_cast<float>(eye.z));
  glUniform3f(glGetUniformLocation(p, "sceneAmbient"), static_cast<float>(kSceneAmbient.r),
              static_cast<float>(kSceneAmbient.g), static_cast<float>(kSceneAmbient.b));
}

GLuint renderbuffer(GLsizei samples, GLenum format, int width, int height) {
  GLuint rb;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  return rb;
}

// The multisampled framebuffer drawn into and the one it resolves into, width × height.
struct Framebuffers {
  int width = 0, height = 0;
  GLuint drawn = 0, resolved = 0;
};

// The driver's limits checked (std::invalid_argument), the framebuffers made.
Framebuffers framebuffers(int width, int height) {
  GLint maxSide = 0, maxSamples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSide);
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (width > maxSide || height > maxSide)
    throw std::invalid_argument("a shaded PNG is limited to " + std::to_string(maxSide) + " px per side by the OpenGL driver, not " +
                                std::to_string(width) + " × " + std::to_string(height));
  GLsizei samples = std::min(kGlSamples, static_cast<int>(maxSamples));
  Framebuffers f{width, height};
  GLuint names[2];
  glGenFramebuffers(2, names);
  f.drawn = names[0], f.resolved = names[1];
  glBindFramebuffer(GL_FRAMEBUFFER, f.drawn);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer(samples, GL_RGBA8, width, height));
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            renderbuffer(samples, GL_DEPTH_COMPONENT24, width, height));
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL ES has no multisampled framebuffer of " + std::to_string(width) + " × " +
                             std::to_string(height));
  glBindFramebuffer(GL_FRAMEBUFFER, f.resolved);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer(0, GL_RGBA8, width, height));
  glBindFramebuffer(GL_FRAMEBUFFER, f.drawn);
  checkGl("making the framebuffers");
  return f;
}

}  // namespace

struct GlStart::Started {
  std::thread thread;
  std::exception_ptr error;  // what the thread failed with
  std::unique_ptr<GlContext> context;
  std::optional<Framebuffers> framebuffers;  // made when the size was given, and fits
};

GlStart::GlStart(const OutputOptions& options) : started_(std::make_unique<Started>()) {
  int width = options.width, height = options.height;
  bool sized = width > 0 && height > 0;
  started_->thread = std::thread([s = started_.get(), width, height, sized] {
    try {
      auto context = std::make_unique<GlContext>();
      if (sized) {
        try {
          Image::checkSize(width, height, "a shaded PNG");
          s->framebuffers = framebuffers(width, height);
          glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);  // their memory touched here, not when drawing
          glFinish();
        } catch (const std::exception&) {  // too big: the drawing says so
          s->framebuffers.reset();
          while (glGetError() != GL_NO_ERROR) {
          }
        }
      }
      context->release();
      s->context = std::move(context);
    } catch (...) {
      s->error = std::current_exception();
    }
  });
}

GlStart::~GlStart() {
  if (started_->thread.joinable()) started_->thread.join();
}

GlStart::Started& GlStart::take() {
  if (started_->thread.joinable()) started_->thread.join();
  if (started_->error) std::rethrow_exception(started_->error);
  if (!started_->context) throw std::logic_error("GlStart taken twice");
  started_->context->makeCurrent();
  return *started_;
}

namespace {

// The picture drawn: camera.width() × camera.height() premultiplied 8-bit RGBA pixels, the rows
// from the bottom up (OpenGL's).
std::vector<unsigned char> drawnPixels(const Scene3D& scene, const Camera& camera, const OutputOptions& options,
                                       GlStart& start) {
  if (!scene.triangles.empty()) throw std::logic_error("a shaded PNG draws a Scene3D collected for Scene3DUse::Shaded");
  int width = camera.width(), height = camera.height();
  Image::checkSize(width, height, "a shaded PNG");
  GlStart::Started& started = start.take();
  std::unique_ptr<GlContext> context = std::move(started.context);  // released at the end
  if (!started.framebuffers || started.framebuffers->width != width || started.framebuffers->height != height)
    started.framebuffers = framebuffers(width, height);
  const Framebuffers& drawn = *started.framebuffers;
  glBindFramebuffer(GL_FRAMEBUFFER, drawn.drawn);

  glViewport(0, 0, width, height);
  Color bg = options.background.value_or(Color{0, 0, 0, 0});
  glClearColor(static_cast<float>(bg.r * bg.a), static_cast<float>(bg.g * bg.a), static_cast<float>(bg.b * bg.a),
               static_cast<float>(bg.a));
  glClearDepthf(1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);

  std::vector<SceneLight> lights = lightsSeen(scene, camera);
  if (lights.size() > kMaxLights) lights.resize(kMaxLights);
  GLuint p = program(lights);
  glUseProgram(p);
  std::array<float, 16> clip = camera.clipMatrix();
  glUniformMatrix4fv(glGetUniformLocation(p, "clip"), 1, GL_FALSE, clip.data());
  setLights(p, lights, camera);
  glActiveTexture(GL_TEXTURE0);
  materialTexture(scene);
  glUniform1i(glGetUniformLocation(p, "materials"), 0);

  // The triangles drawn from the scene's vertices, then the segments, unlit.
  std::vector<ShadedVertex> segments;
  segments.reserve(scene.segments.size() * 2);
  for (size_t i = 0; i < scene.segments.size(); ++i) {
    auto material = static_cast<uint32_t>(scene.materials.size() + i);
    segments.push_back(segmentEnd(scene.segments[i].a, material));
    segments.push_back(segmentEnd(scene.segments[i].b, material));
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  for (GLuint attribute : {0, 1, 2}) glEnableVertexAttribArray(attribute);
  GLint unlit = glGetUniformLocation(p, "unlit");
  glUniform1i(unlit, 0);
  pointAt(scene.vertices.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.vertices.size()));
  glUniform1i(unlit, 1);
  pointAt(segments.data());
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(segments.size()));
  checkGl("drawing");

  glBindFramebuffer(GL_READ_FRAMEBUFFER, drawn.drawn);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawn.resolved);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, drawn.resolved);
  std::vector<unsigned char> bytes(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  checkGl("reading the picture back");
  return bytes;
}

}  // namespace

Image renderShadedImage(const Scene3D& scene, const Camera& camera, const OutputOptions& options, GlStart& start) {
  std::vector<unsigned char> bytes = drawnPixels(scene, camera, options, start);
  int width = camera.width(), height = camera.height();
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = &bytes[static_cast<size_t>(height - 1 - y) * width * 4];  // OpenGL's rows go up
    for (int x = 0; x < width; ++x)
      image.at(x, y) = {row[4 * x] / 255.0f, row[4 * x + 1] / 255.0f, row[4 * x + 2] / 255.0f, row[4 * x + 3] / 255.0f};
  }
  return image;
}

// Encoded straight from the pixels read back, without the float Image in between (the same bytes).
std::string renderShadedPng(const Scene3D& scene, const Camera& camera, const OutputOptions& options, GlStart& start) {
  std::vector<unsigned char> bytes = drawnPixels(scene, camera, options, start);
  return encodeBottomUpPremultipliedPng(bytes.data(), camera.width(), camera.height());
}

}  // namespace deco
