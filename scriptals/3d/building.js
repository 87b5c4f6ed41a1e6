// building.js — a building grown by CGA shape rules (Müller et al. 2006, paper Section 9.1.4):
// every rule is a Deco module whose produce replaces it by its successors, on the shapes of
// lib/cga-shape.js (Listing 4's BoxShape with Subdiv and Comp, and Face).
//
//   Lot      → the ground, and a Mass box as big as the whole building;
//   Mass     → Subdiv along y: it keeps one storey, which becomes a Floor, and the rest above
//              is a new Mass (Subdiv makes the remainder a shape of the box's own kind), so the
//              building grows a storey a step; the top storey also gives the Roof;
//   Floor    → Comp: its four side faces, each a Facade; the floor draws its ledge (a cornice on
//              the top storey);
//   Facade   → repeat along its width into tiles of about kTileWidth: Tiles, one of them a door
//              tile in the middle of the ground floor's street side;
//   Tile     → split across its height and width into the wall around an opening, and a Window
//              (or a Door) in the opening;
//   Window   → a recess in the wall with glass at its back, a frame and glazing bars in the
//              chosen style, a sill; shutters beside it in the "Shutters" style;
//   Door     → a deeper recess with a panelled door, a step and a canopy;
//   Roof     → a hipped roof with eaves, the ridge along the longer side.
//
// The menu (Flash style, paper Section 8.1; `--set NAME=VALUE` too): floors, width and depth of
// the lot in metres, the window style and a seed. The seed picks the colours of the walls, the
// roof and the shutters and which windows are lit (their glass glows); the same seed gives the
// same building. Changing a value from the studio's menu grows the building again. Each shape
// draws itself until its rule has replaced it (the Mass as a block, a Facade as a wall), so the
// building can be watched growing step by step.
//
// Run: deco run scriptals/3d/building.js -o building.png               (shaded)
//      deco run scriptals/3d/building.js --set iFloors=8 --set iWindowStyle=3 -o tall.png
//      deco run scriptals/3d/building.js -o building.gltf                (or .obj)
//      deco run scriptals/3d/building.js --steps 3 -o growing.png        (three storeys so far)

Engine.evalFile("lib/cga-shape.js")

var kGroundFloorHeight = 3.8, kFloorHeight = 3.1, kTileWidth = 2.6

function Lot() {}
Lot.iFloors = 5
Lot.fWidth = 14
Lot.fDepth = 9
Lot.iWindowStyle = 1
Lot.iSeed = 1

Engine.makeMenu(
  "Lot", ["Building",
    ["iFloors", Lot.iFloors, "Floors:", [1, 12]],
    ["fWidth", Lot.fWidth, "Width:", [5, 40], 1, "m"],
    ["fDepth", Lot.fDepth, "Depth:", [5, 30], 1, "m"],
    ["iWindowStyle", Lot.iWindowStyle, "Windows:", ["Sash", "Cross", "Shutters"]],
    ["iSeed", Lot.iSeed, "Seed:", [1, 999]]])

Lot.variableUpdated = function () {
  Engine.clearModules()
  plant()
}

// ---- Materials and lights -------------------------------------------------------------------

// A material of one colour (ambient and diffuse), optionally shiny and glowing.
function material(colour, specular, shininess, emission) {
  var m = new Material().setAmbient(colour).setDiffuse(colour)
  if (specular) m.setSpecular(specular).setShininess(shininess)
  return emission ? m.setEmission(emission) : m
}
var kWalls = [[0.86, 0.7, 0.48], [0.66, 0.3, 0.22], [0.78, 0.78, 0.74], [0.9, 0.84, 0.7], [0.55, 0.62, 0.68]]
var kRoofs = [[0.3, 0.33, 0.4], [0.62, 0.28, 0.18], [0.36, 0.3, 0.27]]
var kShutters = [[0.2, 0.42, 0.3], [0.2, 0.3, 0.5], [0.55, 0.2, 0.18]]
var trim = material([0.93, 0.92, 0.88])
var glass = material([0.12, 0.18, 0.24], [0.9, 0.95, 1], 90)
var litGlass = material([0.9, 0.75, 0.4], [0.9, 0.9, 0.8], 60, [0.75, 0.55, 0.22])
var wood = material([0.35, 0.2, 0.12], [0.2, 0.15, 0.1], 20)
var paving = material([0.6, 0.6, 0.58])
var lawn = material([0.35, 0.55, 0.28])
var wall, roofing, shutter  // chosen by the seed in plant()

