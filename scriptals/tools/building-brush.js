// building-brush.js — Building brush: drag upward to put up a building, floor by floor; the drag's
// height is the building's (our own design, after Flash's Building Brush; 2D, as Flash's was).
//
// A pointer-down sets the building's foot (its middle, at ground level); as the pointer rises,
// a Floor module is added for every floor height it passes (drawn once: a band of wall and a
// row of windows, the ground floor with its entrance), and when the button goes up a Roof
// finishes the building in its type's way. A click makes a one-storey building. The types:
//   - Glass tower: glass curtain wall, a narrower plant storey and an antenna with a red light;
//   - Office block: concrete bands and wide windows, a parapet and a water tank on legs;
//   - Brick apartments: brick, windows with white sills, a cornice and chimneys;
//   - Art deco: pilasters, setbacks stepping in to a spire;
//   - Random: one of those for each building.
// Each building gets a shade of its type's wall colour of its own, and some of its windows are
// lit (iLights %). Random choices come from the engine's generator: the same drags give the
// same skyline.
//
// Menu: building type (drop-down), building size (its width; the floors are in proportion),
// windows across, lit windows (%), "Shaded side". Symbol: "Window" (svg/building-brush-window.svg,
// stretched over each window and tinted with the glass or the light; Symbols → Replace… puts the
// user's own window in every frame).
//
// Interactive: deco studio, pick tools/building-brush.js and drag upward.
// Headless: deco run scriptals/tools/building-brush.js --events scriptals/tools/events/building-brush.json -o city.svg
//           (--set iType=Art\ deco --set fSize=5 … changes the picture)

Engine.evalFile("lib/brush-symbols.js")

var kGlass = 1, kOffice = 2, kBrick = 3, kDeco = 4, kRandom = 5
var kLight = new Vector3(1, 0.86, 0.45)

function BuildingBrush() {}
Engine.makeMenu("BuildingBrush", ["Building Brush",
  ["iType", kRandom, "Building type:", ["Glass tower", "Office block", "Brick apartments", "Art deco", "Random"]],
  ["fSize", 4, "Building size:", [1, 12], 2, "units"],
  ["iColumns", 5, "Windows across:", [1, 16]],
  ["iLights", 20, "Lit windows:", [0, 100], "%"],
  ["iShade", 1, "Shaded side", [0, 1]]])

// Each type: wall and glass colours, the window's share of its cell (across, up), the floor's
// height as a share of the width.
var kTypes = {}
kTypes[kGlass] = { wall: new Vector3(0.42, 0.52, 0.6), glass: new Vector3(0.6, 0.78, 0.88), window: [0.88, 0.82], floor: 0.12 }
kTypes[kOffice] = { wall: new Vector3(0.83, 0.79, 0.71), glass: new Vector3(0.34, 0.45, 0.56), window: [0.72, 0.55], floor: 0.15 }
kTypes[kBrick] = { wall: new Vector3(0.66, 0.31, 0.23), glass: new Vector3(0.3, 0.36, 0.46), window: [0.48, 0.6], floor: 0.17 }
kTypes[kDeco] = { wall: new Vector3(0.87, 0.8, 0.62), glass: new Vector3(0.32, 0.4, 0.5), window: [0.42, 0.7], floor: 0.14 }

var windowSymbol = new BrushSymbol("Window", [["svg/building-brush-window.svg", kTypes[kOffice].glass]])
windowSymbol.expose()

Engine.setSceneBBox(0, 40, 0, 30)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)

function between(lo, hi) { return lo + (hi - lo) * Math.random() }
function shade(c, f) { return new Vector3(Math.min(1, c.x * f), Math.min(1, c.y * f), Math.min(1, c.z * f)) }
function fill(api, c) {
  api.Color(kFillColor, c.x, c.y, c.z)
  api.Color(kStrokeColor, 0.55 * c.x, 0.55 * c.y, 0.55 * c.z)
  api.lineWidth(1)
}
function box(api, x0, y0, x1, y1) {
  api.Polygon([new Vector2(x0, y0), new Vector2(x1, y0), new Vector2(x1, y1), new Vector2(x0, y1)])
}

// --- the building being dragged up ---

