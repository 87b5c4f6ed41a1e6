// 3D scenes through the exports (render/export.h → render/scene3d.h, render/gl_target.h,
// render/projected_target.h): which scenes are 3D, the shaded PNG (lit, depth-tested,
// antialiased, through the camera) and the projected SVG (painter's order, flat-shaded).
#include <gtest/gtest.h>

#include <functional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "image/image.h"
#include "render/export.h"
#include "render/gl_target.h"
#include "render/scene3d.h"
#include "render/shading.h"

namespace deco::test {
namespace {

void quad(SceneRecorder& r, Vector3 a, Vector3 b, Vector3 c, Vector3 d) {
  std::vector<Vector3> corners = {a, b, c, d};
  r.polygon(corners);
}

OutputOptions front(int side) {
  OutputOptions o;
  o.width = o.height = side;
  o.view.azimuth = 0;
  o.view.elevation = 0;
  return o;
}

Image png(const Scene& scene, const OutputOptions& options) {
  return Image::decode(renderScene(scene, ExportFormat::Png, {options}), "shaded.png");
}

double brightness(const Rgba& p) { return p.r + p.g + p.b; }

TEST(Scene3D, ASurfaceOffThePlaneMakesIt3DALineDoesNot) {
  Scene flat;
  SceneRecorder r(flat);
  quad(r, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  r.line({0, 0, 0}, {0, 0, 0.5});  // a 2D drawing may lift a line: projected away
  r.pushMatrix();
  r.multMatrix(Frame::rotation(30, {1, 0, 0}));
  r.circle({0, 0, 0}, 1);
  r.popMatrix();
  EXPECT_FALSE(collectScene3D(DisplayList(flat), {}).is3D);
  r.polygon(std::vector<Vector3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0.25}});
  EXPECT_TRUE(collectScene3D(DisplayList(flat), {}).is3D);

