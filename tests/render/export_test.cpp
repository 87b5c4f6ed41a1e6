// render/export.h: the one dispatch of output formats — from a file name (any case), by name,
// their MIME types, and a Scene written atomically in the format its path asks for.
#include "render/export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "render/cairo_target.h"
#include "render/obj_target.h"
#include "render/svg_target.h"
#include "../support/read_file.h"

namespace deco {
namespace {

namespace fs = std::filesystem;
using test::readFile;

Scene thickLine() {
  Scene scene;
  SceneRecorder r(scene);
  r.lineWidth(4);
  r.line({0, 0, 0}, {1, 1, 0});
  r.polygon(std::vector<Vector3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  return scene;
}

TEST(Export, FormatFromTheFileNameInAnyCase) {
  EXPECT_EQ(exportFormatOf("a/b.svg"), ExportFormat::Svg);
  EXPECT_EQ(exportFormatOf("OUT.PNG"), ExportFormat::Png);
  EXPECT_EQ(exportFormatOf("x.Pdf"), ExportFormat::Pdf);
  EXPECT_EQ(exportFormatOf("mesh.obj"), ExportFormat::Obj);
  EXPECT_EQ(exportFormatOf("fill.tga", ExportKind::Image), ExportFormat::Tga);
  EXPECT_EQ(exportFormatOf("fill.png", ExportKind::Image), ExportFormat::Png);
  try {
    exportFormatOf("out.txt");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "out.txt: unknown output format (use .svg, .png, .pdf, .obj, .gltf or .glb)");
  }
  try {
    exportFormatOf("out.svg", ExportKind::Image);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "out.svg: unknown output format (use .png or .tga)");
  }
  EXPECT_THROW(exportFormatOf("tga.", ExportKind::Scene), std::invalid_argument);
  EXPECT_THROW(exportFormatOf("out.tga"), std::invalid_argument);  // not a Scene format
}

TEST(Export, NamesAndMimeTypes) {
  EXPECT_EQ(exportFormatNamed("pdf"), ExportFormat::Pdf);
  EXPECT_EQ(exportFormatNamed("tga"), std::nullopt);
  EXPECT_EQ(exportFormatNamed("PDF"), std::nullopt);  // names are the lower-case extensions
  EXPECT_EQ(mimeTypeOf(ExportFormat::Svg), "image/svg+xml");
  EXPECT_EQ(mimeTypeOf(ExportFormat::Png), "image/png");
  EXPECT_EQ(mimeTypeOf(ExportFormat::Pdf), "application/pdf");
  EXPECT_EQ(extensionOf(ExportFormat::Obj), "obj");
  EXPECT_EQ(exportMimeTypeOf("lib/shape.SVG"), "image/svg+xml");
  EXPECT_EQ(exportMimeTypeOf("page.html"), std::nullopt);
}

TEST(Export, WritesEachFormatAsItsTargetRendersIt) {
  fs::path dir = fs::temp_directory_path() / ("deco-export-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Scene scene = thickLine();
  ExportOptions options;
  options.output = {.width = 64, .height = 64};
  options.normals = true;
  writeScene(scene, dir / "a.svg", options);
  writeScene(scene, dir / "a.PNG", options);
  writeScene(scene, dir / "a.pdf", options);
  writeScene(scene, dir / "a.obj", options);
  EXPECT_EQ(readFile(dir / "a.svg"), renderSvg(scene, options.output));
  EXPECT_EQ(readFile(dir / "a.PNG"), renderPng(scene, options.output));
  EXPECT_EQ(readFile(dir / "a.pdf"), renderPdf(scene, options.output));
  EXPECT_EQ(readFile(dir / "a.obj"), renderObj(scene, {.normals = true}));
  EXPECT_EQ(renderScene(scene, ExportFormat::Svg, options), renderSvg(scene, options.output));
  fs::remove_all(dir);
}

TEST(Export, AFailedExportLeavesNoFile) {
  fs::path dir = fs::temp_directory_path() / ("deco-export-fail-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ExportOptions huge;
  huge.output = {.width = 100000, .height = 100000};  // over the PNG limit
  EXPECT_THROW(writeScene(thickLine(), dir / "big.png", huge), std::invalid_argument);
  EXPECT_THROW(writeScene(thickLine(), dir / "big.txt", {}), std::invalid_argument);
  EXPECT_THROW(renderScene(thickLine(), ExportFormat::Tga, {}), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

// An SVG goes to its file as it is drawn (render/svg_target.h writeSvg): a frame that turns out
// malformed near its end, after most of the document was written, still leaves no file (neither
// the output nor its temporary file).
TEST(Export, AnSvgFailingHalfWrittenLeavesNoFile) {
  fs::path dir = fs::temp_directory_path() / ("deco-export-half-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Scene scene;
  SceneRecorder r(scene);
  for (int i = 0; i < 20000; ++i) r.circle({i * 1e-3, 0, 0}, 1);
  size_t material = scene.frame.data.size();
  r.material(MaterialFace::Back, std::nullopt);
  scene.frame.data[material + 1] = -1;  // a face that is none: only the replay sees it
  EXPECT_THROW(writeScene(scene, dir / "half.svg", {}), CommandStreamError);
  EXPECT_TRUE(fs::is_empty(dir));
  // A file that cannot be made is reported with its path when the first piece is ready.
  fs::path missing = dir / "no-such-folder" / "a.svg";
  try {
    writeScene(thickLine(), missing, {});
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot write: No such file or directory");
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace deco
