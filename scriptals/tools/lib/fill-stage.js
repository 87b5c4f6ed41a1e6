// fill-stage.js — the stage of the tool library's click-into-shape fills (vine-fill.js,
// grid-fill.js): included with Engine.evalFile("lib/fill-stage.js") before the tool exposes its
// symbols, so that the shape clicked into is its first exposed geometry.
//
// The scene is the page of the shapes in scriptals/shapes/ (1920 × 1080 user units, y down, as
// the SVG is); the Brush reports the click, the Collision environment keeps the fill in its
// shape; the studio runs the simulation on its own (kRunSimulation). `shape` is the shape the
// click landed in, null when it hit none (the fill then takes the stage) — the host calls
// fillShape with it; at the start of a stroke it hands the path being started instead, a
// point, which is no shape either.

Engine.addEnvironment("Brush")
Engine.addEnvironment("Collision")
Engine.setSceneBBox(0, 1920, 0, 1080)
Engine.setParameter(kSceneYDown, 1)
Engine.setParameter(kRunSimulation, 1)

var shape = null
function fillShape(geometry) {
  var box = geometry === null ? null : geometry.getValue(kGetBoundingBox)
  shape = box !== null && box[1].x > box[0].x && box[1].y > box[0].y ? geometry : null
}
Engine.exposeGeometry("Shape to fill", "fillShape")
