// The Collision environment as a scriptal sees it: wrong arguments give a JS exception naming
// EnvironmentCollision and the method; answers and the query result cross as JS values.
#include <gtest/gtest.h>

#include "script_test_support.h"

namespace deco {
namespace {

class CollisionScript : public test::ScriptTest {};

TEST_F(CollisionScript, WrongArgumentsNameTheMethod) {
  run("Engine.addEnvironment('Collision')");
  EXPECT_NE(errorOf("EnvironmentCollision.collides(1, 2, 3)").find("EnvironmentCollision.collides: argument 1 must be kDontAddGeometry"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentCollision.collides(null, [1])").find("EnvironmentCollision.collides: argument 2 must be a list of obstacle ids"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentCollision.collides()").find("EnvironmentCollision.collides: no module"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentCollision.addObstacle(3)").find("EnvironmentCollision.addObstacle: argument 1 must be a Geometry"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentCollision.setBoundary(5)").find("EnvironmentCollision.setBoundary: argument 1"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentCollision.reset(1)").find("EnvironmentCollision.reset: takes no arguments"), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentCollision.query(1)").find("EnvironmentCollision.query: the only argument it takes is \"stored\""), std::string::npos);
  EXPECT_NE(errorOf("EnvironmentCollision.query()").find("EnvironmentCollision.query: no module"), std::string::npos);
}

TEST_F(CollisionScript, AnswersAndQueryCrossAsJsValues) {
  run("Engine.addEnvironment('Collision')\n"
      "var g = new Geometry(); g.addCircle(new Vector2(0, 0), 1)\n"
      "EnvironmentCollision.addObstacle(g, kDontRenderGeometry, 'rock')\n"
      "var m = Engine.addModule({})\n"
      "EnvironmentCollision.Line(new Vector2(-2, 0.5), new Vector2(2, 0.5))\n"
      "var hit = EnvironmentCollision.collides(m, ['rock'], kDontAddGeometry)\n"
      "EnvironmentCollision.Line(new Vector2(-2, 5), new Vector2(2, 5))\n"
      "var miss = EnvironmentCollision.collides(m)\n"
      "var q = EnvironmentCollision.query('stored')");
  EXPECT_EQ(eval("typeof hit + ' ' + hit + ' ' + miss"), "boolean true false");
  // The rock is stored as its walls: the segments of its flattened circumference.
  EXPECT_EQ(eval("[q.shapes - q.obstacles, q.modules, q.obstacles > 8].join(' ')"), "1 1 true");
}

}  // namespace
}  // namespace deco