var sun = new Light()
sun.setDirection(-0.45, -0.8, -0.55)
sun.setAmbient([0.28, 0.28, 0.32])
sun.setDiffuse([1, 0.96, 0.88])
sun.setSpecular([1, 1, 1])
var sky = new Light()
sky.setDirection(0.6, -0.3, 0.7)
sky.setDiffuse([0.3, 0.34, 0.42])

function use(api, m) {
  api.Color(kStrokeColor, 0, 0, 0, 0)
  api.setMaterial(kFrontAndBack, m)
}

function pick(list) {
  return list[Math.floor(Math.random() * list.length)]
}

// ---- The rules ------------------------------------------------------------------------------

// Lot → the ground and the Mass.
Lot.prototype.produce = function () {
  var w = Lot.fWidth, d = Lot.fDepth, h = kGroundFloorHeight + (Lot.iFloors - 1) * kFloorHeight
  Engine.addModule(new Mass(new Vector3(-w / 2, 0, -d / 2), new Vector3(w, h, d)))
  return kDontCallAgain
}
Lot.prototype.render = function (api) {
  var w = Lot.fWidth, d = Lot.fDepth
  use(api, lawn)
  new Face(new Vector3(-w / 2 - 3, -0.02, -d / 2 - 3), new Vector3(w + 6, 0, d + 6)).render(api)
  use(api, paving)
  new BoxShape(new Vector3(-w / 2 - 1.5, -0.02, -d / 2 - 1.5), new Vector3(w + 3, 0.1, d + 3)).renderSolid(api)
}

// Mass → a Floor (the bottom storey) and the Mass above it; the top storey gives the Roof too.
function Mass(pos, size) {
  BoxShape.call(this, pos, size)
  this.floor = 0
}
Mass.prototype = Object.create(BoxShape.prototype)
Mass.prototype.constructor = Mass
Mass.prototype.produce = function () {
  var h = this.floor == 0 ? kGroundFloorHeight : kFloorHeight
  if (this.size.y > h + 1e-6) {
    var rest = this.Subdiv(new Vector3(0, h, 0))
    rest.floor = this.floor + 1
  } else {
    Engine.addModule(new Roof(this.top()))
  }
  Engine.addModule(new Floor(this.pos, this.size, this.floor, !(this.size.y > h + 1e-6)))
  Engine.removeModule(this)
  return kDontCallAgain
}
Mass.prototype.render = function (api) {
  use(api, wall)
  this.renderSolid(api)
}

// Floor → four Facades; it draws the ledge along its top (and its walls, until the facades do).
function Floor(pos, size, floor, isTop) {
  BoxShape.call(this, pos, size)
  this.floor = floor
  this.isTop = isTop
}
Floor.prototype = Object.create(BoxShape.prototype)
Floor.prototype.constructor = Floor
Floor.prototype.produce = function () {
  var sides = this.Comp()
  for (var i = 0; i < 4; i++) Engine.addModule(new Facade(sides[i], this.floor, i))
  this.hasFacades = true
  return kDontCallAgain
}
Floor.prototype.render = function (api) {
  if (!this.hasFacades) Mass.prototype.render.call(this, api)
  var out = this.isTop ? 0.3 : 0.1, thick = this.isTop ? 0.45 : 0.18
  use(api, trim)
  new BoxShape(this.pos + new Vector3(-out, this.size.y - thick, -out),
               new Vector3(this.size.x + 2 * out, thick, this.size.z + 2 * out)).renderSolid(api)
}

