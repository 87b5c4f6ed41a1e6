// photoshop-menu.js — a model's parameters in a menu, Photoshop CC style (docs/scriptal-api.md
// "Menus").
//
// A brick wall in the form of Photoshop CC's scripted patterns: the parameters live in a global
// `modelParameters`; `run(api, parameters, scale)` draws the model from them (it must use its
// `api` and `parameters` arguments, never RenderAPI or modelParameters directly); a global
// `decoMenu` describes the dialog — panels of items bound by `varName` to fields of
// modelParameters — and `Engine.evalFile("_Deco Menu.jsx")` shows it. OpenDeco answers that
// include itself (Photoshop's file was its dialog code): it reads decoMenu into menu panels,
// gives modelParameters the values the host preset (`deco run … --set bond=Stack`), and sets
// what the dialog set — `previewParameters` (a copy: OpenDeco draws no separate preview, so
// `parameters == previewParameters` is false), `restart = false` (a run is never interrupted)
// and `skipRun` (false unless the host set it). The script then runs the model itself.
//
// Every item type appears: slider (a number between itemMin and itemMax in steps of
// itemStep), checkbox (true/false), dropdownlist (modelParameters keeps Photoshop's 0-based
// index; the menu shows entries numbered from 1, and --set takes a label or that number),
// edittext (a number with a range, or a string), colorpicker ([r, g, b] in [0, 1]; --set takes
// #rrggbb or r,g,b). "$$$/Key=Text" strings go through localize(), which gives their Text.
//
// Run: deco run scriptals/api/photoshop-menu.js -o wall.png
//      deco run scriptals/api/photoshop-menu.js --set bond=Stack --set 'mortarColor=#d0c8b0' --set rows=6 -o wall2.png

modelParameters = {
  brickWidth : 60,           // pixels
  brickHeight : 24,
  spacing : 4,               // the mortar joint, pixels
  bond : 0,                  // 0 running bond, 1 stack bond, 2 English bond (0-based, as Photoshop keeps it)
  rows : 10,
  colorRandomness : 0.15,
  brickColor : [0.66, 0.27, 0.18],
  mortarColor : [0.85, 0.82, 0.75],
  drawMortar : true,
  shading : "ABAC",          // a letter per brick in a row: A the brick colour, B darker, C lighter
}

var wall = { x : 600, y : 300 }  // the area to fill, pixels

function run(api, parameters, scale) {
  var w = parameters.brickWidth * scale, h = parameters.brickHeight * scale, gap = parameters.spacing * scale
  var draft = parameters == previewParameters  // a preview may draw less (OpenDeco never asks for one)
  if (parameters.drawMortar) {
    var m = parameters.mortarColor
    api.Color(kFillColor, m[0], m[1], m[2])
    api.Color(kStrokeColor, m[0], m[1], m[2])
    api.Polygon([new Vector3(0, 0, 0), new Vector3(wall.x, 0, 0), new Vector3(wall.x, parameters.rows * (h + gap), 0),
                 new Vector3(0, parameters.rows * (h + gap), 0)])
  }
  for (var row = 0; row < parameters.rows; row++) {
    if (restart) return  // the host wants a new run (a Photoshop preview being redrawn)
    // running bond: every other row shifted by half a brick; English bond: every other row of
    // half bricks (headers); stack bond: no shift
    var header = parameters.bond == 2 && row % 2 == 1
    var bw = header ? w / 2 - gap / 2 : w
    var shift = parameters.bond == 0 && row % 2 == 1 ? -(w + gap) / 2 : 0
    for (var x = shift, col = 0; x < wall.x; x += bw + gap, col++) {
      var seed = (row * 214013 + col * 2531011) % 0x7fffffff   // the same wall for the same parameters
      var r = parameters.colorRandomness, c = parameters.brickColor
      var letter = parameters.shading.length > 0 ? parameters.shading.charAt(col % parameters.shading.length) : "A"
      var tone = letter == "B" ? 0.75 : letter == "C" ? 1.2 : 1
      var k = tone * (1 - r + 2 * r * Engine.rand(seed))
      api.Color(kFillColor, Math.min(1, k * c[0]), Math.min(1, k * c[1]), Math.min(1, k * c[2]))
      api.Color(kStrokeColor, 0.3 * c[0], 0.3 * c[1], 0.3 * c[2])
      var x0 = Math.max(0, x), x1 = Math.min(wall.x, x + bw), y0 = row * (h + gap) + gap / 2, y1 = y0 + h
      if (x1 <= x0) continue
      api.Polygon([new Vector3(x0, y0, 0), new Vector3(x1, y0, 0), new Vector3(x1, y1, 0), new Vector3(x0, y1, 0)])
      if (draft) break
    }
  }
}

