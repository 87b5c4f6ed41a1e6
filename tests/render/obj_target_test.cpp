// The OBJ target: polygons under their transforms become one indexed mesh with shared
// vertices, faces in drawing order, optional normals; other primitives are left out.
#include "render/obj_target.h"

#include <gtest/gtest.h>

#include <vector>

#include "render/scene.h"

namespace deco::test {
namespace {

TEST(ObjTarget, SharesEqualCornersAndKeepsTheDrawingOrder) {
  Scene scene;
  SceneRecorder r(scene);
  std::vector<Vector3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  r.polygon(square);
  r.line({0, 0, 0}, {5, 5, 5});  // no surface: left out
  r.pushMatrix();
  r.multMatrix(Frame::translation({1, 0, 0}));
  r.polygon(std::vector<Vector3>{{0, 0, 0}, {1, 0, 0}, {0, 1, -0.0}});  // shares (1 0 0) and (1 1 0)
  r.popMatrix();
  r.polygon(std::vector<Vector3>{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}});     // two corners: no face
  EXPECT_EQ(renderObj(scene),
            "# OpenDeco OBJ export: 5 vertices, 2 faces\n"
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
            "f 1 2 3 4\nf 2 5 3\n");
}

TEST(ObjTarget, NormalsAndInstances) {
  Scene scene;
  SceneRecorder r(scene);
  r.beginInstance("tri");
  r.polygon(std::vector<Vector3>{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}});  // clockwise: normal -z
  r.endInstance();
  r.multMatrix(Frame::translation({0, 0, 2}));
  r.drawInstance("tri");
  ObjOptions options;
  options.normals = true;
  EXPECT_EQ(renderObj(scene, options),
            "# OpenDeco OBJ export: 6 vertices, 2 faces\n"
            "v 0 0 0\nv 0 1 0\nv 1 0 0\nv 0 0 2\nv 0 1 2\nv 1 0 2\n"
            "vn 0 0 -1\n"
            "f 1//1 2//1 3//1\nf 4//1 5//1 6//1\n");
}

TEST(ObjTarget, NumbersReadBackExactly) {
  Scene scene;
  SceneRecorder r(scene);
  const double x = 0.1 + 0.2, y = 1.0 / 3.0, z = -1e-300;
  r.polygon(std::vector<Vector3>{{x, y, z}, {1, 0, 0}, {0, 1, 0}});
  std::string obj = renderObj(scene);
  ASSERT_EQ(obj.substr(obj.find("\nv ") + 1, obj.find('\n', obj.find("\nv ") + 1) - obj.find("\nv ") - 1),
            "v 0.30000000000000004 0.3333333333333333 -1e-300");
  EXPECT_EQ(renderObj(scene), obj);  // the same scene, the same bytes
}

}  // namespace
}  // namespace deco::test
