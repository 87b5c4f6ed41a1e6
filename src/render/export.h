// Export: the output formats, chosen in one place for every host — the format a file name asks
// for, its MIME type, and a Scene written to a file atomically (core/atomic_file.h: a failed
// write leaves no file). `deco run -o`, `deco fill -o`, the studio's export and its file server
// all ask here. Scenes export as SVG, PNG, PDF, OBJ (with its MTL) or glTF (.gltf, .glb), their
// frames as WebM, MP4 or GIF; a pattern fill's image as PNG or TGA
// (image/image.h writes those). Extensions are matched without regard to case.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "image/image.h"
#include "render/obj_target.h"
#include "render/scene.h"
#include "render/view.h"

namespace deco {

enum class ExportFormat { Svg, Png, Pdf, Obj, Gltf, Glb, Tga, Webm, Mp4, Gif };

// What is exported: a recorded Scene, an Image (a pattern fill's result), or an animation of
// Scenes (host/animation.h encodes those: WebM, MP4, GIF).
enum class ExportKind { Scene, Image, Animation };

struct ExportOptions {
  OutputOptions output;  // SVG, PNG, PDF; its `handles` counts for OBJ and glTF too
  bool normals = false;  // OBJ: vertex normals
};

// The format of `path`'s extension among those of `kind`. Throws std::invalid_argument
// "PATH: unknown output format (use .svg, .png, .pdf, .obj, .gltf or .glb)" (the formats of `kind`).
ExportFormat exportFormatOf(const std::filesystem::path& path, ExportKind kind = ExportKind::Scene);
// The format called `name` ("svg", "png", … as the extension without its point) among those of
// `kind`; nullopt if there is none.
std::optional<ExportFormat> exportFormatNamed(std::string_view name, ExportKind kind = ExportKind::Scene);
// Whether the extension of `path` names an animation format (.webm, .mp4, .gif).
bool isAnimationPath(const std::filesystem::path& path);
std::string_view extensionOf(ExportFormat format);  // "svg", "png", …
std::string_view mimeTypeOf(ExportFormat format);
// The MIME type of a file whose extension names an export format; nullopt otherwise.
std::optional<std::string_view> exportMimeTypeOf(const std::filesystem::path& path);

// The bytes of `scene` in a Scene format. Throws std::invalid_argument for a bad option (and
// for an Image format), CommandStreamError for a malformed scene.
std::string renderScene(const Scene& scene, ExportFormat format, const ExportOptions& options);
// renderScene in the format of `path`, written there atomically; also throws std::runtime_error
// naming the path when it cannot be written. An OBJ with materials also writes its MTL beside it
// (the same name with .mtl); neither is left behind unless both were written.
void writeScene(const Scene& scene, const std::filesystem::path& path, const ExportOptions& options);
// The pixels of the scene's PNG (shaded through render/gl_target.h when it is 3D), for a host
// that encodes pictures itself (host/animation.h). Throws as renderScene.
Image renderSceneImage(const Scene& scene, const OutputOptions& options);

}  // namespace deco