// Facade → Tiles. The street side, with the door, is Comp's third face (side 2), the one that
// faces +z, towards the default three-quarter view.
function Facade(face, floor, side) {
  this.face = face
  this.floor = floor
  this.side = side
}
Facade.prototype.produce = function () {
  var tiles = this.face.repeat("u", kTileWidth), door = this.floor == 0 && this.side == 2 ? tiles.length >> 1 : -1
  for (var j = 0; j < tiles.length; j++) Engine.addModule(new Tile(tiles[j], this.floor, j == door))
  Engine.removeModule(this)
  return kDontCallAgain
}
Facade.prototype.render = function (api) {
  use(api, wall)
  this.face.render(api)
}

// Tile → the wall around an opening, and a Window or a Door in it.
function Tile(face, floor, isDoor) {
  this.face = face
  this.floor = floor
  this.isDoor = isDoor
}
Tile.prototype.produce = function () {
  var w = this.face.width(), ground = this.floor == 0
  var openingWidth = Math.min(this.isDoor ? 1.5 : ground ? 1.4 : 1.1, 0.6 * w)
  var below = ground ? 0.9 : 0.95, height = this.isDoor ? 2.7 : ground ? 2.1 : 1.65
  // Rows: under the opening (not for a door), the opening's row, above it; the opening's row
  // splits into wall, opening, wall.
  var rows = this.face.split("v", this.isDoor ? [height] : [below, height]), row = this.isDoor ? 0 : 1
  var cols = rows[row].split("u", [(w - openingWidth) / 2, openingWidth])
  this.walls = [cols[0], cols[2]]
  for (var i = 0; i < rows.length; i++) if (i != row) this.walls.push(rows[i])
  Engine.addModule(this.isDoor ? new Door(cols[1]) : new Window(cols[1], cols[0].width(), Math.random() < 0.3))
  return kDontCallAgain
}
Tile.prototype.render = function (api) {
  use(api, wall)
  if (!this.walls) return this.face.render(api)
  for (var i = 0; i < this.walls.length; i++) this.walls[i].render(api)
}

// Window: the recess, the glass at its back, frame and bars, the sill, shutters (as wide as
// half the opening, or the wall beside it, `margin`, allows).
function Window(face, margin, lit) {
  this.face = face
  this.margin = margin
  this.lit = lit
}
Window.prototype.render = function (api) {
  var recess = this.face.extrude(-0.22), pane = recess.cap, w = pane.width(), h = pane.height()
  use(api, wall)
  for (var i = 0; i < 4; i++) recess.sides[i].render(api)
  use(api, this.lit ? litGlass : glass)
  pane.render(api)
  use(api, trim)
  var t = 0.07, bars = [pane.split("v", [t])[0], pane.split("v", [h - t])[1], pane.split("u", [t])[0], pane.split("u", [w - t])[1]]
  var style = Lot.iWindowStyle
  bars.push(pane.split("v", [(style == 2 ? 0.62 : 0.5) * h - t / 2, t])[1])   // the transom
  if (style == 2) bars.push(pane.split("u", [w / 2 - t / 2, t])[1])         // the mullion
  for (var i = 0; i < bars.length; i++) bars[i].renderExtruded(api, 0.05)
  // The sill: a slab under the opening, a little wider, standing out of the wall.
  var f = this.face, uUnit = f.u * (1 / f.width()), vUnit = f.v * (1 / f.height())
  Face.span(f.pos - uUnit * 0.1 - vUnit * 0.1, f.u + uUnit * 0.2, vUnit * 0.1).renderExtruded(api, 0.14)
  if (style != 3) return
  // Shutters, open against the wall on either side.
  use(api, shutter)
  var half = uUnit * Math.min(f.width() / 2, this.margin - 0.05)
  Face.span(f.pos - half, half, f.v).offset(0.02).renderExtruded(api, 0.04)
  Face.span(f.pos + f.u, half, f.v).offset(0.02).renderExtruded(api, 0.04)
}

