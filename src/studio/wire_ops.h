// The opcodes of the studio wire's op lists (docs/studio-protocol.md): the one table of them.
// Each row is X(Name, value, "operands"); the C++ enums WireOp and WireSegment are built from
// it, and wireOpsModule() writes it as the page's ES module apps/studio/web/wire-ops.js
// (exports OP and SEG, each name with its first letter in lower case), which dsf1.js imports.
// That file is generated, never edited: tests/studio/wire_ops_test.cpp fails when it differs
// from wireOpsModule(), and `DECO_UPDATE_GENERATED=1 build/tests/deco_studio_tests
// --gtest_filter='WireOps.*'` rewrites it. Add or change an opcode here only.
#pragma once

#include <string>
#include <string_view>

#define DECO_WIRE_OPS(X)                                                                       \
  X(Style, 1, "9 floats (docs/studio-protocol.md)"   )                                  \
  X(Polyline, 2, "n, n × (x y)")                                                               \
  X(Polygon, 3, "n, n × (x y)")                                                                \
  X(Circle, 4, "cx cy r")                                                                      \
  X(Bezier, 5, "4 × (x y)")                                                                    \
  X(Point, 6, "x y")                                                                           \
  X(Path, 7, "closed, m, then m floats of WireSegments" )                                    \
  /* key, then the map from the image's pixels to scene coordinates (xx yx xy yy x0 y0) */     \
  X(Image, 8, "key xx yx xy yy x0 y0")                                                       \
  /* 1: the shapes that follow are a pickable handle's (kDecoHandleFlag without             \
     kDecoInactiveHandle), 0: not; each op list starts at 0 */                               \
  X(Pick, 9, "pickable")                                                                       \
  /* 3D ops (a scene update with flags bit1: docs/studio-protocol.md, "3D scenes") */         \
  /* the surfaces' materials from here on: front, then back, each ambient, diffuse,           \
     specular, emission (r g b a) and shininess */                                            \
  X(Material, 10, "34 floats")                                                                 \
  /* a polygon: its unit normal, then its corners (a fan from the first) */                   \
  X(Facet, 11, "n, nx ny nz, n × (x y z)")                                                     \
  /* an indexed triangle mesh: positions, unit normals, triangles (vertex indices) */         \
  X(Mesh, 12, "nv nt, nv × (x y z), nv × (nx ny nz), nt × (i j k)")                            \
  /* a line segment in the stroke colour (unlit) */                                           \
  X(Segment, 13, "x0 y0 z0 x1 y1 z1")                                                          \
  /* a light (setLight): w = 0 directional from (x y z), 1 a point light at it */             \
  X(Light, 14, "index, x y z w, ambient rgb, diffuse rgb, specular rgb, attenuation c l q")

// Path segments inside a Path op.
#define DECO_WIRE_SEGMENTS(X)  \
  X(Move, 0, "x y")              \
  X(Line, 1, "x y")              \
  X(Cubic, 2, "x1 y1 x2 y2 x y") \
  X(Close, 3, "")

namespace deco {

#define DECO_WIRE_ENUM(name, value, operands) name = value,
enum class WireOp : int { DECO_WIRE_OPS(DECO_WIRE_ENUM) };
enum class WireSegment : int { DECO_WIRE_SEGMENTS(DECO_WIRE_ENUM) };
#undef DECO_WIRE_ENUM

// The text of apps/studio/web/wire-ops.js.
std::string wireOpsModule();

}  // namespace deco
