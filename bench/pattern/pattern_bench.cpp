// bench/pattern — 10k placements of a 64 × 64 pattern, rotated and scaled, into a 4096 × 4096
// fill layer: OpenDeco's pattern renderer (PatternCanvas: the recorded RenderAPI calls replayed,
// LayerCompositor placing each image) against the same placements drawn by Cairo directly
// (an ARGB32 surface, a surface pattern per placement under its matrix, CAIRO_FILTER_BILINEAR,
// then the same with CAIRO_FILTER_GOOD, Cairo's filter that also box-filters when scaling down);
// and OpenDeco's drawing and PNG encoding as `deco fill` runs them (encodePatternFillPng).
// See README.md. Usage: pattern_bench [PLACEMENTS [SIDE]] | pattern_bench --write-pattern FILE.png
#include <cairo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/prng.h"
#include "render/pattern_bands.h"
#include "render/pattern_canvas.h"
#include "render/scene.h"

using namespace deco;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }
// Process CPU time, which a machine shared with other work inflates less than wall time.
double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct Timing {
  double wall, cpu;
};

// A leaf-like 64 × 64 pattern: a soft-edged ellipse, its colour varying across it.
std::shared_ptr<Image> leafPattern() {
  auto image = std::make_shared<Image>(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      double u = (x + 0.5) / 32 - 1, v = (y + 0.5) / 32 - 1;
      double d = std::sqrt(u * u / 0.5 + v * v);
      float a = static_cast<float>(std::clamp((1 - d) * 8, 0.0, 1.0));
      image->at(x, y) = {a * static_cast<float>(0.2 + 0.3 * (u + 1)), a * 0.7f, a * static_cast<float>(0.2 + 0.2 * (v + 1)), a};
    }
  return image;
}

struct Spot {
  double x, y, degrees, scale;
};

// Seeded: centres uniform over the layer, angles uniform, scales uniform in [0.25, 2].
std::vector<Spot> placements(int count, int side) {
  Prng prng(2012);
  std::vector<Spot> out(static_cast<size_t>(count));
  for (Spot& p : out) {
    p.x = prng.nextDouble() * side;
    p.y = prng.nextDouble() * side;
    p.degrees = prng.nextDouble() * 360;
    p.scale = 0.25 + 1.75 * prng.nextDouble();
  }
  return out;
}

