#include "render/export.h"

#include <cctype>
#include <memory>
#include <stdexcept>

#include "core/atomic_file.h"
#include "render/cairo_target.h"
#include "render/gl_target.h"
#include "render/gltf_target.h"
#include "render/projected_target.h"
#include "render/scene3d.h"
#include "render/svg_target.h"

namespace deco {
namespace {

struct FormatInfo {
  ExportFormat format;
  std::string_view extension, mime;
  ExportKind kind;  // exported from a Scene, from an Image, from a Scene per frame
  bool alsoImage = false;  // a Scene format that an Image exports as too
};

constexpr FormatInfo kFormats[] = {
    {ExportFormat::Svg, "svg", "image/svg+xml", ExportKind::Scene},
    {ExportFormat::Png, "png", "image/png", ExportKind::Scene, true},
    {ExportFormat::Pdf, "pdf", "application/pdf", ExportKind::Scene},
    {ExportFormat::Obj, "obj", "text/plain; charset=utf-8", ExportKind::Scene},
    {ExportFormat::Gltf, "gltf", "model/gltf+json", ExportKind::Scene},
    {ExportFormat::Glb, "glb", "model/gltf-binary", ExportKind::Scene},
    {ExportFormat::Tga, "tga", "image/x-tga", ExportKind::Image},
    {ExportFormat::Webm, "webm", "video/webm", ExportKind::Animation},
    {ExportFormat::Mp4, "mp4", "video/mp4", ExportKind::Animation},
    {ExportFormat::Gif, "gif", "image/gif", ExportKind::Animation},
};

bool of(const FormatInfo& f, ExportKind kind) { return f.kind == kind || (kind == ExportKind::Image && f.alsoImage); }

const FormatInfo& info(ExportFormat format) {
  for (const FormatInfo& f : kFormats)
    if (f.format == format) return f;
  throw std::logic_error("unknown export format");
}

// The extension without its point, in lower case.
std::string extensionOfPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

std::optional<ExportFormat> exportFormatNamed(std::string_view name, ExportKind kind) {
  for (const FormatInfo& f : kFormats)
    if (f.extension == name && of(f, kind)) return f.format;
  return std::nullopt;
}

ExportFormat exportFormatOf(const std::filesystem::path& path, ExportKind kind) {
  if (std::optional<ExportFormat> f = exportFormatNamed(extensionOfPath(path), kind)) return *f;
  std::string list;
  std::vector<std::string_view> names;
  for (const FormatInfo& f : kFormats)
    if (of(f, kind)) names.push_back(f.extension);
  for (size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "." : i + 1 == names.size() ? " or ." : ", .") + std::string(names[i]);
  throw std::invalid_argument(path.string() + ": unknown output format (use " + list + ")");
}

bool isAnimationPath(const std::filesystem::path& path) {
  return exportFormatNamed(extensionOfPath(path), ExportKind::Animation).has_value();
}

std::string_view extensionOf(ExportFormat format) { return info(format).extension; }
std::string_view mimeTypeOf(ExportFormat format) { return info(format).mime; }

std::optional<std::string_view> exportMimeTypeOf(const std::filesystem::path& path) {
  std::string ext = extensionOfPath(path);
  for (const FormatInfo& f : kFormats)
    if (f.extension == ext) return f.mime;
  return std::nullopt;
}

namespace {

// What a 3D scene (render/scene3d.h) shows, and the camera seeing it; nullopt for a 2D scene
// (or --view plan), which the 2D targets draw. A shaded picture's OpenGL start (GlStart) begins
// on its thread before the scene is collected, once the scene may be 3D.
struct Solid {
  Scene3D scene;
  Camera camera;
  std::unique_ptr<GlStart> gl;  // for Scene3DUse::Shaded
};
std::optional<Solid> solidOf(const Scene& scene, const OutputOptions& options, Scene3DUse use) {
  if (options.view.plan || !mayBe3D(scene)) return std::nullopt;
  std::unique_ptr<GlStart> gl = use == Scene3DUse::Shaded ? std::make_unique<GlStart>(options) : nullptr;
  Scene3D solid = collectScene3D(DisplayList(scene), {.handles = options.handles}, use);
  if (!solid.is3D) return std::nullopt;
  Camera camera = cameraOf(solid, scene, options);
  return Solid{std::move(solid), camera, std::move(gl)};
}

// A 3D scene as an image: shaded PNG, projected SVG and PDF, through the camera; nullopt for a
// 2D scene, which the 2D targets draw.
std::optional<std::string> render3D(const Scene& scene, ExportFormat format, const OutputOptions& options) {
  if (format != ExportFormat::Svg && format != ExportFormat::Png && format != ExportFormat::Pdf) return std::nullopt;
  bool shaded = format == ExportFormat::Png;
  std::optional<Solid> shown = solidOf(scene, options, shaded ? Scene3DUse::Shaded : Scene3DUse::Projected);
  if (!shown) return std::nullopt;
  const auto& [solid, camera, gl] = *shown;
  if (shaded) return renderShadedPng(solid, camera, options, *gl);
  checkCairoSize(camera.width(), camera.height());
  return format == ExportFormat::Svg ? renderProjectedSvg(solid, camera, options) : renderProjectedPdf(solid, camera, options);
}

}  // namespace

std::string renderScene(const Scene& scene, ExportFormat format, const ExportOptions& options) {
  if (std::optional<std::string> drawn = render3D(scene, format, options.output)) return std::move(*drawn);
  switch (format) {
    case ExportFormat::Svg: return renderSvg(scene, options.output);
    case ExportFormat::Png: return renderPng(scene, options.output);
    case ExportFormat::Pdf: return renderPdf(scene, options.output);
    case ExportFormat::Obj: return renderObj(scene, {.normals = options.normals, .handles = options.output.handles, .materialLibrary = {}});
    case ExportFormat::Gltf:
    case ExportFormat::Glb:
      return renderGltf(scene, {.binary = format == ExportFormat::Glb, .handles = options.output.handles});
    case ExportFormat::Tga: break;
    case ExportFormat::Webm:
    case ExportFormat::Mp4:
    case ExportFormat::Gif:
      throw std::invalid_argument("." + std::string(extensionOf(format)) + " is an animation of many scenes (host/animation.h)");
  }
  throw std::invalid_argument("a scene cannot be exported as ." + std::string(extensionOf(format)));
}

Image renderSceneImage(const Scene& scene, const OutputOptions& options) {
  if (std::optional<Solid> shown = solidOf(scene, options, Scene3DUse::Shaded))
    return renderShadedImage(shown->scene, shown->camera, options, *shown->gl);
  return renderImage(scene, options);
}

void writeScene(const Scene& scene, const std::filesystem::path& path, const ExportOptions& options) {
  ExportFormat format = exportFormatOf(path);
  if (format == ExportFormat::Obj) {
    std::filesystem::path mtl = std::filesystem::path(path).replace_extension(".mtl");
    ObjFiles files = renderObjFiles(scene, {.normals = options.normals, .handles = options.output.handles,
                                            .materialLibrary = mtl.filename().string()});
    if (files.mtl.empty()) return writeFileAtomically(path, files.obj);
    AtomicFile mtlFile(mtl), objFile(path);  // both written before either is renamed into place
    mtlFile.write(files.mtl);
    objFile.write(files.obj);
    mtlFile.commit();
    objFile.commit();
    return;
  }
  if (format == ExportFormat::Svg) {
    if (std::optional<std::string> drawn = render3D(scene, format, options.output)) return writeFileAtomically(path, *drawn);
    // A 2D scene's SVG goes to the file piece by piece as it is made (render/svg_target.h); the
    // file is opened with the first piece, so that a bad option is reported as before.
    std::optional<AtomicFile> file;
    writeSvg(scene, options.output, [&](std::string_view text) {
      if (!file) file.emplace(path);
      file->write(text);
    });
    file->commit();
    return;
  }
  writeFileAtomically(path, renderScene(scene, format, options));
}

}  // namespace deco
