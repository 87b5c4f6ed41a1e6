// random-fill.js — Random Fill (paper Figure 17): copies of the pattern scattered over the area
// at random positions, each with its own size, turn and colour. Photoshop CC style, as
// brick-fill.js: `modelParameters`, `decoMenu`, Engine.evalFile("_Deco Menu.jsx") and
// run(api, parameters, scale) called unless `skipRun` is set.
//
// What it shows: Math.random() drawing from the engine's seeded generator (deco fill --seed S
// gives another scattering; the same seed the same bytes); the number of copies worked out
// from a density and the area (kpsSize) and reported to the host as its pixel-coverage
// estimate (setParameter(kpsPixelCoverage, …)); a colour tint with kpsBlendMultiply; copies
// placed with a margin so that the ones straddling the border are cut by it, not missing; a
// drop-down (dropdownlist) choosing the colour treatment — modelParameters holds Photoshop's
// 0-based index, while --set takes the item's label or its 1-based number (colorMode=2 is
// "Random tints") — and a checkbox for the copies' turn.
//
// Run: deco fill scriptals/patterns/random-fill.js --pattern scriptals/patterns/flower.png \
//        --size 600x400 --seed 3 -o random.png --set density=1.5 --set colorMode=2

var modelParameters = {
  density: 1,          // copies per pattern area (1: about as many as would tile the area)
  minScale: 0.5,       // each copy's scale, uniform in [minScale, maxScale]
  maxScale: 1.2,
  rotate: true,        // turn each copy by a random angle
  colorMode: 0,        // 0: the pattern's own colours, 1: random tints, 2: shades of the foreground
  colorRandomness: 0.3
}

var pattern = RenderAPI.getParameter(kpsPattern)

function run(api, parameters, scale) {
  var area = api.getParameter(kpsSize)
  var size = pattern.getSize() * scale
  var mean = (parameters.minScale + parameters.maxScale) / 2
  var copies = Math.round(parameters.density * area.x * area.y / (size.x * size.y * mean * mean))
  api.setParameter(kpsPixelCoverage, Math.min(1, parameters.density))
  var margin = Math.max(size.x, size.y) * parameters.maxScale / 2
  var foreground = api.getParameter(kpsForegroundColor)
  pattern.setParameter(kpsColorBlendMode, kpsBlendMultiply)
  for (var k = 0; k < copies; k++) {
    var x = -margin + Math.random() * (area.x + 2 * margin)
    var y = -margin + Math.random() * (area.y + 2 * margin)
    var s = parameters.minScale + Math.random() * (parameters.maxScale - parameters.minScale)
    var angle = parameters.rotate ? Math.random() * 360 : 0
    var v = parameters.colorRandomness
    if (parameters.colorMode == 1)
      api.Color(kFillColor, 1 - v * Math.random(), 1 - v * Math.random(), 1 - v * Math.random())
    else if (parameters.colorMode == 2) {
      var shade = 1 - v * Math.random()
      api.Color(kFillColor, foreground.r * shade, foreground.g * shade, foreground.b * shade)
    } else
      api.Color(kFillColor, 1, 1, 1)
    api.pushMatrix()
    api.translate(x, y)
    api.rotate(angle)
    api.scale(s * scale)
    pattern.render(api)
    api.popMatrix()
    if (restart) return
  }
}

var decoMenu = {
  menuTitle: "Random Fill",
  panels: [{
    panelName: "",
    panelMenu: [
      { itemName: "Density:", itemType: "slider", itemValue: modelParameters.density,
        itemMin: 0.05, itemMax: 10, itemStep: 0.05, varName: "density" },
      { itemName: "Minimum scale:", itemType: "slider", itemValue: modelParameters.minScale,
        itemMin: 0.05, itemMax: 4, itemStep: 0.05, varName: "minScale" },
      { itemName: "Maximum scale:", itemType: "slider", itemValue: modelParameters.maxScale,
        itemMin: 0.05, itemMax: 4, itemStep: 0.05, varName: "maxScale" },
      { itemName: "Rotate copies", itemType: "checkbox", itemValue: modelParameters.rotate, varName: "rotate" },
      { itemName: "Color:", itemType: "dropdownlist", itemValue: modelParameters.colorMode,
        itemList: ["Pattern colors", "Random tints", "Shades of the foreground color"], varName: "colorMode" },
      { itemName: "Color randomness:", itemType: "slider", itemValue: modelParameters.colorRandomness,
        itemMin: 0, itemMax: 1, itemStep: 0.01, varName: "colorRandomness" }
    ]
  }]
}

Engine.evalFile("_Deco Menu.jsx")

if (typeof skipRun == "undefined" || !skipRun) run(RenderAPI, modelParameters, 1)
