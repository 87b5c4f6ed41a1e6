// brick-fill.js — Brick Fill (Photoshop CS6's first scripted pattern, paper Figure 17): the
// pattern laid in rows like bricks, each row shifted by a part of the pattern's width, every
// brick's colour jittered a little. Written in the Photoshop CC style: the parameters live in
// the global `modelParameters`, the global `decoMenu` describes their panel, the host's menu
// code is included with Engine.evalFile("_Deco Menu.jsx"), and the script calls
// run(api, parameters, scale) itself unless the host set `skipRun`.
//
// What it shows: RenderAPI.getParameter(kpsSize | kpsOrigin | kpsPattern) in the y-down scene
// of the fill (0…kpsSize, origin top-left); pattern.getParameter(kpsSize); translateRel,
// rotate, scale, pushMatrix/popMatrix; the tint — pattern.setParameter(kpsColorBlendMode,
// kpsBlendMultiply) then Color(kFillColor, r, g, b) before pattern.render(api), so white keeps
// the pattern and anything darker multiplies its pixels. Each brick draws its colour from
// Engine.rand(seed) with a seed made of its row and column in the DOCUMENT (kpsOrigin), so two
// neighbouring selections filled one after the other join without a seam.
//
// Run: deco fill scriptals/patterns/brick-fill.js --pattern scriptals/patterns/brick.png \
//        --size 640x400 -o bricks.png --set offset=33 --set colorRandomness=0.15

var modelParameters = {
  patternScale: 1,        // size of each brick, relative to the pattern
  offset: 50,             // shift of each row, in percent of the brick's width
  spacing: 0,             // gap between bricks, in pixels (negative overlaps)
  colorRandomness: 0.05,  // each of r, g, b multiplied by its own factor in [1 - c, 1 + c]
  brightnessRandomness: 0.1,  // all three multiplied by one factor in [1 - b, 1 + b]
  rotateAngle: 0          // every brick turned by this many degrees about its centre, clockwise on screen
}

var pattern = RenderAPI.getParameter(kpsPattern)
var patternSize = pattern.getParameter(kpsSize)

function run(api, parameters, scale) {
  var area = api.getParameter(kpsSize)
  var origin = api.getParameter(kpsOrigin)
  // One brick's cell, spacing included (never less than a pixel wide).
  var cell = patternSize * (parameters.patternScale * scale)
  cell.x = Math.max(1, cell.x + parameters.spacing)
  cell.y = Math.max(1, cell.y + parameters.spacing)
  // Rows and columns counted in the document, so the tiling continues across selections.
  var firstRow = Math.floor(origin.y / cell.y) - 1
  var firstColumn = Math.floor(origin.x / cell.x) - 2
  var rows = Math.ceil(area.y / cell.y) + 3
  var columns = Math.ceil(area.x / cell.x) + 4

  pattern.setParameter(kpsColorBlendMode, kpsBlendMultiply)
  for (var r = firstRow; r < firstRow + rows; r++) {
    var shift = parameters.offset / 100 * r
    shift -= Math.floor(shift)
    for (var c = firstColumn; c < firstColumn + columns; c++) {
      var seed = (r * 7919 + c * 104729) & 0x7fffffff
      var brightness = 1 + parameters.brightnessRandomness * (2 * Engine.rand(seed) - 1)
      var jitter = parameters.colorRandomness
      api.pushMatrix()
      api.translate((c + shift + 0.5) * cell.x - origin.x, (r + 0.5) * cell.y - origin.y)
      api.rotate(-parameters.rotateAngle)     // y down: a negative angle turns clockwise on screen
      api.scale(parameters.patternScale * scale)
      api.Color(kFillColor, brightness * (1 + jitter * (2 * Engine.rand() - 1)),
                brightness * (1 + jitter * (2 * Engine.rand() - 1)),
                brightness * (1 + jitter * (2 * Engine.rand() - 1)))
      pattern.render(api)
      api.popMatrix()
      if (restart) return
    }
  }
}

var decoMenu = {
  menuTitle: localize("$$$/OpenDeco/BrickFill=Brick Fill"),
  panels: [{
    panelName: "",
    panelMenu: [
      { itemName: "Pattern scale:", itemType: "slider", itemValue: modelParameters.patternScale,
        itemMin: 0.1, itemMax: 4, itemStep: 0.01, varName: "patternScale" },
      { itemName: "Offset between rows:", itemUnit: "% of width", itemType: "slider",
        itemValue: modelParameters.offset, itemMin: -100, itemMax: 100, itemStep: 1, varName: "offset" },
      { itemName: "Spacing:", itemUnit: "pixels", itemType: "slider", itemValue: modelParameters.spacing,
        itemMin: -Math.min(patternSize.x, patternSize.y) + 1, itemMax: 100, itemStep: 1, varName: "spacing" },
      { itemName: "Color randomness:", itemType: "slider", itemValue: modelParameters.colorRandomness,
        itemMin: 0, itemMax: 1, itemStep: 0.01, varName: "colorRandomness" },
      { itemName: "Brightness randomness:", itemType: "slider", itemValue: modelParameters.brightnessRandomness,
        itemMin: 0, itemMax: 1, itemStep: 0.01, varName: "brightnessRandomness" },
      { itemName: "Pattern rotate angle:", itemUnit: "degrees", itemType: "slider",
        itemValue: modelParameters.rotateAngle, itemMin: -180, itemMax: 180, itemStep: 1, varName: "rotateAngle" }
    ]
  }]
}

Engine.evalFile("_Deco Menu.jsx")

if (typeof skipRun == "undefined" || !skipRun) run(RenderAPI, modelParameters, 1)
