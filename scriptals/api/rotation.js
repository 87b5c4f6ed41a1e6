// rotation.js — the rotation sign (docs/scriptal-api.md "Host semantics the shipped tools rely
// on", Rotation sign), as in Flash's Deco: frame.rotateDeg(a) and RenderAPI.rotate(a) turn the
// heading (0, 1) to (sin a, cos a), from +y towards +x — clockwise here, where y points up.
//
// What it shows, left to right:
//   1. A compass rose: the heading (0, 1) turned by rotateDeg(0), rotateDeg(45), … rotateDeg(315).
//      An arrow carries one dot per 45° (none at 0°, two at 90°, pointing +x), and the arc inside
//      runs clockwise from 0° to 90° as the angle grows: Arc(r, a) bends the way rotate(a) turns.
//   2. The shipped tools' idiom for aligning a frame with a stroke:
//      rotateDeg(Math.atan2(dir.x, dir.y) * 180 / Math.PI) — x before y, "since for us 0 degrees
//      is along the y axis". The arrows sit on a grey loop drawn anticlockwise and point along it,
//      in all four quadrants of direction.
//   3. A turtle walk as the shipped building tool walks: a wall along the heading, then
//      rotateDeg(-90) — a left turn — and on along the new heading, each wall shorter, so the
//      walk winds anticlockwise into the middle. The red arrow is the last heading, drawn with
//      RenderAPI.rotate instead of a frame: the two agree.
//
// Run: deco run scriptals/api/rotation.js --size 900x300 -o rotation.svg

Engine.setSceneBBox(0, 30, 0, 10)

// An arrow from the frame's origin along its heading, `length` long.
function arrow(api, frame, length) {
  api.pushMatrix()
  api.setFrame(frame)
  api.Line(0, 0, 0, length)
  api.Polygon([new Vector2(-0.22, length - 0.5), new Vector2(0.22, length - 0.5), new Vector2(0, length)])
  api.popMatrix()
}

function Page() {}
Page.prototype.produce = function () { return kDontCallAgain }
Page.prototype.render = function (api) {
  api.lineWidth(2)

  // 1. The compass rose around (5, 5).
  for (var i = 0; i < 8; i++) {
    var heading = new Frame2()
    heading.setPosition(5, 5)
    heading.rotateDeg(45 * i)
    var hue = i / 8
    api.Color(kStrokeColor, 0.2 + 0.6 * hue, 0.25, 0.8 - 0.6 * hue)
    api.Color(kFillColor, 0.2 + 0.6 * hue, 0.25, 0.8 - 0.6 * hue)
    arrow(api, heading, 4)
    for (var k = 0; k < i; k++) api.Circle(heading.applyToPoint(0, 1.4 + 0.32 * k), 0.1)
  }
  var start = new Frame2()          // on the circle of radius 1 at 0°, heading along it (90°)
  start.setPosition(5, 6)
  start.rotateDeg(90)
  api.Color(kStrokeColor, 0.1, 0.1, 0.1)
  api.Color(kFillColor, 0.1, 0.1, 0.1)
  api.pushMatrix()
  api.setFrame(start)
  api.Arc(1, 90)                    // its centre on the right: (5, 5)
  api.popMatrix()
  var end = new Frame2(start)       // the arc's end, turned with it
  end.rotateDeg(90, new Vector2(5, 5))
  arrow(api, end, 0.5)

  // 2. Arrows aligned with a stroke by atan2(dir.x, dir.y).
  var loop = []
  for (var s = 0; s <= 48; s++) {
    var t = 2 * Math.PI * s / 48
    loop.push(new Vector2(15 + 3.6 * Math.cos(t), 5 + 3 * Math.sin(t) + 0.8 * Math.sin(2 * t)))
  }
  api.Color(kStrokeColor, 0.65, 0.65, 0.65)
  for (s = 1; s < loop.length; s++) api.Line(loop[s - 1], loop[s])
  api.Color(kStrokeColor, 0.1, 0.5, 0.3)
  api.Color(kFillColor, 0.1, 0.5, 0.3)
  for (s = 0; s < 48; s += 4) {
    var dir = loop[s + 1] - loop[s]
    var along = new Frame2()
    along.setPosition(loop[s])
    along.rotateDeg(Math.atan2(dir.x, dir.y) * 180 / Math.PI)
    arrow(api, along, 1.3)
  }

  // 3. The turtle walk: wall, rotateDeg(-90), wall … from the bottom right, heading up.
  var turtle = new Frame2()
  turtle.setPosition(28.5, 1)
  api.Color(kStrokeColor, 0.45, 0.3, 0.15)
  api.lineWidth(4)
  for (var wall = 8; wall >= 1; wall -= 0.9) {
    var from = turtle.position()
    turtle.advance(wall)
    api.Line(from, turtle.position())
    turtle.rotateDeg(-90)
  }
  // The last heading, placed with translate and rotate: atan2 of the heading gives the angle.
  var h = turtle.heading(), p = turtle.position()
  api.lineWidth(2)
  api.Color(kStrokeColor, 0.85, 0.15, 0.1)
  api.Color(kFillColor, 0.85, 0.15, 0.1)
  api.pushMatrix()
  api.translate(p.x, p.y)
  api.rotate(Math.atan2(h.x, h.y) * 180 / Math.PI)
  arrow(api, new Frame2(), 1.2)
  api.popMatrix()
}

Engine.addModule(new Page())