Timing cairoRun(const std::vector<Spot>& list, int side, const Image& pattern, cairo_filter_t filter) {
  auto start = Clock::now();
  double cpu = cpuSeconds();
  cairo_surface_t* layer = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, side, side);
  cairo_surface_t* source = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, pattern.width(), pattern.height());
  unsigned char* bytes = cairo_image_surface_get_data(source);
  int stride = cairo_image_surface_get_stride(source);
  for (int y = 0; y < pattern.height(); ++y)
    for (int x = 0; x < pattern.width(); ++x) {
      const Rgba& p = pattern.at(x, y);
      auto b = [](float v) { return static_cast<uint32_t>(std::lround(v * 255)); };
      reinterpret_cast<uint32_t*>(bytes + y * stride)[x] = b(p.a) << 24 | b(p.r) << 16 | b(p.g) << 8 | b(p.b);
    }
  cairo_surface_mark_dirty(source);
  cairo_t* cr = cairo_create(layer);
  for (const Spot& p : list) {
    cairo_save(cr);
    cairo_translate(cr, p.x, p.y);
    cairo_rotate(cr, p.degrees * std::numbers::pi / 180);
    cairo_scale(cr, p.scale, p.scale);
    cairo_translate(cr, -pattern.width() / 2.0, -pattern.height() / 2.0);
    cairo_set_source_surface(cr, source, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), filter);
    cairo_paint(cr);
    cairo_restore(cr);
  }
  cairo_surface_flush(layer);
  volatile unsigned char sink = cairo_image_surface_get_data(layer)[side * 4 * (side / 2) + 2 * side];
  (void)sink;
  cairo_destroy(cr);
  cairo_surface_destroy(source);
  cairo_surface_destroy(layer);
  return {seconds(start), cpuSeconds() - cpu};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--write-pattern") {  // the pattern, for bench/pattern/run's deco fill
    leafPattern()->save(argv[2]);
    return 0;
  }
  int count = argc > 1 ? std::atoi(argv[1]) : 10000;
  int side = argc > 2 ? std::atoi(argv[2]) : 4096;
  if (count <= 0 || side <= 0) {
    std::fprintf(stderr, "usage: pattern_bench [PLACEMENTS [SIDE]]\n");
    return 2;
  }
  std::vector<Spot> list = placements(count, side);

  // OpenDeco: the calls a pattern scriptal makes, recorded, then drawn into the layer.
  auto start = Clock::now();
  double cpu0 = cpuSeconds();
  Scene scene;
  scene.images = std::make_shared<ImageLibrary>();
  auto pattern = leafPattern();
  uint32_t id = scene.images->add(pattern);
  {
    SceneRecorder r(scene);
    for (const Spot& p : list) {
      r.pushMatrix();
      r.translate({p.x, p.y, 0});
      r.multMatrix(Frame::rotation(p.degrees, {0, 0, 1}));
      r.multMatrix(Frame::scaling({p.scale, p.scale, 1}));
      r.translate({-32, -32, 0});
      r.image(id);
      r.popMatrix();
    }
  }
  double recorded = seconds(start);
  Image layer(side, side);
  double allocated = seconds(start);
  renderPatternFill(scene, layer);
  Timing ours{seconds(start), cpuSeconds() - cpu0};
  auto encodeStart = Clock::now();
  double encodeCpu = cpuSeconds();
  std::string png = layer.encode(ImageFileFormat::kPng);
  Timing encoded{seconds(encodeStart), cpuSeconds() - encodeCpu};
  // What deco fill does: the fill drawn band by band on a second thread while this one encodes
  // the PNG, with no whole layer (render/pattern_bands.h).
  auto streamStart = Clock::now();
  double streamCpu = cpuSeconds();
  std::string streamed = encodePatternFillPng(scene, side, side);
  Timing stream{seconds(streamStart), cpuSeconds() - streamCpu};

  Timing bilinear = cairoRun(list, side, *pattern, CAIRO_FILTER_BILINEAR);
  Timing good = cairoRun(list, side, *pattern, CAIRO_FILTER_GOOD);
  std::printf("%d placements of a 64x64 pattern (rotated, scaled 0.25-2) into %dx%d; seconds wall / CPU\n", count, side, side);
  std::printf("OpenDeco PatternCanvas: %.3f / %.3f (wall: record %.3f, layer %.3f, draw %.3f)\n", ours.wall, ours.cpu,
              recorded, allocated - recorded, ours.wall - allocated);
  std::printf("  then 8-bit PNG encoding of the layer: %.3f / %.3f (%zu bytes)\n", encoded.wall, encoded.cpu, png.size());
  std::printf("OpenDeco as deco fill does it, drawing by bands and encoding on two threads: %.3f / %.3f (%s)\n", stream.wall,
              stream.cpu, streamed == png ? "the same PNG bytes" : "OTHER PNG BYTES");
  std::printf("Cairo direct, BILINEAR: %.3f / %.3f   ratio OpenDeco / Cairo: %.2f wall, %.2f CPU\n", bilinear.wall,
              bilinear.cpu, ours.wall / bilinear.wall, ours.cpu / bilinear.cpu);
  std::printf("Cairo direct, GOOD:     %.3f / %.3f   ratio OpenDeco / Cairo: %.2f wall, %.2f CPU\n", good.wall, good.cpu,
              ours.wall / good.wall, ours.cpu / good.cpu);
  // The goal against the same filter (bilinear), in CPU time: what a shared machine measures steadily.
  double ratio = ours.cpu / bilinear.cpu;
  std::printf("goal: OpenDeco at most 1.0x Cairo BILINEAR (CPU): %.2f %s\n", ratio, ratio <= 1.0 ? "ok" : "MISS");
  return 0;
}
