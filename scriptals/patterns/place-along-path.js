// place-along-path.js — Place Along Path: copies of the pattern placed at even distances along
// the selected paths (kpsSelectedPaths: deco fill --path FILE.svg, in the area's pixels), each
// turned to follow the path and set off to alternating sides of it. With no path selected it
// follows a wave across the middle of the area. Flash-style menu (Engine.makeMenu, owner `place`).
//
// What it shows: kpsSelectedPaths as Geometry, measured with getValue(kGetGeometryLength),
// getValue(kGetPointAlongGeometry, d) and getValue(kGetNormalAlongGeometry, d) (the normal is
// the tangent turned 90° counter-clockwise in y-up terms; in the y-down scene of a fill that is
// to the right of the direction of travel on screen); a Geometry built in the scriptal (a
// Bézier wave) when the host gives none; Math.random for the size jitter (deco fill --seed).
//
// Run: deco fill scriptals/patterns/place-along-path.js --pattern scriptals/patterns/leaf.png \
//        --size 600x300 -o path.png --path my-path.svg --set fSpacing=0.8

var place = {}
Engine.makeMenu(place, ["Place Along Path",
  ["fSpacing", 1, "Spacing (pattern sizes)", [0.1, 10], 2],
  ["fScale", 0.6, "Pattern scale", [0.05, 8], 2],
  ["fScaleJitter", 0.2, "Scale randomness", [0, 1], 2],
  ["fOffset", 0.3, "Distance from the path (pattern sizes)", [0, 4], 2],
  ["iAlternate", 1, "Alternate sides", [0, 1]],
  ["fAngle", 0, "Extra turn", [-180, 180], 0, "degrees"]])

var pattern = RenderAPI.getParameter(kpsPattern)
var size = pattern.getSize() * place.fScale
var paths = RenderAPI.getParameter(kpsSelectedPaths)
if (paths.length == 0) {
  // A wave across the middle of the area, as two Bézier arcs.
  var area = RenderAPI.getParameter(kpsSize)
  var wave = new Geometry()
  var y = area.y / 2, h = area.y / 3
  wave.addBezier(new Vector2(0, y), new Vector2(area.x / 4, y - h), new Vector2(area.x / 4, y + h), new Vector2(area.x / 2, y))
  wave.addBezier(new Vector2(area.x / 2, y), new Vector2(3 * area.x / 4, y - h), new Vector2(3 * area.x / 4, y + h), new Vector2(area.x, y))
  paths = [wave]
}

var step = Math.max(1, size.x * place.fSpacing)
for (var p = 0; p < paths.length; p++) {
  var length = paths[p].getValue(kGetGeometryLength)
  if (!length) continue
  var count = Math.max(1, Math.floor(length / step))
  for (var k = 0; k < count; k++) {
    var d = (k + 0.5) * length / count
    var point = paths[p].getValue(kGetPointAlongGeometry, d)
    var normal = paths[p].getValue(kGetNormalAlongGeometry, d)
    var side = place.iAlternate && k % 2 ? -1 : 1
    var offset = normal * (side * place.fOffset * size.y)
    RenderAPI.pushMatrix()
    RenderAPI.translate(point.x + offset.x, point.y + offset.y)
    // The Deco tools' atan2(x, y) turns the heading (0, 1) onto the normal, so that +x runs along
    // the tangent, the normal turned back by 90°: (n.y, -n.x).
    RenderAPI.rotate(Math.atan2(normal.x, normal.y) * 180 / Math.PI - place.fAngle - (side < 0 ? 180 : 0))
    RenderAPI.scale(place.fScale * (1 + place.fScaleJitter * (2 * Math.random() - 1)))
    pattern.render(RenderAPI)
    RenderAPI.popMatrix()
  }
}
