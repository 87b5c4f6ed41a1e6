// streamers.js — 3D streamers with a rotational symmetry (paper Section 9.4, Figure 19): a few
// points chase the cursor at a constant speed, turning towards it, and leave glossy tubes
// (generalized cylinders) behind; every stroke is repeated iOrder times about the z axis
// through the origin (a Symmetry of kSymmetryRotation; rotations by 360°/iOrder). Brush
// slowly and the streamers wind round the cursor; brush fast and they stretch out after it. The
// order is read when a stroke starts: a stroke keeps the symmetry it began with.
//
// The model itself is in lib/streamers.js, shared with streamers-tiling.js (Figure 20).
//
// Interactive: deco studio, pick 3d/streamers.js, brush.
// Headless: deco run scriptals/3d/streamers.js --events scriptals/3d/events/streamers.json -o streamers.png

Engine.evalFile("lib/streamers.js")

function Rosette() {}
Rosette.iOrder = 6  // the menu's variable: --set iOrder=5

Engine.setSceneBBox(-3.4, 3.4, -3.4, 3.4, -1.2, 1.2)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)
streamersMenu(["Rosette", ["Symmetry", ["iOrder", Rosette.iOrder, "Rotational symmetry (copies):", [1, 16]]]])

startStreamers(function () {
  var symmetry = new Symmetry()
  symmetry.set(kSymmetryRotation, Rosette.iOrder, new Frame2())
  Engine.addModule(symmetry)
  return symmetry
})
