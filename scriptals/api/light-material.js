// light-material.js — Light, Material, RenderAPI.setLight and setMaterial (paper Appendix D:
// "you can switch to shaded mode by setting a light"), OpenGL style. Three balls and a ribbon
// stand on the x axis, lit by two lights:
//
//   - setLight(index, light), indices 0 … 7: a Light is directional (setDirection: the way it
//     shines, here down and away from the viewer's left) or a point light (setPosition, here
//     above the ribbon, fading with setAttenuation(constant, linear, quadratic)); each has an
//     ambient, a diffuse and a specular colour (vectors or [r, g, b] arrays). Lights are the
//     scene's: the last setLight of an index holds for the whole frame;
//   - setMaterial(face, material), face kFront, kBack or kFrontAndBack: a Material has ambient,
//     diffuse, specular and emission colours and a shininess (0 … 128); it holds, like the fill
//     colour, for what is drawn after it. The front is the side the normals point to (outwards
//     for a counter-clockwise contour);
//   - red plastic (a white highlight, shininess 60), a matte green (no specular), and a gold with
//     a warm glow (emission); setMaterial(kFrontAndBack, null) then goes back to the fill colour,
//     which is what a face without a material shows: the pale floor (a Polygon, facing +y);
//   - the ribbon, an open contour, shows both faces: an orange front and a blue back.
// The balls are generalized cylinders whose profile is a half circle (two Béziers from radius
// 0 up and back to 0), so the sweep closes at both poles.
//
// Run: deco run scriptals/api/light-material.js -o light-material.gltf

Engine.setSceneBBox(-1.5, 10.5, -0.5, 2.5, -1.5, 1.5)

var sun = new Light()
sun.setDirection(0.4, -1, -0.6)
sun.setAmbient([0.15, 0.15, 0.18])
sun.setDiffuse([1, 0.97, 0.9])
sun.setSpecular([1, 1, 1])

var lamp = new Light()
lamp.setPosition(9, 3, 1.5)
lamp.setDiffuse([0.9, 0.9, 1])
lamp.setAttenuation(1, 0.1, 0.02)

function material(diffuse, specular, shininess, emission) {
  var m = new Material()
  m.setAmbient(diffuse)
  m.setDiffuse(diffuse)
  if (specular) m.setSpecular(specular)
  if (shininess) m.setShininess(shininess)
  if (emission) m.setEmission(emission)
  return m
}
var plastic = material([0.8, 0.1, 0.1], [1, 1, 1], 60)
var matte = material([0.2, 0.6, 0.25])
var gold = material([0.75, 0.6, 0.2], [1, 0.9, 0.6], 90, [0.15, 0.08, 0])
var front = material([0.95, 0.55, 0.1]), back = material([0.15, 0.35, 0.9])

var round = new Curve()
round.addCircle(1)
round.setNumSegments(32)
// A half circle along y: radius 0 at y = 0, 1 at y = 1, 0 again at y = 2 (κ ≈ 0.5523).
var half = new Curve()
half.addBezier(new Vector2(0, 0), new Vector2(0.5523, 0), new Vector2(1, 0.4477), new Vector2(1, 1))
half.addBezier(new Vector2(1, 1), new Vector2(1, 1.5523), new Vector2(0.5523, 2), new Vector2(0, 2))
half.setNumSegments(24)

function ball(api, x) {
  var bottom = new Frame3(), top = new Frame3()
  bottom.setPosition(x, 0, 0)
  top.setPosition(x, 2, 0)
  var p1 = new GenCylPoint(bottom), p2 = new GenCylPoint(top)
  p1.setContour(round)
  p1.addProfile(half)
  api.genCylinder(p1, p2)
}

// The ribbon: an S-shaped open contour swept straight up.
var s = new Curve()
s.addBezier(new Vector2(-0.8, 0), new Vector2(-0.2, 0.8), new Vector2(0.2, -0.8), new Vector2(0.8, 0))
s.setNumSegments(16)

function Scene() {}
Scene.prototype.produce = function () { return kDontCallAgain }
Scene.prototype.render = function (api) {
  api.setLight(0, sun)
  api.setLight(1, lamp)
  api.setMaterial(kFront, plastic)
  ball(api, 0)
  api.setMaterial(kFront, matte)
  ball(api, 2.6)
  api.setMaterial(kFront, gold)
  ball(api, 5.2)
  api.setMaterial(kFront, front)
  api.setMaterial(kBack, back)
  var bottom = new Frame3(), top = new Frame3()
  bottom.setPosition(8.5, 0, 0)
  top.setPosition(8.5, 2, 0)
  var p1 = new GenCylPoint(bottom)
  p1.setContour(s)
  api.genCylinder(p1, new GenCylPoint(top))
  api.setMaterial(kFrontAndBack, null)
  api.Color(kFillColor, 0.85, 0.85, 0.8)
  api.Polygon([new Vector3(-1.5, 0, -1.5), new Vector3(-1.5, 0, 1.5), new Vector3(10.5, 0, 1.5), new Vector3(10.5, 0, -1.5)])
}

Engine.addModule(new Scene())