// Door: a deep recess, a panelled door, a step and a canopy.
function Door(face) {
  this.face = face
}
Door.prototype.render = function (api) {
  var f = this.face, recess = f.extrude(-0.35), door = recess.cap
  var uUnit = f.u * (1 / f.width()), vUnit = f.v * (1 / f.height())
  use(api, wall)
  for (var i = 0; i < 4; i++) recess.sides[i].render(api)
  use(api, wood)
  door.render(api)
  var leaves = door.inset(0.12).split("u", [door.width() / 2 - 0.12])
  for (var i = 0; i < 2; i++) leaves[i].inset(0.1).renderExtruded(api, 0.03)
  use(api, trim)
  Face.span(f.pos - uUnit * 0.3, f.u + uUnit * 0.6, vUnit * 0.16).renderExtruded(api, 0.6)   // the step
  Face.span(f.pos + f.v - uUnit * 0.4, f.u + uUnit * 0.8, vUnit * 0.12).renderExtruded(api, 0.9)   // the canopy
}

// Roof: a hipped roof over the top face with eaves of kEaves, the ridge along the longer side.
var kEaves = 0.5
function Roof(top) {
  this.top = top
}
Roof.prototype.render = function (api) {
  var b = this.top, p = b.pos, w = b.u.x, d = b.v.z, e = kEaves
  var x0 = p.x - e, x1 = p.x + w + e, z0 = p.z - e, z1 = p.z + d + e, y = p.y + 0.15
  use(api, roofing)
  var corner = [new Vector3(x0, y, z0), new Vector3(x1, y, z0), new Vector3(x1, y, z1), new Vector3(x0, y, z1)]
  api.Polygon(corner)   // the eaves' underside, facing down
  var rise = 0.45 * Math.min(x1 - x0, z1 - z0), cx = (x0 + x1) / 2, cz = (z0 + z1) / 2
  var half = Math.max(0, (Math.max(x1 - x0, z1 - z0) - Math.min(x1 - x0, z1 - z0)) / 2)
  var alongX = x1 - x0 >= z1 - z0
  var r0 = alongX ? new Vector3(cx - half, y + rise, cz) : new Vector3(cx, y + rise, cz - half)
  var r1 = alongX ? new Vector3(cx + half, y + rise, cz) : new Vector3(cx, y + rise, cz + half)
  // The slopes: trapezoids on the long sides, triangles at the ends (four triangles when the
  // ridge is a point), each turned to face up.
  var slopes = alongX
    ? [[corner[0], corner[1], r1, r0], [corner[2], corner[3], r0, r1], [corner[1], corner[2], r1], [corner[3], corner[0], r0]]
    : [[corner[0], corner[1], r0], [corner[2], corner[3], r1], [corner[1], corner[2], r1, r0], [corner[3], corner[0], r0, r1]]
  for (var i = 0; i < slopes.length; i++) {
    var s = slopes[i], n = (s[1] - s[0]).cross(s[2] - s[0])
    api.Polygon(n.y >= 0 ? s : s.reverse())
  }
}

// ---- Planting -------------------------------------------------------------------------------

function plant() {
  Math.random(Lot.iSeed)
  wall = material(pick(kWalls))
  roofing = material(pick(kRoofs), [0.25, 0.25, 0.25], 12)
  shutter = material(pick(kShutters))
  var w = Lot.fWidth, d = Lot.fDepth, h = kGroundFloorHeight + (Lot.iFloors - 1) * kFloorHeight
  var r = Math.max(w, d) / 2 + 3
  Engine.setSceneBBox(-r, r, -0.5, h + 0.5 * Math.min(w, d) + 1, -r, r)
  Engine.addModule(new Lot())
}

plant()
