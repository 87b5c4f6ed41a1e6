// flame.js — Flame (Photoshop CC's Filter ▸ Render ▸ Flame): fire rising from each selected
// path, or from along the bottom of the area when none is selected, grown by the native Flame
// model (ModelAPI, src/models/flame_model.h). Photoshop CC style, as Photoshop's own Flame
// script: a `decoMenu` panel bound to `modelParameters`, Engine.evalFile("_Deco Menu.jsx"), then
// run(api, parameters, scale) — which only picks the model and hands it the panel's values.
//
// What it shows: ModelAPI.chooseModel / ModelAPI.run with a preview flag (a preview draws at
// Draft quality, same layout); drop-downs, whose 0-based index in modelParameters becomes the
// model's 1-based number (mFlameType, quality, style, shape); a colour picker that counts only
// when "Use Custom Color for Flames" is on.
//
// Run: deco fill scriptals/patterns/flame.js --pattern scriptals/patterns/tile.png --size 400x240 \
//        -o flame.png --path scriptals/patterns/flame-stroke.svg --set mFlameType="Multiple Flames Path Directed"

var modelParameters = {
  mFlameType: 1,       // Multiple Flames Along Path
  length: 120,
  randHeight: false,
  width: 40,
  angle: 0,
  interval: 80,
  adjustInterval: true,
  quality: 2,          // Medium
  customFlameColor: false,
  flameColor: [1, 0.5, 0.1],
  turbulent: 30,
  jag: 20,
  opacity: 100,
  lines: 12,
  alignment: 50,
  style: 0,            // Normal
  shape: 1,            // To the Center
  randShape: 0,
  arrange: 50
}

var flameTypes = ["One Flame Along Path", "Multiple Flames Along Path", "Multiple Flames One Direction",
  "Multiple Flames Path Directed", "Multiple Flames Various Angle", "Candle Light"]
var qualities = ["Draft (Fast)", "Low", "Medium", "High", "Fine (Slowest)"]
var flameStyles = ["Normal", "Violent", "Flat"]
var flameShapes = ["Parallel", "To the Center", "Spread", "Oval", "Pointing"]

function run(api, parameters, scale) {
  if (!ModelAPI.chooseModel("Flame")) throw new Error("flame.js: this host has no Flame model")
  var values = {}
  for (var name in parameters) values[name] = parameters[name]
  var dropDowns = ["mFlameType", "quality", "style", "shape"]
  for (var k = 0; k < dropDowns.length; k++) values[dropDowns[k]] = parameters[dropDowns[k]] + 1
  ModelAPI.run(api, values, scale, parameters == previewParameters)
}

var decoMenu = {
  menuTitle: "Flame",
  panels: [{
    panelName: "Basic",
    panelMenu: [
      { itemName: "Flame Type:", itemType: "dropdownlist", itemValue: modelParameters.mFlameType,
        itemList: flameTypes, varName: "mFlameType" },
      { itemName: "Length:", itemType: "slider", itemValue: modelParameters.length,
        itemMin: 10, itemMax: 1000, itemStep: 1, varName: "length" },
      { itemName: "Randomize Length", itemType: "checkbox", itemValue: modelParameters.randHeight, varName: "randHeight" },
      { itemName: "Width:", itemType: "slider", itemValue: modelParameters.width,
        itemMin: 5, itemMax: 1000, itemStep: 1, varName: "width" },
      { itemName: "Angle:", itemType: "slider", itemValue: modelParameters.angle, itemUnit: "°",
        itemMin: 0, itemMax: 360, itemStep: 1, varName: "angle" },
      { itemName: "Interval:", itemType: "slider", itemValue: modelParameters.interval, itemUnit: "%",
        itemMin: 10, itemMax: 200, itemStep: 1, varName: "interval" },
      { itemName: "Adjust Interval for Loops", itemType: "checkbox", itemValue: modelParameters.adjustInterval,
        varName: "adjustInterval" },
      { itemName: "Quality:", itemType: "dropdownlist", itemValue: modelParameters.quality,
        itemList: qualities, varName: "quality" },
      { itemName: "Use Custom Color for Flames", itemType: "checkbox", itemValue: modelParameters.customFlameColor,
        varName: "customFlameColor" },
      { itemName: "Color of Flames:", itemType: "colorpicker", itemValue: modelParameters.flameColor, varName: "flameColor" }
    ]
  }, {
    panelName: "Advanced",
    panelMenu: [
      { itemName: "Turbulent:", itemType: "slider", itemValue: modelParameters.turbulent,
        itemMin: 0, itemMax: 100, itemStep: 1, varName: "turbulent" },
      { itemName: "Jag:", itemType: "slider", itemValue: modelParameters.jag,
        itemMin: 0, itemMax: 100, itemStep: 1, varName: "jag" },
      { itemName: "Opacity:", itemType: "slider", itemValue: modelParameters.opacity, itemUnit: "%",
        itemMin: 0, itemMax: 100, itemStep: 1, varName: "opacity" },
      { itemName: "Flame Lines (Complexity):", itemType: "slider", itemValue: modelParameters.lines,
        itemMin: 2, itemMax: 30, itemStep: 1, varName: "lines" },
      { itemName: "Flame Bottom Alignment:", itemType: "slider", itemValue: modelParameters.alignment,
        itemMin: 0, itemMax: 100, itemStep: 1, varName: "alignment" },
      { itemName: "Flame Style:", itemType: "dropdownlist", itemValue: modelParameters.style,
        itemList: flameStyles, varName: "style" },
      { itemName: "Flame Shape:", itemType: "dropdownlist", itemValue: modelParameters.shape,
        itemList: flameShapes, varName: "shape" },
      { itemName: "Randomize Shapes:", itemType: "slider", itemValue: modelParameters.randShape,
        itemMin: 0, itemMax: 1000, itemStep: 1, varName: "randShape" },
      { itemName: "Arrangement:", itemType: "slider", itemValue: modelParameters.arrange,
        itemMin: 0, itemMax: 100, itemStep: 1, varName: "arrange" }
    ]
  }]
}

Engine.evalFile("_Deco Menu.jsx")

if (typeof skipRun == "undefined" || !skipRun) run(RenderAPI, modelParameters, 1)