function Building(foot) {
  this.foot = foot
  var type = BuildingBrush.iType === kRandom ? 1 + Math.floor(Math.random() * 4) : BuildingBrush.iType
  this.type = type
  this.style = kTypes[type]
  this.width = BuildingBrush.fSize
  this.floorHeight = this.width * this.style.floor
  this.columns = BuildingBrush.iColumns
  this.wall = shade(this.style.wall, between(0.9, 1.08))
  this.floors = 0
}
Building.prototype.produce = function (engine) {
  var info = EnvironmentBrush.query(kBrushGetMouseInfo)
  var height = info.mousepos.y - this.foot.y
  while (this.floors === 0 || (this.floors + 1) * this.floorHeight <= height)
    engine.addModule(new Floor(this, this.floors++))
  if (info.buttondown) return kCallAgain
  engine.addModule(new Roof(this))
  return kDontCallAgain
}
Building.prototype.left = function () { return this.foot.x - this.width / 2 }
Building.prototype.right = function () { return this.foot.x + this.width / 2 }
Building.prototype.top = function () { return this.foot.y + this.floors * this.floorHeight }

// One storey: the wall, the shaded side, a row of windows (the entrance on the ground floor).
function Floor(building, index) {
  this.b = building
  this.y = building.foot.y + index * building.floorHeight
  this.index = index
  this.lit = []
  for (var i = 0; i < building.columns; i++) this.lit.push(Math.random() * 100 < BuildingBrush.iLights)
  this.shaded = BuildingBrush.iShade
}
Floor.prototype.render = function (api) {
  var b = this.b, h = b.floorHeight, x0 = b.left(), x1 = b.right(), y0 = this.y, y1 = y0 + h
  fill(api, b.wall)
  api.Color(kStrokeColor, 0, 0, 0, 0)
  box(api, x0, y0, x1, y1)
  if (b.type === kOffice) {  // the concrete band under each row of windows
    fill(api, shade(b.wall, 0.88))
    box(api, x0, y0, x1, y0 + 0.18 * h)
  }
  if (b.type === kDeco) {    // pilasters between the windows
    fill(api, shade(b.wall, 1.07))
    for (var k = 0; k <= b.columns; k++) {
      var px = x0 + k * b.width / b.columns
      box(api, Math.max(x0, px - 0.05 * b.width / b.columns), y0, Math.min(x1, px + 0.05 * b.width / b.columns), y1)
    }
  }
  var cell = b.width / b.columns, w = cell * b.style.window[0], wh = h * b.style.window[1]
  for (var i = 0; i < b.columns; i++) {
    var cx = x0 + (i + 0.5) * cell, cy = y0 + 0.55 * h
    if (this.index === 0 && i === Math.floor(b.columns / 2)) {  // the entrance
      fill(api, shade(b.wall, 0.45))
      box(api, cx - 0.35 * cell, y0, cx + 0.35 * cell, y0 + 0.8 * h)
      continue
    }
    windowSymbol.drawBox(api, new Vector3(cx, cy, 0), w, wh, this.lit[i] ? kLight : b.style.glass)
    if (b.type === kBrick) {  // a white sill
      fill(api, new Vector3(0.92, 0.9, 0.86))
      box(api, cx - 0.6 * w, cy - 0.5 * wh - 0.07 * h, cx + 0.6 * w, cy - 0.5 * wh)
    }
  }
  if (this.shaded) {
    api.Color(kFillColor, 0, 0, 0, 0.16)
    api.Color(kStrokeColor, 0, 0, 0, 0)
    box(api, x1 - 0.14 * b.width, y0, x1, y1)
  }
  api.Color(kStrokeColor, 0.55 * b.wall.x, 0.55 * b.wall.y, 0.55 * b.wall.z)
  api.Line(new Vector2(x0, y0), new Vector2(x0, y1))
  api.Line(new Vector2(x1, y0), new Vector2(x1, y1))
  return kDontCallAgain
}

