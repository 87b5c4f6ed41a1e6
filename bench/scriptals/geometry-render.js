// bench/geometry: 100,000 modules, each drawing a leaf — two Béziers and a line — either by
// rendering one shared Geometry (useGeometry = true) or by the same three RenderAPI calls
// written out (deco run … --set useGeometry=false). One step.
var useGeometry = true
var leaf = new Geometry()
leaf.addBezier(new Vector2(0, -1), new Vector2(1, -0.3), new Vector2(0.6, 0.6), new Vector2(0, 1))
leaf.addBezier(new Vector2(0, 1), new Vector2(-0.6, 0.6), new Vector2(-1, -0.3), new Vector2(0, -1))
leaf.addLineStrip(new Vector2(0, -1), new Vector2(0, 1))

function Leaf(i) { this.i = i }
Leaf.prototype.produce = function () { return kDontCallAgain }
Leaf.prototype.render = function (api) {
  api.translate(this.i % 300, Math.floor(this.i / 300))
  if (useGeometry) return leaf.render(api)
  api.Bezier(new Vector2(0, -1), new Vector2(1, -0.3), new Vector2(0.6, 0.6), new Vector2(0, 1))
  api.Bezier(new Vector2(0, 1), new Vector2(-0.6, 0.6), new Vector2(-1, -0.3), new Vector2(0, -1))
  api.Line(new Vector2(0, -1), new Vector2(0, 1))
}
for (var i = 0; i < 100000; i++) Engine.addModule(new Leaf(i))
