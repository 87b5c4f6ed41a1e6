// biggest-circle.js — the BiggestCircle environment (paper Section 9.1.3), call by call. Three
// fixed obstacles (a line, a polygon and an arc) sit in a 600 × 400 scene; a Filler module asks
// for the largest empty circle in every step and fills it with a disc, or declines it.
//
// What it shows:
//   - Engine.addEnvironment("BiggestCircle") and the boundary: the scene window
//     (Engine.setSceneBBox) unless query(kBigCircleSetBoundary, min, max) gives another
//     rectangle — here a margin of 10 units inside the window;
//   - obstacles are whatever modules render into the environment: lines, arcs and Béziers as
//     curves, circles and polygons as filled shapes (no circle is centred inside them). Here
//     commonQuery renders every new module's bounding shape (render(api, 1)) once;
//   - delayedQuery(kBigCircleSetCreateMethod, object, "create") registers the callback, and
//     send(kBigCircleFindCircle) asks for a search at the end of the environment pass; the
//     environment then calls create(module, center, radius) with each module that touches the
//     circle, nearest first, until one call returns something (a module); `module` is
//     undefined when only the boundary touches it, or after every toucher has declined;
//   - declining (returning null) from every call leaves the circle empty: the environment then
//     keeps it as a hole (drawn here in grey), so that the next search finds another circle;
//   - query(kBigCircleGetCircle) answers {center, radius, found, done, count};
//     query(kBigCircleSetMinRadius, r) stops the search (done) below r;
//   - getMenu() lists the parameters (minRadius, nearDistance, tolerance), which
//     setParamValue(name, value) sets.
// Discs are coloured by what they grew from: the line (red), the polygon (green), the arc
// (blue), another disc (its colour) or nothing (no fill: only the boundary touched it). Every
// sixth circle is declined and becomes a grey hole.
//
// Run: deco run scriptals/api/biggest-circle.js -o biggest-circle.svg

Engine.setSceneBBox(0, 600, 0, 400)
Engine.addEnvironment("BiggestCircle")
EnvironmentBiggestCircle.query(kBigCircleSetBoundary, new Vector2(10, 10), new Vector2(590, 390))
EnvironmentBiggestCircle.query(kBigCircleSetMinRadius, 12)
EnvironmentBiggestCircle.setParamValue("nearDistance", 2)
var menu = EnvironmentBiggestCircle.getMenu()
Engine.message("BiggestCircle parameters: " + menu.map(function (item) { return item.name + " = " + item.value }).join(", "))

EnvironmentBiggestCircle.commonQuery = function (module, engine) {
  if (module.render) module.render(this, 1)   // the Filler draws nothing
  return kDontCallAgain
}

function Obstacle(kind, color) {
  this.kind = kind
  this.color = color
}
Obstacle.prototype.create = function (center, radius) {
  return Engine.addModule(new Disc(center, radius, this.color.map(function (c) { return 0.5 + 0.5 * c })))
}
Obstacle.prototype.render = function (api) {
  api.Color(kStrokeColor, this.color[0], this.color[1], this.color[2])
  api.lineWidth(3)
  if (this.kind === "line") {
    api.Line(new Vector2(60, 60), new Vector2(260, 330))
  } else if (this.kind === "polygon") {
    api.Color(kFillColor, this.color[0], this.color[1], this.color[2], 0.4)
    api.Polygon([new Vector2(380, 60), new Vector2(520, 110), new Vector2(470, 200), new Vector2(360, 160)])
  } else {
    api.pushMatrix()    // a transform is not undone between modules: push and pop it
    api.translate(330, 250)
    api.Arc(-90, 150)   // an arc of radius 90 bending left
    api.popMatrix()
  }
}

function Disc(center, radius, color) {
  this.center = new Vector2(center.x, center.y)
  this.radius = 0.9 * radius
  this.color = color
}
Disc.prototype.create = function (center, radius) {
  return Engine.addModule(new Disc(center, radius, this.color))
}
Disc.prototype.render = function (api, boundingShape) {
  if (boundingShape !== 1) {
    api.Color(kStrokeColor, 0.2, 0.2, 0.2)
    api.lineWidth(1)
    if (this.color === null) api.Color(kFillColor, 0, 0, 0, 0)
    else api.Color(kFillColor, this.color[0], this.color[1], this.color[2])
  }
  api.Circle(this.center, this.radius)
}

// A declined circle, drawn where the environment now keeps a hole. It renders nothing into
// the environment: the hole is the environment's own.
function Hole(center, radius) {
  this.center = new Vector2(center.x, center.y)
  this.radius = radius
}
Hole.prototype.render = function (api, boundingShape) {
  if (boundingShape === 1) return
  api.Color(kStrokeColor, 0.6, 0.6, 0.6)
  api.Color(kFillColor, 0.85, 0.85, 0.85)
  api.lineWidth(1)
  api.Circle(this.center, this.radius)
}

function Filler() {
  this.circles = 0
  this.last = null
  EnvironmentBiggestCircle.delayedQuery(kBigCircleSetCreateMethod, this, "create")
}
// Called once per toucher of a circle, then once with no module if none took it.
Filler.prototype.create = function (module, center, radius) {
  if (this.last === null || this.last.x !== center.x || this.last.y !== center.y) this.circles++
  this.last = center
  if (this.circles % 6 === 0) {            // every sixth circle is declined by everybody
    if (module == null) Engine.addModule(new Hole(center, radius))
    return null
  }
  if (module == null) return Engine.addModule(new Disc(center, radius, null))
  return module.create(center, radius)
}
Filler.prototype.produce = function (engine) {
  var circle = EnvironmentBiggestCircle.query(kBigCircleGetCircle)
  if (circle.done) {
    Engine.message("done: " + circle.count + " circles filled, the last of radius " + circle.radius.toFixed(3))
    return kDontCallAgain
  }
  EnvironmentBiggestCircle.send(kBigCircleFindCircle)
}

Engine.addModule(new Obstacle("line", [0.8, 0.2, 0.2]))
Engine.addModule(new Obstacle("polygon", [0.2, 0.6, 0.3]))
Engine.addModule(new Obstacle("arc", [0.2, 0.3, 0.8]))
Engine.addModule(new Filler())
