#include "script/mesh_loader.h"


#include "core/shortest_number.h"
#include "geometry/vv_mesh.h"

namespace deco {
namespace {

void appendLists(std::string& out, const char* name, const std::vector<std::vector<uint32_t>>& lists) {
  out += ",\"";
  out += name;
  out += "\":[";
  for (size_t i = 0; i < lists.size(); ++i) {
    out += i ? ",[" : "[";
    for (size_t k = 0; k < lists[i].size(); ++k) {
      if (k) out += ',';
      out += std::to_string(lists[i][k]);
    }
    out += ']';
  }
  out += ']';
}

}  // namespace

std::string meshLoaderJson(const std::filesystem::path& file, double creaseAngleDegrees) {
  VvMesh vv = buildVvMesh(readObj(file), {.creaseAngleDegrees = creaseAngleDegrees});
  std::string out = "{\"positions\":[";
  for (size_t i = 0; i < vv.positions.size(); ++i) {
    const Vector3& p = vv.positions[i];
    if (i) out += ',';
    appendShortest(out, p.x);
    out += ',';
    appendShortest(out, p.y);
    out += ',';
    appendShortest(out, p.z);
  }
  out += "],\"objIndex\":[";
  for (size_t i = 0; i < vv.objIndex.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(vv.objIndex[i]);
  }
  out += ']';
  appendLists(out, "vertex", vv.vertex);
  appendLists(out, "boundary", vv.boundary);
  appendLists(out, "crease", vv.crease);
  out += '}';
  return out;
}

}  // namespace deco
