// The CommandList opcodes (render/command_list.h): the one table of them. Each row is
// X(Name, value, "operands"); the C++ enum Op is built from it, and the script runtime defines
// the JS object __decoOp = {Name: value, …} from it at boot (ScriptRuntime::boot), which the
// prelude (src/script/js/render_api.js, geometry.js) reads once into never-reassigned closure
// variables (JavaScriptCore folds those to constants). Add or change an opcode here only: no
// other file spells the numbers. Operand counts are fixed except Polygon (count, then
// count × xyz). Line2D and MultMatrix2D are shorter spellings of a Line and a MultMatrix in
// the plane (8 of the 25 doubles a module of Listing 1's tree records): replay() gives their
// consumers the same calls, with the same doubles, as the long forms.
#pragma once

#include <string_view>

#define DECO_COMMAND_OPS(X)                                                                  \
  X(Line, 1, "ax ay az bx by bz")                                                            \
  X(Circle, 2, "cx cy cz r")                                                                 \
  X(Point, 3, "x y z")                                                                       \
  X(Polygon, 4, "n, n × (x y z)")                                                            \
  X(Arc, 5, "radius degrees")                                                                \
  X(Bezier, 6, "4 × (x y z), mint, maxt")                                                    \
  X(MultMatrix, 7, "12: right, heading, up, position")                                       \
  X(LoadIdentity, 8, "")                                                                     \
  X(PushMatrix, 9, "")                                                                       \
  X(PopMatrix, 10, "")                                                                       \
  X(Color, 11, "kind r g b a")                                                               \
  X(LineWidth, 12, "w")                                                                      \
  X(SetParameter, 13, "key value")                                                           \
  X(BeginInstance, 14, "string index")                                                       \
  X(EndInstance, 15, "")                                                                     \
  X(DrawInstance, 16, "string index")                                                        \
  X(BeginModule, 17, "module id")                                                            \
  X(EndModule, 18, "")                                                                       \
  X(Translate, 19, "x y z, along the parent's axes (RenderAPI::translate)")                  \
  /* the script runtime's routing marker (0: the RenderAPI's own sink, k: environment k - 1); \
     split off before replay, never recorded */                                              \
  X(Sink, 20, "s")                                                                           \
  X(Image, 21, "id: RenderAPI::image, an ImageLibrary id")                                  \
  X(Mesh, 22, "index: RenderAPI::mesh, a mesh of CommandList::meshes")                      \
  X(Light, 23, "index, x y z w, ambient rgb, diffuse rgb, specular rgb, attenuation c l q")  \
  X(Material, 24, "face set, 4 × rgba (ambient diffuse specular emission), shininess")      \
  /* the planar forms, which the script runtime writes for what lies in the plane z = 0: a Line \
     with az = bz = +0, a MultMatrix whose z parts are those of the identity (right.z =        \
     heading.z = position.z = +0, up (+0 +0 1)); replayed as that Line / MultMatrix */          \
  X(Line2D, 25, "ax ay bx by")                                                               \
  X(MultMatrix2D, 26, "6: right xy, heading xy, position xy")

namespace deco {

enum class Op : int {
#define DECO_OP_ENUM(name, value, operands) name = value,
  DECO_COMMAND_OPS(DECO_OP_ENUM)
#undef DECO_OP_ENUM
};

struct OpInfo {
  std::string_view name;
  int value;
  std::string_view operands;
};

inline constexpr OpInfo kCommandOps[] = {
#define DECO_OP_INFO(name, value, operands) {#name, value, operands},
    DECO_COMMAND_OPS(DECO_OP_INFO)
#undef DECO_OP_INFO
};

// The op that a planar form (Line2D, MultMatrix2D) spells shorter; any other op itself.
constexpr Op longForm(Op op) {
  return op == Op::Line2D ? Op::Line : op == Op::MultMatrix2D ? Op::MultMatrix : op;
}

// The largest opcode.
inline constexpr int kLastOp = [] {
  int last = 0;
  for (const OpInfo& op : kCommandOps) last = op.value > last ? op.value : last;
  return last;
}();

}  // namespace deco
