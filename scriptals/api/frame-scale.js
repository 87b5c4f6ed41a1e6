// frame-scale.js — three host measures the shipped tools use: Frame2.scale(sx, sy), and the
// stage measures RenderAPI.getParameter("BBoxScale") and getParameter(kUpdatedBoundingBox).
//
// What it shows:
//   - kUpdatedBoundingBox: [min, max] (Vector3s) of the scene window (here 0…20 × 0…10)
//     stretched to the stage's aspect ratio. Run at --size 800x600 the stage is taller than the
//     window, so the box reaches above and below it; grey tiles are laid over the whole box, as
//     the grid fill lays its tiles, and the scene window is outlined in black;
//   - "BBoxScale": scene units per stage pixel, per axis (a Vector3; x and y are equal, since
//     the window is fitted uniformly). The stage is the output image of `deco run` (its --size,
//     else 800 pixels on the longer side). The blue dots are 12 stage pixels across, whatever the
//     scene's units: 6 * scale.x units of radius;
//   - Frame2.scale(sx, sy) multiplies the frame's axes — the right axis by sx, the heading by
//     sy — so the arrow the frame places is stretched in the frame's own coordinates, and later
//     translations are scaled too. The arrows, left to right: scale(1, 1), scale(2, 1),
//     scale(1, 2), scale(0.5, 0.5), and scale(1.5, 0.75) applied twice (scales multiply).
//
// Run: deco run scriptals/api/frame-scale.js --size 800x600 -o frame-scale.svg

Engine.setSceneBBox(0, 20, 0, 10)

var arrow = new Geometry()
arrow.setColor(kStrokeColor, 0, 0, 0, 0)
arrow.setColor(kFillColor, 0.85, 0.35, 0.1)
arrow.addPolygon([new Vector2(-0.3, -0.8), new Vector2(0.3, -0.8), new Vector2(0.3, 0.2), new Vector2(0.7, 0.2),
                  new Vector2(0, 0.9), new Vector2(-0.7, 0.2), new Vector2(-0.3, 0.2)])

function Picture() {}
Picture.prototype.produce = function () { return kDontCallAgain }
Picture.prototype.render = function (api) {
  var box = api.getParameter(kUpdatedBoundingBox), scale = api.getParameter("BBoxScale")
  // Tiles of 1 × 1 unit over the stretched box.
  api.Color(kStrokeColor, 1, 1, 1)
  api.Color(kFillColor, 0.88, 0.88, 0.88)
  for (var x = Math.floor(box[0].x); x < box[1].x; x++)
    for (var y = Math.floor(box[0].y); y < box[1].y; y++)
      if (((x + y) % 2 + 2) % 2 === 0) api.Polygon([new Vector2(x, y), new Vector2(x + 1, y), new Vector2(x + 1, y + 1), new Vector2(x, y + 1)])
  // The scene window.
  api.Color(kStrokeColor, 0, 0, 0)
  api.Color(kFillColor, 0, 0, 0, 0)
  api.Polygon([new Vector2(0, 0), new Vector2(20, 0), new Vector2(20, 10), new Vector2(0, 10)])
  // Dots of 12 stage pixels at the stretched box's corners and at the window's corners.
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.Color(kFillColor, 0.15, 0.4, 0.85)
  var corners = [box[0], box[1], new Vector2(box[0].x, box[1].y), new Vector2(box[1].x, box[0].y),
                 new Vector2(0, 0), new Vector2(20, 10), new Vector2(0, 10), new Vector2(20, 0)]
  corners.forEach(function (c) {
    api.pushMatrix()
    api.translate(c.x, c.y)
    api.Circle(6 * scale.x)
    api.popMatrix()
  })
  // The arrows: one frame each, scaled.
  var scales = [[1, 1], [2, 1], [1, 2], [0.5, 0.5], [1.5, 0.75, 2]]
  scales.forEach(function (s, i) {
    var f = new Frame2()
    f.setPosition(new Vector2(2 + 3.7 * i, 5))
    f.scale(s[0], s[1])
    if (s[2]) f.scale(s[0], s[1])
    api.pushMatrix()
    api.setFrame(f)
    arrow.render(api)
    api.popMatrix()
  })
}

Engine.addModule(new Picture())
