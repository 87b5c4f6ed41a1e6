// brush-symbols.js — the replaceable symbols of the brush tools (included by
// scriptals/tools/*.js with Engine.evalFile("lib/brush-symbols.js")).
//
// A BrushSymbol is one drawn element of a tool (a flower, a leaf, a stamp). By default it is a
// drawing beside the tool in one or more layers — SVGs (svg/NAME-*.svg, in their own units, y
// down as SVG is), each tinted with a colour of the menu (a flower's petals and its heart) —;
// the studio's Symbols → Replace… swaps it for the user's drawing, which keeps its own colours.
// symbol.expose() registers it with Engine.exposeGeometry; the host then calls back
//   - with one argument (the path a stroke starts: the first exposed geometry is the obstacle):
//     ignored, a brush has no boundary;
//   - (newGeometry, 1, colour): the user's drawing replaces the symbol;
//   - (null, 0, colour): back to the default drawing, its first layer tinted with `colour`.
// symbol.draw(api, position, degrees, size[, atBase]) draws it upright (SVG's y down turned to
// the scene's y up), its larger side `size` scene units, turned by `degrees` (the Deco sign:
// positive turns +y towards +x), outlined 1 pixel wide, its bounding box centred on `position` — or, atBase, the middle
// of its bottom edge there (a leaf on its stem). symbol.drawBox(api, centre, width, height[,
// colour]) stretches it over a box instead (a window), the default drawing tinted with `colour`
// when one is given.

// layers: [[file, colour (Vector3)], …], drawn in that order.
function BrushSymbol(label, layers) {
  this.label = label
  this.replaced = false
  this.setDefault(layers)
}

// A new default drawing (a tool's type changed); the user's replacement, if any, stays.
BrushSymbol.prototype.setDefault = function (layers) {
  this.layers = layers.map(function (layer) { return { original: Engine.loadGeometry(layer[0]), colour: layer[1] } })
  this.original = this.layers[0].original
  if (!this.replaced) this.tint(0, layers[0][1])
}

// Layer `index` of the default drawing in `colour` (a Vector3): filled with it, outlined in a
// darker shade.
BrushSymbol.prototype.tint = function (index, colour) {
  this.layers[index].colour = colour
  this.tinted = {}
  if (this.replaced) return
  this.parts = this.tintedParts(colour, index)
  this.measure()
}

// The default drawing's layers, layer `index` in `colour` and the others in their own.
BrushSymbol.prototype.tintedParts = function (colour, index) {
  return this.layers.map(function (layer, i) {
    var g = new Geometry(layer.original), c = i === index ? colour : layer.colour
    g.setColor(kFillColor, c.x, c.y, c.z)
    g.setColor(kStrokeColor, 0.6 * c.x, 0.6 * c.y, 0.6 * c.z)
    return g
  })
}

BrushSymbol.prototype.measure = function () {
  var lo = null, hi = null
  this.parts.forEach(function (g) {
    var box = g.getValue(kGetBoundingBox)
    lo = lo === null ? box[0] : new Vector3(Math.min(lo.x, box[0].x), Math.min(lo.y, box[0].y), 0)
    hi = hi === null ? box[1] : new Vector3(Math.max(hi.x, box[1].x), Math.max(hi.y, box[1].y), 0)
  })
  this.centre = new Vector3((lo.x + hi.x) / 2, (lo.y + hi.y) / 2, 0)
  this.bottom = hi.y  // SVG's y down: the largest y is the bottom edge
  this.extent = Math.max(hi.x - lo.x, hi.y - lo.y, 1e-9)
  this.box = { width: Math.max(hi.x - lo.x, 1e-9), height: Math.max(hi.y - lo.y, 1e-9) }
}

BrushSymbol.prototype.expose = function () {
  var symbol = this
  Engine.exposeGeometry(this.label, function (geometry, changeType, colour) {
    if (changeType === undefined) return  // a stroke's start path: not a symbol change
    symbol.replaced = changeType === 1
    if (symbol.replaced) {
      symbol.parts = [geometry]
      symbol.measure()
    } else {
      symbol.tint(0, colour)
    }
  }, this.original)
}

BrushSymbol.prototype.drawBox = function (api, centre, width, height, colour) {
  var parts = this.parts
  if (colour !== undefined && !this.replaced) {
    var key = colour.x + "," + colour.y + "," + colour.z
    if (!this.tinted[key]) this.tinted[key] = this.tintedParts(colour, 0)
    parts = this.tinted[key]
  }
  var box = this.box
  api.lineWidth(1)
  api.pushMatrix()
  api.translate(centre.x, centre.y, 0)
  api.scale(width / box.width, -height / box.height)
  api.translateRel(-this.centre.x, -this.centre.y, 0)
  parts.forEach(function (g) { g.render(api) })
  api.popMatrix()
}

BrushSymbol.prototype.draw = function (api, position, degrees, size, atBase) {
  var s = size / this.extent
  api.lineWidth(1)  // outlines one pixel wide, whatever the tool drew before
  api.pushMatrix()
  api.translate(position.x, position.y, 0)
  api.rotate(degrees)
  api.scale(s, -s)
  api.translateRel(-this.centre.x, atBase ? -this.bottom : -this.centre.y, 0)
  this.parts.forEach(function (g) { g.render(api) })
  api.popMatrix()
}

// A module that draws `symbol` once where it was placed (symbol.draw's arguments): a stamp, a
// leaf, a flower. Kept as saved render calls, so a later replacement of the symbol changes only
// what is drawn after it.
function PlacedSymbol(symbol, position, degrees, size, atBase) {
  this.symbol = symbol
  this.p = position
  this.degrees = degrees
  this.size = size
  this.atBase = atBase
}
PlacedSymbol.prototype.render = function (api) {
  this.symbol.draw(api, this.p, this.degrees, this.size, this.atBase)
  return kDontCallAgain
}