// The roof, drawn once when the button goes up.
function Roof(building) {
  this.b = building
  this.shaded = BuildingBrush.iShade
  this.tankAt = between(0.2, 0.45)
}
Roof.prototype.render = function (api) {
  var b = this.b, x0 = b.left(), x1 = b.right(), w = b.width, top = b.top(), h = b.floorHeight, mid = b.foot.x
  var dark = shade(b.wall, 0.7)
  fill(api, dark)
  box(api, x0 - 0.02 * w, top, x1 + 0.02 * w, top + 0.12 * h)  // the roof's edge
  top += 0.12 * h
  if (b.type === kGlass) {
    fill(api, shade(b.wall, 0.85))
    box(api, mid - 0.32 * w, top, mid + 0.32 * w, top + 0.9 * h)
    this.shadeSide(api, mid + 0.32 * w - 0.1 * w, top, mid + 0.32 * w, top + 0.9 * h)
    api.Color(kStrokeColor, 0.3, 0.3, 0.33)
    api.lineWidth(2)
    api.Line(new Vector2(mid, top + 0.9 * h), new Vector2(mid, top + 3.2 * h))
    api.Color(kFillColor, 0.9, 0.15, 0.1)
    api.Color(kStrokeColor, 0.5, 0.05, 0.05)
    api.lineWidth(1)
    api.Circle(new Vector2(mid, top + 3.2 * h), 0.05 * w)
  } else if (b.type === kOffice) {
    var tx = x0 + this.tankAt * w, tw = 0.22 * w, legs = 0.5 * h
    api.Color(kStrokeColor, 0.3, 0.25, 0.2)
    api.lineWidth(2)
    api.Line(new Vector2(tx - 0.4 * tw, top), new Vector2(tx - 0.4 * tw, top + legs))
    api.Line(new Vector2(tx + 0.4 * tw, top), new Vector2(tx + 0.4 * tw, top + legs))
    fill(api, new Vector3(0.55, 0.4, 0.28))
    box(api, tx - tw / 2, top + legs, tx + tw / 2, top + legs + 1.1 * h)
    api.Polygon([new Vector2(tx - 0.55 * tw, top + legs + 1.1 * h), new Vector2(tx + 0.55 * tw, top + legs + 1.1 * h),
                 new Vector2(tx, top + legs + 1.6 * h)])
    fill(api, shade(b.wall, 0.9))
    box(api, x1 - 0.35 * w, top, x1 - 0.08 * w, top + 0.6 * h)  // the stair house
  } else if (b.type === kBrick) {
    fill(api, shade(b.wall, 1.15))
    box(api, x0 - 0.05 * w, top - 0.12 * h, x1 + 0.05 * w, top + 0.1 * h)  // the cornice
    fill(api, shade(b.wall, 0.85))
    box(api, x0 + 0.12 * w, top + 0.1 * h, x0 + 0.2 * w, top + 0.8 * h)
    box(api, x1 - 0.3 * w, top + 0.1 * h, x1 - 0.22 * w, top + 0.65 * h)
  } else {
    var tiers = [0.74, 0.5, 0.3]
    for (var i = 0; i < tiers.length; i++) {
      var half = tiers[i] * w / 2, th = 1.1 * h
      fill(api, b.wall)
      box(api, mid - half, top, mid + half, top + th)
      windowSymbol.drawBox(api, new Vector3(mid, top + 0.5 * th, 0), 0.25 * half, 0.6 * th, b.style.glass)
      this.shadeSide(api, mid + half - 0.14 * tiers[i] * w, top, mid + half, top + th)
      fill(api, dark)
      box(api, mid - half - 0.02 * w, top + th, mid + half + 0.02 * w, top + th + 0.08 * h)
      top += th + 0.08 * h
    }
    fill(api, new Vector3(0.8, 0.68, 0.35))
    api.Polygon([new Vector2(mid - 0.07 * w, top), new Vector2(mid + 0.07 * w, top), new Vector2(mid, top + 3 * h)])
  }
  return kDontCallAgain
}
Roof.prototype.shadeSide = function (api, x0, y0, x1, y1) {
  if (!this.shaded) return
  api.Color(kFillColor, 0, 0, 0, 0.16)
  api.Color(kStrokeColor, 0, 0, 0, 0)
  box(api, x0, y0, x1, y1)
}

Engine.setInitialObject({
  produce: function (engine) {
    engine.addModule(new Building(EnvironmentBrush.query(kBrushGetMouseInfo).mousepos))
  }
})
