// collision.js — the Collision environment (paper Sections 4.4, 6; src/env/collision_environment.h).
//
// Engine.addEnvironment("Collision") defines EnvironmentCollision: a RenderAPI that modules draw
// their shapes into, and that answers collides(). What this page shows, left to right:
//   - Rays from one point, each drawn into the environment in its environmentCollision method
//     and removed when collides() says it hits something already stored: rays that meet only
//     where they start (a joint) do not collide, so the fan stops only at the rock — an
//     obstacle (addObstacle) that the environment draws into the scene itself. An obstacle is
//     its outline, a wall: a ray collides where it crosses the rock's edge.
//   - Sticks dropped at random: each one that touches an earlier stick is removed; the earlier
//     one stays (it was stored first). collides() stores what it tested unless kDontAddGeometry.
//   - Pebbles: a probe tests a place with kDontAddGeometry and puts a pebble only where one
//     fits, clear of everything stored (the sticks) — and inside the boundary, the region
//     every shape must stay in (here the frame of the page).
//   - Fish: collides(module, ["pond"], kDontAddGeometry) tests against the obstacles with that
//     id only: fish put down around the middle of the pond are removed where they touch its
//     shore, and the fish in open water stay (kDontRenderGeometry: the pond is drawn by a
//     module, under the fish, not by the environment).
// EnvironmentCollision.query("stored") tells what is stored: {shapes, modules, obstacles};
// query() with no argument is collides() answered 0 or 1 (collision-query.js uses it).
//
// Run: deco run scriptals/api/collision.js -o collision.svg

Engine.addEnvironment("Collision")
Engine.setSceneBBox(0, 30, 0, 12)

var page = new Geometry()
page.addPolygon([new Vector2(0.2, 0.2), new Vector2(29.8, 0.2), new Vector2(29.8, 11.8), new Vector2(0.2, 11.8)])
EnvironmentCollision.addObstacle(page, kDontRenderGeometry, "boundary")

var rock = new Geometry()
rock.setColor(kFillColor, 0.55, 0.5, 0.45)
rock.addCircle(new Vector2(6, 7), 1.6)
EnvironmentCollision.addObstacle(rock, "rock")

var pondShape = new Geometry()
pondShape.setColor(kFillColor, 0.6, 0.8, 0.95)
pondShape.addPolygon([new Vector2(22, 2), new Vector2(28, 2.5), new Vector2(29, 6), new Vector2(25, 8), new Vector2(21.5, 6)])
EnvironmentCollision.addObstacle(pondShape, kDontRenderGeometry, "pond")

// --- rays and sticks: removed when they collide ---

function Ray(frame) { this.frame = frame }
Ray.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.8, 0.45, 0.1)
  api.Line(0, 0, 0, 7)
}
Ray.prototype.environmentCollision = function (engine, environment) {
  this.render(environment)
  if (environment.collides()) engine.removeModule(this)
  return kDontCallAgain
}

function Stick(a, b) { this.a = a; this.b = b }
Stick.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.35, 0.25, 0.15)
  api.Line(this.a, this.b)
}
Stick.prototype.environmentCollision = Ray.prototype.environmentCollision

for (var i = 0; i < 25; i++) {
  var f = new Frame2()
  f.setPosition(2, 1, 0)
  f.rotateDeg(80 - 160 * i / 24)
  Engine.addModule(new Ray(f))
}
for (var j = 0; j < 40; j++) {
  var c = new Vector2(11 + 7 * Math.random(), 1.5 + 9 * Math.random()), t = Math.PI * Math.random()
  var d = new Vector2(1.2 * Math.cos(t), 1.2 * Math.sin(t))
  Engine.addModule(new Stick(c - d, c + d))
}

// --- pebbles: placed where they fit (kDontAddGeometry probes) ---

function Pebble(at, radius) { this.at = at; this.radius = radius }
Pebble.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.3, 0.3, 0.3)
  api.Color(kFillColor, 0.75, 0.75, 0.72)
  api.Circle(this.at, this.radius)
}

// The probe works in the second step, once the sticks of the first are judged and stored.
function Probe() { this.waiting = true }
Probe.prototype.produce = function (engine) {
  if (this.waiting) {
    this.waiting = false
    return kCallAgain
  }
  for (var k = 0; k < 300; k++) {
    var at = new Vector2(11 + 8 * Math.random(), 0.5 + 11 * Math.random()), r = 0.15 + 0.3 * Math.random()
    EnvironmentCollision.Circle(at, r)
    if (EnvironmentCollision.collides(this, null, kDontAddGeometry)) continue
    EnvironmentCollision.Circle(at, r)
    EnvironmentCollision.collides(engine.addModule(new Pebble(at, r)))
  }
  return kDontCallAgain
}

// --- the pond and its fish: tested against the "pond" obstacle only ---

function Pond() {}
Pond.prototype.render = function (api) { pondShape.render(api) }

function Fish(at) { this.at = at }
Fish.prototype.render = function (api) {
  api.Color(kStrokeColor, 0.9, 0.4, 0.1)
  api.Color(kFillColor, 0.98, 0.6, 0.2)
  api.Circle(this.at, 0.25)
}
Fish.prototype.environmentCollision = function (engine, environment) {
  this.render(environment)
  if (environment.collides(this, ["pond"], kDontAddGeometry)) engine.removeModule(this)
  return kDontCallAgain
}

Engine.addModule(new Pond())
Engine.addModule(new Probe())
for (var n = 0; n < 40; n++) {
  var a = 2 * Math.PI * Math.random(), r = Math.sqrt(Math.random())  // in an ellipse over the pond
  Engine.addModule(new Fish(new Vector2(25.2 + 3.3 * r * Math.cos(a), 4.9 + 2.4 * r * Math.sin(a))))
}
