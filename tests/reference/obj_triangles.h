// The OBJ subset that the Loop tests' meshes and deco's OBJ target use, read as the half-edge
// reference's triangles: v, f (a vertex index before any '/'), s (smoothing groups); polygons as
// fans from their first corner. Shared by tests/script/loop_subdivision_test.cpp and bench/loop;
// it shares nothing with src/.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "half_edge_loop.h"

namespace loopref {

struct ObjTriangles {
  Mesh mesh;
  std::vector<unsigned> group;  // per triangle: its face's smoothing group, 0 for none ("s off")
};

inline ObjTriangles parseObjTriangles(const std::string& text) {
  ObjTriangles obj;
  std::istringstream in(text);
  std::string line;
  unsigned group = 0;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      Vec p;
      words >> p[0] >> p[1] >> p[2];
      obj.mesh.points.push_back(p);
    } else if (tag == "s") {
      std::string g;
      words >> g;
      group = g == "off" ? 0 : static_cast<unsigned>(std::stoul(g));
    } else if (tag == "f") {
      std::vector<int> corners;
      std::string corner;
      while (words >> corner) corners.push_back(std::stoi(corner.substr(0, corner.find('/'))) - 1);
      for (size_t i = 1; i + 1 < corners.size(); ++i) {
        obj.mesh.faces.push_back({corners[0], corners[i], corners[i + 1]});
        obj.group.push_back(group);
      }
    }
  }
  return obj;
}

// The same, of the file at `path`.
inline ObjTriangles readObjTriangles(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return parseObjTriangles(text.str());
}

}  // namespace loopref
