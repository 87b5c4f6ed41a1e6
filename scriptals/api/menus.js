// menus.js — a model's parameters in a menu, Flash style (paper Section 8.1): Engine.makeMenu.
//
// A vine winds along a "turtle string": each letter of sPath is one segment — L turns left by
// the branch angle, R turns right, S goes straight — and every segment ends in a leaf whose
// shape a drop-down chooses. Two panels declare every kind of item there is:
//   - "Initial" (static variables of the class Initial): a colour (v…, range [0, 1]), an
//     integer with a unit (i…), a divider (["sdiv", "divider", " ", [0, 0]]), a float whose
//     label is a localizable "$$$/Key=Text" string, a drop-down (a range of labels; its value
//     is 1-based: 1 None, 2 Round, 3 Star) and a string (s…);
//   - "ModuleLine" (static variables of ModuleLine): a float with a precision and a unit, an
//     integer with range [0, 1] (a checkbox, held as 1/0), a boolean (b…, a checkbox held as
//     true/false) and an integer slider.
// makeMenu assigns each variable its initial value, or the value the host preset for it — so
// `deco run menus.js --set iLeaf=Star --set sPath=LLRS` builds the vine below with those. When
// the user moves a slider later (the studio), the host assigns the variable and calls the
// owner's variableUpdated(name): Initial.variableUpdated re-reads the path string, and both
// make the vine grow again from the start.
//
// Run: deco run scriptals/api/menus.js -o menus.png
//      deco run scriptals/api/menus.js --set iLeaf=Round --set vcolor=0.6,0.2,0.1 --set iangle=40 -o menus2.png

function Initial() {}
Initial.vcolor = new Vector3(0.15, 0.45, 0.2)
Initial.iangle = 25

function ModuleLine(frame, index) {
  this.frame = frame
  this.index = index
}
ModuleLine.flength = 1

Engine.makeMenu(
  "Initial", ["Initial parameters",
    ["vcolor", Initial.vcolor, "Colour:", [0, 1]],
    ["iangle", Initial.iangle, "Branch angle:", [-180, 180], "°"],
    ["sdiv", "divider", " ", [0, 0]],
    ["fsceneScale", 1, "$$$/Deco/Menus/Scale=Pattern scale:", [0.5, 3], "×"],
    ["iLeaf", 3, "Leaf shape:", ["None", "Round", "Star"]],
    ["sPath", "SLLSRRSLLSRRSLLS", "Turtle path (L, R, S):"]],
  "ModuleLine", ["Module Line parameters",
    ["flength", ModuleLine.flength, "Segment length:", [0.2, 3], 2, "units"],
    ["iShowJoints", 1, "Show joints", [0, 1]],
    ["bMirror", false, "Mirror the vine"],
    ["iLeafEvery", 2, "A leaf every … segments:", [1, 10]]])

// The path string as turns in degrees; letters other than L, R and S are an error.
Initial.readPath = function () {
  Initial.turns = []
  for (var i = 0; i < Initial.sPath.length; i++) {
    var c = Initial.sPath.charAt(i).toUpperCase()
    if (c != "L" && c != "R" && c != "S") Engine.error("sPath: '" + c + "' is not L, R or S (at position " + (i + 1) + ")")
    Initial.turns.push(c == "L" ? -1 : c == "R" ? 1 : 0)
  }
}
Initial.readPath()

// A change from the menu: the path is read again, and the vine grows again from its root.
function restartVine() {
  Engine.clearModules()
  plant()
}
Initial.variableUpdated = function (name) {
  if (name == "sPath") Initial.readPath()
  restartVine()
}
ModuleLine.variableUpdated = function (name) { restartVine() }

ModuleLine.prototype.produce = function (engine) {
  if (this.index + 1 >= Initial.turns.length) return kDontCallAgain
  var f = new Frame2(this.frame)
  f.advance(ModuleLine.flength * Initial.fsceneScale)
  f.rotateDeg(Initial.turns[this.index + 1] * Initial.iangle * (this.mirrored ? -1 : 1))
  var next = new ModuleLine(f, this.index + 1)
  next.mirrored = this.mirrored
  engine.addModule(next)
  return kDontCallAgain
}

ModuleLine.prototype.render = function (api) {
  var c = Initial.vcolor, len = ModuleLine.flength * Initial.fsceneScale
  api.Color(kStrokeColor, c.x, c.y, c.z)
  api.lineWidth(3)
  api.Line(0, 0, 0, len)
  if (ModuleLine.iShowJoints) {
    api.lineWidth(7)
    api.Point(0, 0)
  }
  if (Initial.iLeaf == 1 || this.index % ModuleLine.iLeafEvery != 0) return
  var side = ((this.index / ModuleLine.iLeafEvery) % 2 ? 1 : -1) * (this.mirrored ? -1 : 1), s = 0.45 * len
  api.lineWidth(1)
  api.Color(kFillColor, 0.5 + 0.5 * c.x, 0.5 + 0.5 * c.y, 0.5 + 0.5 * c.z)
  api.pushMatrix()
  api.translate(side * s, 0.5 * len)
  if (Initial.iLeaf == 2) {
    api.Circle(s * 0.7)
  } else {
    var star = []
    for (var k = 0; k < 10; k++) {
      var a = k * Math.PI / 5, r = k % 2 ? 0.4 * s : s
      star.push(new Vector3(r * Math.sin(a), r * Math.cos(a), 0))
    }
    api.Polygon(star)
  }
  api.popMatrix()
}

function plant() {
  var root = new Frame2
  root.setPosition(ModuleLine.bMirror ? 2 : 0, 0)
  Engine.addModule(new ModuleLine(root, 0))
  if (ModuleLine.bMirror) {
    var other = new Frame2
    other.setPosition(-2, 0)
    var twin = new ModuleLine(other, 0)
    twin.mirrored = true
    Engine.addModule(twin)
  }
}

Engine.setSceneBBox(-9, 9, -1, 17)
plant()
