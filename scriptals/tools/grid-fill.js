// grid-fill.js — Grid Fill: a click into a shape fills it with rows of tiles (bricks, tiles,
// floorboards) of up to four symbols (after Flash's Grid Fill, which built the wall of the
// paper's Figure 13; our own code and art).
//
// Click into a shape: it becomes the Collision environment's boundary region and its box is
// laid with tiles, a row a step; a click that hits no shape fills the stage
// (RenderAPI.getParameter(kUpdatedBoundingBox), the scene window stretched to the view). Each
// click is an undo step.
//
// - The layout (menu drop-down): Basic grid (rows and columns), Brick pattern (every other row
//   shifted by half a tile), Tile pattern (a basket weave: square cells of tiles side by side,
//   each cell a quarter turn from its neighbours) and Floor pattern (rows of boards shifted by
//   a random length).
// - The tiles are the symbols Tile 1 … Tile 4 (Engine.exposeGeometry; svg/grid-fill-brick.svg
//   by default, each recoloured by its menu colour); tiles 2–4 are optional (the Symbols
//   panel's checkbox); the enabled ones alternate in the grid and the tile pattern and are
//   mixed at random in the brick and floor patterns.
// - Edges (menu drop-down): "Whole tiles inside" keeps a tile only when its whole box lies in
//   the shape (the box tested against the boundary, kDontAddGeometry); "Tiles over the edge"
//   keeps every tile whose middle lies in the shape, so the tiles cover it to its edge and
//   overhang it (the RenderAPI has no clipping).
// Random choices come from the engine's generator: the same clicks give the same picture.
//
// Menu (Engine.makeMenu "GridFill"): layout, tile colours, horizontal and vertical spacing,
// pattern scale, tile rotation, edges. The scene is the shapes' page (scriptals/shapes/: 1920 ×
// 1080 user units, y down).
//
// Interactive: deco studio, open tools/grid-fill.js and click into the shape (or beside it).
// Headless:
//   deco run scriptals/tools/grid-fill.js --boundary scriptals/shapes/blob.svg \
//     --events scriptals/tools/events/grid-fill.json -o wall.svg

Engine.evalFile("lib/symbol.js")
Engine.evalFile("lib/fill-stage.js")  // the shapes' page, y down; `shape`: the shape clicked into

var kLayouts = ["Basic grid", "Brick pattern", "Tile pattern", "Floor pattern"]
var kEdges = ["Whole tiles inside", "Tiles over the edge"]
var kTileSize = 48   // a tile's longer side at pattern scale 100 %

function GridFill() {}

Engine.makeMenu("GridFill", ["Grid Fill",
  ["iLayout", 2, "Grid layout:", kLayouts],
  ["vColor1", new Vector3(0.71, 0.33, 0.24), "Tile 1 colour:", [0, 1]],
  ["vColor2", new Vector3(0.62, 0.27, 0.2), "Tile 2 colour:", [0, 1]],
  ["vColor3", new Vector3(0.78, 0.45, 0.3), "Tile 3 colour:", [0, 1]],
  ["vColor4", new Vector3(0.55, 0.3, 0.26), "Tile 4 colour:", [0, 1]],
  ["sdiv", "divider", " ", [0, 0]],
  ["fHorizontalSpacing", 4, "Horizontal spacing:", [-20, 100], 1, "px"],
  ["fVerticalSpacing", 4, "Vertical spacing:", [-20, 100], 1, "px"],
  ["fPatternScale", 100, "Pattern scale:", [20, 500], 0, "%"],
  ["fRotation", 0, "Tile rotation:", [-180, 180], 0, "°"],
  ["iEdges", 1, "Edges:", kEdges]])


// The tiles, exposed after the shape to fill (lib/fill-stage.js).
var tiles = [], tileOn = [true, true, true, true]
for (var t = 0; t < 4; t++) tiles.push(new ToolSymbol("Tile " + (t + 1), "svg/grid-fill-brick.svg", GridFill["vColor" + (t + 1)], "centre"))
tiles[0].expose(function (s) { GridFill.vColor1 = s.colour })
tiles[1].expose(function (s) { GridFill.vColor2 = s.colour }, "enableTile2")
tiles[2].expose(function (s) { GridFill.vColor3 = s.colour }, "enableTile3")
tiles[3].expose(function (s) { GridFill.vColor4 = s.colour }, "enableTile4")
function enableTile2(on) { tileOn[1] = on }
function enableTile3(on) { tileOn[2] = on }
function enableTile4(on) { tileOn[3] = on }

GridFill.variableUpdated = function (name) {
  var m = /^vColor([1-4])$/.exec(name)
  if (m) tiles[m[1] - 1].setColour(GridFill[name])
}

