// sun.js — the example model library (sun.cpp) from a pattern fill: a sun at the start of each
// selected path, or in the middle of the area.
// Run (after building examples/models; its library lands in build/models):
//   deco fill examples/models/sun.js --pattern scriptals/patterns/leaf.png --size 300x300 -o sun.png \
//        --env-path build/models --set rays=16
var modelParameters = { rays: 12, radius: 40, color: [1, 0.6, 0.1] }
var decoMenu = {
  menuTitle: "Sun",
  panels: [{
    panelName: "",
    panelMenu: [
      { itemName: "Rays:", itemType: "slider", itemValue: modelParameters.rays, itemMin: 3, itemMax: 64, itemStep: 1, varName: "rays" },
      { itemName: "Radius:", itemType: "slider", itemValue: modelParameters.radius, itemMin: 1, itemMax: 1000, itemStep: 1, varName: "radius" },
      { itemName: "Color:", itemType: "colorpicker", itemValue: modelParameters.color, varName: "color" }
    ]
  }]
}
Engine.evalFile("_Deco Menu.jsx")
function run(api, parameters, scale) {
  if (!ModelAPI.chooseModel("Sun"))
    throw new Error("sun.js: no Sun model: build examples/models and pass its folder with --env-path")
  ModelAPI.run(api, parameters, scale, false)
}
if (typeof skipRun == "undefined" || !skipRun) run(RenderAPI, modelParameters, 1)
