// lib/ribbon.js — a polyline drawn as a filled band of varying width, in scene units (shared by
// tree-brush.js, flame-brush.js and lightning-brush.js; included with Engine.evalFile).
//
// RenderAPI.lineWidth is in output pixels, so a trunk or a bolt drawn with lines would keep its
// width at any zoom and could not taper. ribbon(api, points, halfWidths) draws instead one
// polygon round the centre line `points` ([x, y] pairs): at each point the band reaches
// halfWidths[i] to either side, across the direction of the line there. Colours are the
// caller's (api.Color before the call). turn(d, degrees) turns a direction [x, y] the way
// Frame2.rotateDeg does (from +y towards +x), for the tools that grow such polylines.

function ribbonOutline(points, halfWidths) {
  var n = points.length, left = [], right = []
  for (var i = 0; i < n; i++) {
    var a = points[Math.max(0, i - 1)], b = points[Math.min(n - 1, i + 1)]
    var dx = b[0] - a[0], dy = b[1] - a[1], d = Math.sqrt(dx * dx + dy * dy) || 1
    var nx = -dy / d * halfWidths[i], ny = dx / d * halfWidths[i]
    left.push(new Vector2(points[i][0] + nx, points[i][1] + ny))
    right.push(new Vector2(points[i][0] - nx, points[i][1] - ny))
  }
  return left.concat(right.reverse())
}

function ribbon(api, points, halfWidths) {
  if (points.length < 2) return
  api.Polygon(ribbonOutline(points, halfWidths))
}

function turn(d, degrees) {
  var a = degrees * Math.PI / 180, c = Math.cos(a), s = Math.sin(a)
  return [d[0] * c + d[1] * s, -d[0] * s + d[1] * c]
}