  Scene boxed;
  SceneRecorder b(boxed);
  b.line({0, 0, 0}, {0, 0, 1});
  boxed.sceneBBox = SceneBBox{{0, 0, -1}, {1, 1, 1}};
  Scene3D lines = collectScene3D(DisplayList(boxed), {});
  EXPECT_TRUE(lines.is3D);
  EXPECT_EQ(lines.segments.size(), 1u);
}

// The cheap check before collecting a Scene3D: a 2D drawing (lines, polygons and instances under
// turns, scales and moves in the plane) is known 2D without a drawing pass; whatever may leave the
// plane goes on to collectScene3D, which never finds a 3D scene the check let through.
TEST(Scene3D, TheCheapCheckPassesOnlyScenesThatStayInThePlane) {
  auto flat = [](SceneRecorder& r) {
    r.pushMatrix();
    r.multMatrix(Frame::rotation(30, {0, 0, 1}));
    r.translate({2, 3, 0});
    r.multMatrix(Frame::scaling({2, 3, 4}));
    quad(r, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
    r.line({0, 0, 0}, {0, 0, 0.5});
    r.popMatrix();
    r.beginInstance("leaf");
    r.polygon(std::vector<Vector3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    r.endInstance();
  };
  std::vector<std::pair<std::string, std::function<void(Scene&, SceneRecorder&)>>> cases = {
      {"flat", [&](Scene&, SceneRecorder& r) { flat(r); }},
      {"a corner off the plane", [&](Scene&, SceneRecorder& r) {
         flat(r);
         r.polygon(std::vector<Vector3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0.25}});
       }},
      {"a turn out of the plane", [&](Scene&, SceneRecorder& r) {
         flat(r);
         r.multMatrix(Frame::rotation(30, {1, 0, 0}));
         quad(r, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
       }},
      {"a move off the plane", [&](Scene&, SceneRecorder& r) {
         flat(r);
         r.translate({0, 0, 1});
         quad(r, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
       }},
      {"a mesh in an instance", [&](Scene&, SceneRecorder& r) {
         flat(r);
         std::vector<Vector3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, normals(3, Vector3{0, 0, 1});
         std::vector<uint32_t> triangles = {0, 1, 2};
         r.beginInstance("mesh");
         r.mesh({positions, normals, triangles});
         r.endInstance();
       }},
      {"a z range", [&](Scene& s, SceneRecorder& r) {
         flat(r);
         s.sceneBBox = SceneBBox{{0, 0, -1}, {1, 1, 1}};
       }},
  };
  for (const auto& [name, draw] : cases) {
    Scene scene;
    SceneRecorder r(scene);
    draw(scene, r);
    EXPECT_EQ(mayBe3D(scene), name != "flat") << name;
    EXPECT_EQ(collectScene3D(DisplayList(scene), {}).is3D, name != "flat") << name;
  }

  Scene cut;  // a polygon cut short: on to collectScene3D, which reports it
  cut.frame.data = {static_cast<double>(Op::Polygon), 3, 0, 0, 0, 1, 0};
  EXPECT_TRUE(mayBe3D(cut));
  EXPECT_THROW(collectScene3D(DisplayList(cut), {}), CommandStreamError);
}

TEST(Scene3D, A2DSceneGoesToThe2DTargetsUnchanged) {
  Scene flat;
  SceneRecorder r(flat);
  quad(r, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  OutputOptions plain, viewed = front(0);
  viewed.view.azimuth = 70;
  EXPECT_EQ(renderScene(flat, ExportFormat::Svg, {viewed}), renderScene(flat, ExportFormat::Svg, {plain}));
}

TEST(Scene3D, PolygonsBecomeTrianglesWithTheirNormalAndFillColour) {
  Scene scene;
  SceneRecorder r(scene);
  r.color(ColorKind::Fill, {1, 0, 0, 1});
  quad(r, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1});
  r.polygon(std::vector<Vector3>{{0, 0, 0}, {NAN, 0, 0}, {1, 1, 0}});  // not finite: left out
  Scene3D s = collectScene3D(DisplayList(scene), {});
  ASSERT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(s.triangles[0].normals[0], (Vector3{0, 0, 1}));
  EXPECT_EQ(s.materials[s.triangles[0].materials].front.diffuse, (Color{1, 0, 0, 1}));
  EXPECT_EQ(s.bounds.min, (Vector3{0, 0, 1}));
  EXPECT_TRUE(s.lights.empty());  // none set: the default eye lights (render/shading.h)
}

TEST(Scene3D, MeshesLightsAndMaterialsComeThrough) {
  Scene scene;
  SceneRecorder r(scene);
  r.light(0, Light{.position = {1, 0, 0, 0}});  // from +x
  Material gold;
  gold.diffuse = {0.9, 0.7, 0.2, 1};
  r.material(MaterialFace::Front, gold);
  std::vector<Vector3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, normals(3, Vector3{0, 0, 1});
  std::vector<uint32_t> triangles = {0, 1, 2};
  r.mesh({positions, normals, triangles});  // flat in z = 0, yet a mesh: 3D
  Scene3D s = collectScene3D(DisplayList(scene), {});
  EXPECT_TRUE(s.is3D);
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(s.triangles[0].normals[2], (Vector3{0, 0, 1}));
  EXPECT_EQ(s.materials[s.triangles[0].materials].front, gold);
  EXPECT_EQ(s.materials[s.triangles[0].materials].back, Material{});  // no back material: OpenGL's default
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].where, (Vector3{1, 0, 0}));
}

// Two faces seen from the front: the left one turned towards the key light (above left of the
// eye), the right one turned away from it.
Scene twoFaces() {
  Scene scene;
  SceneRecorder r(scene);
  quad(r, {-2, -1, 0}, {-0.2, -1, 2.5}, {-0.2, 1, 2.5}, {-2, 1, 0});   // normal towards -x, +z
  quad(r, {0.2, -1, 2.5}, {2, -1, 0}, {2, 1, 0}, {0.2, 1, 2.5});       // normal towards +x, +z
  return scene;
}

TEST(ShadedPng, IsLitFacesTowardsTheLightAreBrighter) {
  Image image = png(twoFaces(), front(200));
  const Rgba& left = image.at(50, 100);
  const Rgba& right = image.at(150, 100);
  EXPECT_EQ(left.a, 1);
  EXPECT_EQ(right.a, 1);
  EXPECT_GT(brightness(left), brightness(right) + 0.3);
  EXPECT_EQ(image.at(100, 100).a, 0);  // the gap between them: the transparent background
}

TEST(ShadedPng, TheScenesLightReplacesTheDefaultOnes) {
  Scene scene = twoFaces();
  SceneRecorder r(scene);
  Light right;
  right.position = {1, 0, 0.3, 0};  // from +x: the right face's side
  r.light(0, right);
  Image image = png(scene, front(200));
  EXPECT_GT(brightness(image.at(150, 100)), brightness(image.at(50, 100)) + 0.3);
}

// The fragment shader is compiled for the scene's lights (their number and which are point
// lights as constants): each light is lit as its kind, whatever its index, as render/shading.h's
// equation (shade) says.
TEST(ShadedPng, EachLightIsLitAsItsKindAtItsIndex) {
  Scene scene;
  SceneRecorder r(scene);
  Material white;
  white.specular = {1, 1, 1, 1};
  white.shininess = 20;
  r.material(MaterialFace::FrontAndBack, white);
  quad(r, {-1, -1, 0.5}, {1, -1, 0.5}, {1, 1, 0.5}, {-1, 1, 0.5});  // off z = 0: a 3D scene
  Light red, green, blue;
  red.position = {0.3, 0.2, 1, 0};  // directional
  red.diffuse = red.specular = {0.6, 0, 0, 1};
  green.position = {-0.6, 0.4, 1, 1};  // a point light near the face, fading
  green.diffuse = green.specular = {0, 0.9, 0, 1};
  green.attenuation = {1, 0.8, 0};
  blue.position = {-1, 0, 0.4, 0};  // directional, low from the left
  blue.diffuse = blue.specular = {0, 0, 0.7, 1};
  r.light(0, red);
  r.light(1, green);
  r.light(2, blue);
  OutputOptions options = front(101);
  Image image = png(scene, options);
  Scene3D solid = collectScene3D(DisplayList(scene), {});
  Camera camera = cameraOf(solid, scene, options);
  Color expected = shade(white, {0, 0, 1}, {0, 0, 0.5}, camera.eye(), solid.lights);
  const Rgba& centre = image.at(50, 50);  // the face's centre
  EXPECT_NEAR(centre.r, expected.r, 2.0 / 255);
  EXPECT_NEAR(centre.g, expected.g, 2.0 / 255);
  EXPECT_NEAR(centre.b, expected.b, 2.0 / 255);
  EXPECT_GT(centre.g, 0.2);  // the point light counts
}

TEST(ShadedPng, TheSideSeenTakesItsMaterial) {
  Scene scene;
  SceneRecorder r(scene);
  Material red, green;
  red.ambient = red.diffuse = {1, 0, 0, 1};
  green.ambient = green.diffuse = {0, 1, 0, 1};
  r.material(MaterialFace::Front, red);
  r.material(MaterialFace::Back, green);
  quad(r, {-1, -1, 0.2}, {-1, 1, 0.2}, {1, 1, 0}, {1, -1, 0});  // clockwise seen from +z: its back
  Image back = png(scene, front(100));
  EXPECT_GT(back.at(50, 50).g, 0.3);
  EXPECT_LT(back.at(50, 50).r, 0.1);
  OutputOptions behind = front(100);
  behind.view.azimuth = 180;  // from -z: its front
  Image frontSide = png(scene, behind);
  EXPECT_GT(frontSide.at(50, 50).r, 0.3);
  EXPECT_LT(frontSide.at(50, 50).g, 0.1);
}

// A red square behind a blue one, the red drawn last.
Scene nearAndFar() {
  Scene scene;
  SceneRecorder r(scene);
  r.color(ColorKind::Fill, {0, 0, 1, 1});
  quad(r, {-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1});
  r.color(ColorKind::Fill, {1, 0, 0, 1});
  quad(r, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  return scene;
}

TEST(ShadedPng, IsDepthTestedTheNearFaceHidesTheFarOne) {
  Image image = png(nearAndFar(), front(200));
  const Rgba& middle = image.at(100, 100);
  EXPECT_GT(middle.b, 0.3);
  EXPECT_LT(middle.r, 0.3);
  const Rgba& corner = image.at(8, 100);  // only the far square there
  EXPECT_GT(corner.r, 0.3);
  EXPECT_LT(corner.b, 0.3);
}

TEST(ShadedPng, IsAntialiasedEdgePixelsAreInBetween) {
  Scene scene;
  SceneRecorder r(scene);
  r.polygon(std::vector<Vector3>{{-1, -1, 0.5}, {1, -0.7, 0}, {0.1, 1, 0}});
  Image image = png(scene, front(120));
  int partial = 0, full = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      float a = image.at(x, y).a;
      if (a == 1) ++full;
      else if (a > 0) ++partial;
    }
  EXPECT_GT(full, 1000);
  EXPECT_GT(partial, 100);  // along the three slanted edges
}

TEST(ShadedPng, TheViewChangesThePictureAndTheBackgroundShows) {
  OutputOptions a = front(100), b = front(100);
  b.view.azimuth = 60;
  b.view.elevation = 40;
  b.background = Color{1, 1, 1, 1};
  Image one = png(twoFaces(), a), other = png(twoFaces(), b);
  EXPECT_NE(renderScene(twoFaces(), ExportFormat::Png, {a}), renderScene(twoFaces(), ExportFormat::Png, {b}));
  EXPECT_EQ(one.at(0, 0).a, 0);
  EXPECT_EQ(other.at(0, 0), (Rgba{1, 1, 1, 1}));
}

// The fill colours of an SVG's paths, in the file's order.
std::vector<std::string> fills(const std::string& svg) {
  std::vector<std::string> out;
  std::regex fill("fill=\"(#[0-9a-f]{6})\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), fill); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

TEST(ProjectedSvg, DrawsFacesBackToFrontFlatShaded) {
  std::string svg = renderScene(nearAndFar(), ExportFormat::Svg, {front(200)});
  std::vector<std::string> colours = fills(svg);
  ASSERT_EQ(colours.size(), 4u) << svg;  // two triangles a square
  auto reddish = [](const std::string& c) { return std::stoi(c.substr(1, 2), nullptr, 16) > std::stoi(c.substr(5, 2), nullptr, 16); };
  EXPECT_TRUE(reddish(colours[0]) && reddish(colours[1])) << svg;    // the far square first
  EXPECT_TRUE(!reddish(colours[2]) && !reddish(colours[3])) << svg;  // the near one over it
}

TEST(ProjectedSvg, LeavesOutWhatIsBehindTheEye) {
  OutputOptions inside = front(100);
  inside.view.distance = 0.5;  // the eye at z = 1.0 (the box's centre is z = 0.5): in the near square's plane
  std::string svg = renderScene(nearAndFar(), ExportFormat::Svg, {inside});
  EXPECT_EQ(fills(svg).size(), 2u) << svg;  // only the far square
}

// The shaded PNG's collection (Scene3DUse::Shaded) holds what the projected one does, as the
// floats OpenGL draws: three vertices a triangle, their corners in doubles for the camera.
TEST(Scene3D, TheShadedCollectionHoldsTheProjectedTrianglesAsFloatVertices) {
  Scene scene;
  SceneRecorder r(scene);
  r.color(ColorKind::Fill, {0.9, 0.2, 0.1, 1});
  quad(r, {-1, -1, 0.1}, {1, -1, 0.3}, {1, 1, 0.7}, {-1, 1, 0.2});
  r.multMatrix(Frame::rotation(30, {0, 1, 0}));
  r.translate({0.5, 0.25, 1.0 / 3});
  r.color(ColorKind::Fill, {0.1, 0.2, 0.9, 1});
  quad(r, {0, 0, 0}, {1, 0, 0.5}, {1, 1, 0}, {0, 1, 0.5});
  r.color(ColorKind::Stroke, {0, 0, 0, 1});
  r.line({0, 0, 0}, {2, 0, 1});
  DisplayList shown(scene);
  Scene3D projected = collectScene3D(shown, {}), shaded = collectScene3D(shown, {}, Scene3DUse::Shaded);
  ASSERT_EQ(projected.triangles.size(), 4u);
  EXPECT_TRUE(shaded.triangles.empty());
  ASSERT_EQ(shaded.vertices.size(), 12u);
  ASSERT_EQ(shaded.corners.size(), 12u);
  EXPECT_EQ(shaded.triangleCount(), projected.triangleCount());
  for (size_t t = 0; t < 4; ++t)
    for (size_t k = 0; k < 3; ++k) {
      const Triangle3& expected = projected.triangles[t];
      const ShadedVertex& v = shaded.vertices[3 * t + k];
      Vector3 p = expected.corners[k], n = expected.normals[k];
      EXPECT_EQ(shaded.corners[3 * t + k], p);
      EXPECT_EQ(v.position[0], static_cast<float>(p.x));
      EXPECT_EQ(v.position[1], static_cast<float>(p.y));
      EXPECT_EQ(v.position[2], static_cast<float>(p.z));
      EXPECT_EQ(v.normal[0], static_cast<float>(n.x));
      EXPECT_EQ(v.normal[1], static_cast<float>(n.y));
      EXPECT_EQ(v.normal[2], static_cast<float>(n.z));
      EXPECT_EQ(v.material, expected.materials);
    }
  EXPECT_EQ(shaded.materials, projected.materials);
  ASSERT_EQ(shaded.segments.size(), 1u);
  EXPECT_EQ(shaded.bounds.min, projected.bounds.min);
  EXPECT_EQ(shaded.bounds.max, projected.bounds.max);
  OutputOptions options = front(64);
  options.view.azimuth = 35;
  options.view.elevation = 30;
  EXPECT_EQ(cameraOf(shaded, scene, options).clipMatrix(), cameraOf(projected, scene, options).clipMatrix());
}

// GlStart makes the framebuffers of the size it is given on its thread; a drawing of another
// size (the camera's) makes its own, and a start that was never taken is given up cleanly.
TEST(ShadedPng, AGlStartForAnotherSizeStillDrawsTheCamerasPicture) {
  Scene scene;
  SceneRecorder r(scene);
  quad(r, {-1, -1, 0.2}, {1, -1, 0.2}, {1, 1, 0}, {-1, 1, 0});
  OutputOptions options = front(60);
  options.width = 80;
  Scene3D solid = collectScene3D(DisplayList(scene), {}, Scene3DUse::Shaded);
  Camera camera = cameraOf(solid, scene, options);
  OutputOptions other = options;
  other.width = other.height = 32;
  GlStart early(other), unused(options);
  Image drawn = Image::decode(renderShadedPng(solid, camera, options, early), "early.png");
  EXPECT_EQ(drawn.width(), 80);
  EXPECT_EQ(drawn.height(), 60);
  EXPECT_EQ(renderShadedPng(solid, camera, options, unused), renderScene(scene, ExportFormat::Png, {options}));
  GlStart given(options);  // destroyed untaken
}

}  // namespace
}  // namespace deco::test
