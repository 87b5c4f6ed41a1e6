// placements.js — the pattern benchmark's fill (bench/pattern/README.md): `count` copies of the
// pattern over the area, each at a uniform random centre, turned by a uniform random angle and
// scaled uniformly in [0.25, 2] — the distribution pattern_bench.cpp draws its placements from
// (its own generator, so not the same sequence). Photoshop CC style (decoMenu, run()).
//
// Run: deco fill bench/pattern/placements.js --pattern leaf.png --size 4096x4096 -o out.png \
//        --set count=10000

var modelParameters = { count: 10000 }

var pattern = RenderAPI.getParameter(kpsPattern)

function run(api, parameters, scale) {
  var area = api.getParameter(kpsSize)
  for (var k = 0; k < parameters.count; k++) {
    api.pushMatrix()
    api.translate(Math.random() * area.x, Math.random() * area.y)
    api.rotate(Math.random() * 360)
    api.scale((0.25 + 1.75 * Math.random()) * scale)
    pattern.render(api)  // centred on the origin
    api.popMatrix()
  }
}

var decoMenu = {
  menuTitle: "Pattern benchmark",
  panels: [{
    panelName: "",
    panelMenu: [
      { itemName: "Copies:", itemType: "slider", itemValue: modelParameters.count,
        itemMin: 1, itemMax: 100000, itemStep: 1, varName: "count" }
    ]
  }]
}

Engine.evalFile("_Deco Menu.jsx")

if (typeof skipRun == "undefined" || !skipRun) run(RenderAPI, modelParameters, 1)