function between(lo, hi) { return lo + (hi - lo) * Math.random() }

// --- a fill: a row of tiles a step over the box ---

function Filler(box, inShape) {
  var k = GridFill.fPatternScale / 100
  this.layout = kLayouts[GridFill.iLayout - 1]
  this.symbols = []
  for (var i = 0; i < 4; i++) if (tileOn[i]) this.symbols.push(tiles[i])
  if (this.symbols.length === 0) this.symbols.push(tiles[0])
  var first = this.symbols[0]
  this.size = kTileSize * k
  // A cell: the first tile's box and the spacing; the tile pattern's cells are square.
  var w = first.width * this.size, h = first.height * this.size
  this.width = Math.max(w, h)
  this.height = Math.min(w, h)
  if (this.layout == "Tile pattern") w = h = this.width
  this.cellWidth = w + GridFill.fHorizontalSpacing * k
  this.cellHeight = h + GridFill.fVerticalSpacing * k
  if (!(this.cellWidth > 1 && this.cellHeight > 1)) Engine.error("grid-fill.js: the spacing leaves no room for the tiles")
  this.box = box
  this.inShape = inShape
  this.whole = kEdges[GridFill.iEdges - 1] == "Whole tiles inside"
  this.rotation = GridFill.fRotation
  this.regular = this.layout == "Basic grid" || this.layout == "Tile pattern"  // else bricks and boards at random
  this.row = 0
  this.count = 0
}

// The offset of a row along x, in cells.
Filler.prototype.shift = function (row) {
  if (this.layout == "Brick pattern") return row % 2 ? 0.5 : 0
  if (this.layout == "Floor pattern") return between(0, 1)
  return 0
}

Filler.prototype.produce = function (engine) {
  var y = this.box[0].y + (this.row + 0.5) * this.cellHeight
  if (y - this.cellHeight / 2 > this.box[1].y) return kDontCallAgain
  var x0 = this.box[0].x - this.shift(this.row) * this.cellWidth + this.cellWidth / 2
  for (var x = x0, column = 0; x - this.cellWidth / 2 < this.box[1].x; x += this.cellWidth, column++) {
    var symbol = this.symbols[this.regular ? (column + this.row) % this.symbols.length
                                           : Math.floor(between(0, this.symbols.length))]
    if (this.layout != "Tile pattern") {
      this.place(engine, new Tile(new Vector2(x, y), this.rotation, symbol, this.size))
      continue
    }
    // A square cell of tiles side by side, a quarter turn from its neighbours' (a basket weave).
    var across = (column + this.row) % 2, per = Math.max(1, Math.floor(this.width / this.height))
    for (var i = 0; i < per; i++) {
      var d = (i - (per - 1) / 2) * (this.cellWidth / per)
      this.place(engine, new Tile(new Vector2(x + (across ? d : 0), y + (across ? 0 : d)), this.rotation + 90 * across, symbol, this.size))
    }
  }
  this.row++
  return kCallAgain
}

Filler.prototype.place = function (engine, tile) {
  if (this.inShape && !this.fits(tile)) return
  engine.addModule(tile)
  this.count++
}

// Whether the tile lies in the shape: its whole box, or its middle, inside the boundary.
Filler.prototype.fits = function (tile) {
  EnvironmentCollision.pushMatrix()
  EnvironmentCollision.setFrame(tile.frame)
  if (this.whole) EnvironmentCollision.Polygon(tile.symbol.box(tile.size))
  else EnvironmentCollision.Point(new Vector2(0, 0))
  EnvironmentCollision.popMatrix()
  return !EnvironmentCollision.collides(this, ["boundary"], kDontAddGeometry)
}

// --- a tile: its symbol upright (turned by `turn` degrees) at the cell's middle ---

function Tile(at, turn, symbol, size) {
  this.frame = new Frame2()
  this.frame.setPosition(at.x, at.y, 0)
  this.frame.setHeading(new Vector2(0, -1))  // the art's top up the page
  this.frame.rotateDeg(turn)
  this.symbol = symbol
  this.size = size
}

Tile.prototype.render = function (api) {
  this.symbol.draw(api, this.size)
  return kDontCallAgain
}

Engine.setInitialObject({
  produce: function (engine) {
    EnvironmentCollision.reset()
    var box
    if (shape !== null) {
      EnvironmentCollision.setBoundary(shape)
      box = shape.getValue(kGetBoundingBox)
    } else {
      box = RenderAPI.getParameter(kUpdatedBoundingBox)
    }
    engine.addModule(new Filler(box, shape !== null))
  }
})