var decoMenu = {
  menuTitle : localize("$$$/DecoScripts/Wall/Title=Brick Wall"),
  menuBackground : [0.93, 0.93, 0.93, 1],     // dialog looks: kept, not modelled
  previewBackground : [1, 1, 1, 1],
  panels : [
    { panelName : localize("$$$/DecoScripts/Wall/Bricks=Bricks"),
      leftColumnWidth : 180,
      panelMenu : [
        { itemName : localize("$$$/DecoScripts/Wall/Width=Brick width:"), itemUnit : localize("$$$/DecoScripts/Units/pixels=pixels"),
          itemType : 'slider', itemValue : modelParameters.brickWidth, itemMin : 20, itemMax : 200, itemStep : 1, varName : 'brickWidth' },
        { itemName : "Brick height:", itemUnit : "pixels",
          itemType : 'slider', itemValue : modelParameters.brickHeight, itemMin : 8, itemMax : 80, itemStep : 1, varName : 'brickHeight' },
        { itemName : "Bond:", itemUnit : "", itemType : 'dropdownlist',
          itemList : [ { item : localize("$$$/DecoScripts/Wall/Running= Running"), image : "Wall/running.png" }, "Stack", "English" ],
          itemValue : modelParameters.bond, itemMin : 0, itemMax : 2, varName : 'bond' },
        { itemName : "Rows:", itemUnit : "", itemType : 'edittext', itemValue : modelParameters.rows, itemMin : 1, itemMax : 40,
          varName : 'rows' },
        { itemName : "Shading (A, B, C):", itemUnit : "", itemType : 'edittext', itemValue : modelParameters.shading,
          varName : 'shading' },
        { itemName : localize("$$$/DecoScripts/ColorRandomness=Color randomness:"), itemUnit : "",
          itemType : 'slider', itemValue : modelParameters.colorRandomness, itemMin : 0, itemMax : 1, itemStep : 0.01,
          varName : 'colorRandomness' },
        { itemName : "Brick colour:", itemType : 'colorpicker', itemValue : modelParameters.brickColor, varName : 'brickColor' } ] },
    { panelName : "Mortar",
      panelMenu : [
        { itemName : "Draw mortar", itemUnit : "", itemType : 'checkbox', itemValue : modelParameters.drawMortar, itemMin : 0,
          itemMax : 0, varName : 'drawMortar', disableItems : [ [false, [1, 2]] ] },
        { itemName : "Joint:", itemUnit : "pixels", itemType : 'slider', itemValue : modelParameters.spacing, itemMin : 0,
          itemMax : 20, itemStep : 0.5, varName : 'spacing' },
        { itemName : "Mortar colour:", itemType : 'colorpicker', itemValue : modelParameters.mortarColor, varName : 'mortarColor' } ] }
  ]
}

livePreview = 0  // Photoshop's live preview switch; nothing to preview here

Engine.evalFile("_Deco Menu.jsx")

Engine.setSceneBBox(0, wall.x, 0, wall.x / 2)
if (typeof skipRun == 'undefined' || !skipRun)
  run(RenderAPI, modelParameters, 1)
