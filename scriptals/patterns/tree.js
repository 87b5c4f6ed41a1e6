// tree.js — Tree (Photoshop CC's Filter ▸ Render ▸ Tree): trees grown by the native Tree model
// (ModelAPI, src/models/tree_model.h) from each selected path, or from the bottom centre of the
// area when none is selected. Photoshop CC style, as Photoshop's own Tree script: a `decoMenu`
// panel bound to `modelParameters`, Engine.evalFile("_Deco Menu.jsx"), then run(api,
// parameters, scale) — which only picks the model and hands it the panel's values.
//
// What it shows: ModelAPI.chooseModel / ModelAPI.run; a model drawing into the RenderAPI the
// script passes; drop-downs holding Photoshop's 0-based index (mTreeType, leavesType: --set takes
// the label or the 1-based number); colour pickers that count only when their "Custom …"
// checkbox is on (otherwise each species has its own colours).
//
// Run: deco fill scriptals/patterns/tree.js --pattern scriptals/patterns/leaf.png --size 800x600 \
//        -o tree.png --path stroke.svg --set mTreeType="Willow Tree 1" --set leavesAmount=70

var modelParameters = {
  mTreeType: 0,
  lightDirection: 45,
  leavesAmount: 50,
  leavesSize: 100,
  leavesHeight: 100,
  trunkWidth: 100,
  defaultLeaves: true,
  leavesType: 0,
  tilt: 0,
  arrange: 50,
  flatLeaves: false,
  noiseLeaves: false,
  flatStems: false,
  customLeavesColor: false,
  leavesColor: [0.3, 0.5, 0.17],
  customStemsColor: false,
  stemsColor: [0.33, 0.24, 0.16],
  leavesLock: false,
  randShape: 0
}

var treeTypes = ["Oak Tree 1", "Oak Tree 2", "Oak Tree 3", "Maple Tree 1", "Maple Tree 2", "Maple Tree 3",
  "Poplar Tree", "Pepper Tree", "Ash Tree 1", "Ash Tree 2", "Willow Tree 1", "Willow Tree 2", "Robinia Tree",
  "Sakura Tree 1", "Sakura Tree 2", "Ficus Tree", "Shrub 1", "Shrub 2", "Shrub 3", "Palm Tree 1", "Palm Tree 2",
  "Cedar Tree", "Bamboo 1", "Bamboo 2", "Cypress Tree 1", "Cypress Tree 2", "Elm Tree", "Foliage Plant",
  "Zelkova Tree 1", "Zelkova Tree 2", "Stylized Tree 1", "Stylized Tree 2", "Stylized Tree 3", "Stylized Tree 4"]

var leafTypes = ["Oak", "Maple", "Poplar", "Pepper", "Ash", "Willow", "Robinia", "Sakura", "Ficus", "Round",
  "Palm leaflet", "Cedar needles", "Bamboo", "Cypress scales", "Elm", "Heart", "Zelkova", "Ginkgo", "Birch",
  "Lanceolate", "Elliptic", "Star", "Trifoliate", "Holly", "Drop", "Blossom"]

function run(api, parameters, scale) {
  if (!ModelAPI.chooseModel("Tree")) throw new Error("tree.js: this host has no Tree model")
  var values = {}
  for (var name in parameters) values[name] = parameters[name]
  if (!parameters.customLeavesColor) delete values.leavesColor
  if (!parameters.customStemsColor) delete values.stemsColor
  delete values.customLeavesColor
  delete values.customStemsColor
  ModelAPI.run(api, values, scale, parameters == previewParameters)
}

var decoMenu = {
  menuTitle: "Tree",
  panels: [{
    panelName: "Basic",
    panelMenu: [
      { itemName: "Base Tree Type:", itemType: "dropdownlist", itemValue: modelParameters.mTreeType,
        itemList: treeTypes, varName: "mTreeType" },
      { itemName: "Light Direction:", itemType: "slider", itemValue: modelParameters.lightDirection,
        itemMin: 0, itemMax: 180, itemStep: 1, varName: "lightDirection" },
      { itemName: "Leaves Amount:", itemType: "slider", itemValue: modelParameters.leavesAmount,
        itemMin: 0, itemMax: 100, itemStep: 1, varName: "leavesAmount" },
      { itemName: "Leaves Size:", itemType: "slider", itemValue: modelParameters.leavesSize, itemUnit: "%",
        itemMin: 0, itemMax: 200, itemStep: 1, varName: "leavesSize" },
      { itemName: "Branches Height:", itemType: "slider", itemValue: modelParameters.leavesHeight, itemUnit: "%",
        itemMin: 70, itemMax: 300, itemStep: 1, varName: "leavesHeight" },
      { itemName: "Branches Thickness:", itemType: "slider", itemValue: modelParameters.trunkWidth, itemUnit: "%",
        itemMin: 0, itemMax: 200, itemStep: 1, varName: "trunkWidth" },
      { itemName: "Default Leaves", itemType: "checkbox", itemValue: modelParameters.defaultLeaves, varName: "defaultLeaves" },
      { itemName: "Leaves Type:", itemType: "dropdownlist", itemValue: modelParameters.leavesType,
        itemList: leafTypes, varName: "leavesType" }
    ]
  }, {
    panelName: "Advanced",
    panelMenu: [
      { itemName: "Camera Tilt:", itemType: "slider", itemValue: modelParameters.tilt,
        itemMin: 0, itemMax: 24, itemStep: 1, varName: "tilt" },
      { itemName: "Arrangement:", itemType: "slider", itemValue: modelParameters.arrange,
        itemMin: 1, itemMax: 100, itemStep: 1, varName: "arrange" },
      { itemName: "Flat Shading - Leaves", itemType: "checkbox", itemValue: modelParameters.flatLeaves, varName: "flatLeaves" },
      { itemName: "Enhance Contrast - Leaves", itemType: "checkbox", itemValue: modelParameters.noiseLeaves, varName: "noiseLeaves" },
      { itemName: "Flat Shading - Branches", itemType: "checkbox", itemValue: modelParameters.flatStems, varName: "flatStems" },
      { itemName: "Custom Color for Leaves", itemType: "checkbox", itemValue: modelParameters.customLeavesColor, varName: "customLeavesColor" },
      { itemName: "Leaves Color:", itemType: "colorpicker", itemValue: modelParameters.leavesColor, varName: "leavesColor" },
      { itemName: "Custom Color for Branches", itemType: "checkbox", itemValue: modelParameters.customStemsColor, varName: "customStemsColor" },
      { itemName: "Branches Color:", itemType: "colorpicker", itemValue: modelParameters.stemsColor, varName: "stemsColor" },
      { itemName: "Lock Leaves", itemType: "checkbox", itemValue: modelParameters.leavesLock, varName: "leavesLock" },
      { itemName: "Randomize Shape:", itemType: "slider", itemValue: modelParameters.randShape,
        itemMin: 0, itemMax: 1000, itemStep: 1, varName: "randShape" }
    ]
  }]
}

Engine.evalFile("_Deco Menu.jsx")

if (typeof skipRun == "undefined" || !skipRun) run(RenderAPI, modelParameters, 1)
