// picture-frame.js — Picture Frame: the pattern repeated around the border of the area, turned to
// run along each side, a larger copy in each corner, and an optional thin line inside the border
// drawn with vector primitives. Flash-style menu (Engine.makeMenu with the object `frame`).
//
// What it shows: vector primitives in a pattern fill (Polygon with Color(kStrokeColor …) and
// lineWidth, drawn into the same layer as the images), rotate(-90 · side) to walk the four sides
// of the y-down area clockwise (with y down, positive angles turn counter-clockwise on screen),
// the foreground colour (kpsForegroundColor) as the default line colour, and a colour item.
//
// Run: deco fill scriptals/patterns/picture-frame.js --pattern scriptals/patterns/flower.png \
//        --size 480x360 -o frame.png --set fMargin=30 --foreground "#203060"

var foreground = RenderAPI.getParameter(kpsForegroundColor)
var frame = {}
Engine.makeMenu(frame, ["Picture Frame",
  ["fMargin", 24, "Distance of the copies from the edge", [0, 500], 1, "pixels"],
  ["fScale", 1, "Pattern scale", [0.05, 8], 2],
  ["fSpacing", 1.1, "Spacing (pattern sizes)", [0.3, 10], 2],
  ["fCornerScale", 1.6, "Corner copies' scale", [0, 8], 2],
  ["iLine", 1, "Inner line", [0, 1]],
  ["fLineWidth", 2, "Inner line width", [0.1, 40], 1, "pixels"],
  ["vLineColor", new Vector3(foreground.r, foreground.g, foreground.b), "Inner line colour", [0, 1]]])

var pattern = RenderAPI.getParameter(kpsPattern)
var size = pattern.getParameter(kpsSize) * frame.fScale
var area = RenderAPI.getParameter(kpsSize)
var m = frame.fMargin + Math.max(size.x, size.y) / 2     // the copies' centre line
var step = Math.max(1, size.x * frame.fSpacing)

// The sides clockwise from the top-left corner: start, direction, length.
var sides = [[m, m, 0, area.x - 2 * m], [area.x - m, m, -90, area.y - 2 * m],
             [area.x - m, area.y - m, -180, area.x - 2 * m], [m, area.y - m, -270, area.y - 2 * m]]
for (var s = 0; s < 4; s++) {
  var side = sides[s]
  var count = Math.max(0, Math.floor(side[3] / step) - 1)
  var gap = side[3] / (count + 1)                         // spread evenly between the corners
  RenderAPI.pushMatrix()
  RenderAPI.translate(side[0], side[1])
  RenderAPI.rotate(side[2])
  for (var k = 1; k <= count; k++) {
    RenderAPI.pushMatrix()
    RenderAPI.translateRel(k * gap, 0)
    RenderAPI.scale(frame.fScale)
    pattern.render(RenderAPI)
    RenderAPI.popMatrix()
  }
  if (frame.fCornerScale > 0) {
    RenderAPI.rotate(-45)
    RenderAPI.scale(frame.fScale * frame.fCornerScale)
    pattern.render(RenderAPI)
  }
  RenderAPI.popMatrix()
}

if (frame.iLine) {
  var inset = m + Math.max(size.x, size.y) * 0.75
  var c = frame.vLineColor
  RenderAPI.Color(kStrokeColor, c.x, c.y, c.z)
  RenderAPI.Color(kFillColor, 0, 0, 0, 0)
  RenderAPI.lineWidth(frame.fLineWidth)
  RenderAPI.Polygon([new Vector2(inset, inset), new Vector2(area.x - inset, inset),
                     new Vector2(area.x - inset, area.y - inset), new Vector2(inset, area.y - inset)])
}
