// renderapi-transforms.js — the RenderAPI's current transform (paper Appendix D,
// docs/scriptal-api.md "RenderAPI additions"). Three drawings, one module each:
//   1. Steps (top left): both rows start rotated by 30°; the upper row steps with
//      translate(1.3, 0), which moves along the axes of the parent (the scene: the row stays
//      horizontal), the lower row with translateRel(1.3, 0), which moves along the current,
//      rotated axes (the row climbs at 30°).
//   2. Tree (bottom left): a recursive tree; pushMatrix saves the transform at a fork and
//      popMatrix returns to it, rotate turns, scale(s) shrinks everything drawn after it, and
//      translateRel(0, 1) moves the turtle to the end of the branch just drawn.
//   3. Whirl (right): nested squares, each turned by 7° and scaled about the centre so that its
//      corners touch the sides of the one before;
//      setFrame(frame) places the whirl (it multiplies the frame onto the current transform),
//      getFrame() reads the current transform back, whose applyToPoint gives a square's corner
//      in scene coordinates; after loadIdentity() (back to plain scene coordinates) a curve is
//      drawn through those corners.
//
// Run: deco run scriptals/api/renderapi-transforms.js -o renderapi-transforms.png

function square(api, half) {
  api.Polygon([new Vector2(-half, -half), new Vector2(half, -half), new Vector2(half, half), new Vector2(-half, half)])
}

// 1. translate versus translateRel.
function Steps() {}
Steps.prototype.render = function (api) {
  var rows = [{ y: 7.5, rel: false, r: 0.2, g: 0.4, b: 0.8 }, { y: 4, rel: true, r: 0.85, g: 0.35, b: 0.1 }]
  api.lineWidth(1.5)
  for (var k = 0; k < rows.length; k++) {
    var row = rows[k]
    api.pushMatrix()
    api.translate(-7, row.y)
    api.rotate(-30)
    api.Color(kStrokeColor, row.r * 0.6, row.g * 0.6, row.b * 0.6)
    api.Color(kFillColor, row.r, row.g, row.b, 0.6)
    for (var i = 0; i < 5; i++) {
      square(api, 0.45)
      api.Line(0, 0, 0, 0.45)               // the rotated heading
      if (row.rel) api.translateRel(1.3, 0)
      else api.translate(1.3, 0)
    }
    api.popMatrix()
  }
}

// 2. A tree by recursion: push, draw, recurse, pop.
function Tree() {}
function branch(api, depth) {
  api.lineWidth(depth * 1.2)
  api.Line()                                // (0,0)–(0,1) in the current transform
  if (depth == 0) return
  api.translateRel(0, 1)
  var turns = [28, -22]
  for (var i = 0; i < turns.length; i++) {
    api.pushMatrix()
    api.rotate(turns[i])
    api.scale(0.72)
    branch(api, depth - 1)
    api.popMatrix()
  }
}
Tree.prototype.render = function (api) {
  api.pushMatrix()
  api.translate(-3.6, -7.5)
  api.scale(2.1)
  api.Color(kStrokeColor, 0.35, 0.25, 0.15)
  branch(api, 8)
  api.popMatrix()
}

// 3. The whirl: setFrame, scale, rotate, getFrame, loadIdentity.
function Whirl() {}
Whirl.prototype.render = function (api) {
  var place = new Frame2()
  place.setPosition(6, 0)
  place.rotateDeg(-10)
  var corners = []
  api.pushMatrix()
  api.setFrame(place)
  api.Color(kStrokeColor, 0.2, 0.45, 0.35)
  api.lineWidth(1)
  var turn = 7, shrink = 1 / (Math.cos(turn * Math.PI / 180) + Math.sin(turn * Math.PI / 180))
  for (var i = 0; i < 40; i++) {
    api.Color(kFillColor, 0.3 + i * 0.015, 0.75 - i * 0.01, 0.6, 0.35)
    square(api, 5)
    corners.push(api.getFrame().applyToPoint(5, 5))   // this square's corner, in the scene
    api.rotate(-turn)                                  // counter-clockwise
    api.scale(shrink)
  }
  api.loadIdentity()                                   // the scene's own coordinates
  api.Color(kStrokeColor, 0.8, 0.1, 0.3)
  api.lineWidth(2.5)
  for (i = 1; i < corners.length; i++) api.Line(corners[i - 1], corners[i])
  api.popMatrix()
}

Engine.addModule(new Steps())
Engine.addModule(new Tree())
Engine.addModule(new Whirl())
Engine.setSceneBBox(-8, 12, -8.5, 9.5)
