#include "studio/wire_ops.h"

#include <cctype>

namespace deco {

namespace {

struct Row {
  std::string_view name;
  int value;
};

std::string frozen(const char* exported, std::initializer_list<Row> rows) {
  std::string out = std::string("export const ") + exported + " = Object.freeze({";
  const char* separator = " ";
  for (const Row& row : rows) {
    std::string name(row.name);
    name[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
    out += separator + name + ": " + std::to_string(row.value);
    separator = ", ";
  }
  return out + " });\n";
}

}  // namespace

std::string wireOpsModule() {
#define DECO_WIRE_ROW(name, value, operands) {#name, value},
  return "// Generated from src/studio/wire_ops.h (wireOpsModule); do not edit. The opcodes of the\n"
         "// studio wire's op lists (OP) and of the segments inside a path op (SEG).\n" +
         frozen("OP", {DECO_WIRE_OPS(DECO_WIRE_ROW)}) + frozen("SEG", {DECO_WIRE_SEGMENTS(DECO_WIRE_ROW)});
#undef DECO_WIRE_ROW
}

}  // namespace deco
