// streamers-tiling.js — 3D streamers under a tiling symmetry (paper Section 9.4, Figure 20):
// the chasing streamers of streamers.js, each stroke repeated over the whole scene window by a
// wallpaper group in the z = 0 plane (a Symmetry of kSymmetryWallpaper…; the tiling keeps the
// copies that can touch the window of Engine.setSceneBBox). A few short strokes fill the plane
// with a woven lattice of tubes. The group (p4 by default) and the lattice's cell are read
// when a stroke starts.
//
// The model itself is in lib/streamers.js, shared with streamers.js (Figure 19).
//
// Interactive: deco studio, pick 3d/streamers-tiling.js, brush.
// Headless: deco run scriptals/3d/streamers-tiling.js --events scriptals/3d/events/streamers-tiling.json -o tiling.png

Engine.evalFile("lib/streamers.js")

var tilingGroups = {
  p4: kSymmetryWallpaperP4, p4m: kSymmetryWallpaperP4M, p4g: kSymmetryWallpaperP4G,
  p6: kSymmetryWallpaperP6, p6m: kSymmetryWallpaperP6M, p3: kSymmetryWallpaperP3,
  pmm: kSymmetryWallpaperPMM, cmm: kSymmetryWallpaperCMM, p2: kSymmetryWallpaperP2
}
var tilingNames = ["p4", "p4m", "p4g", "p6", "p6m", "p3", "pmm", "cmm", "p2"]

function Tiling() {}
Tiling.iGroup = 1    // the menu's variables: a drop-down, 1-based (--set iGroup=p6m)
Tiling.fCell = 3.2   // the lattice's step, scene units

Engine.setSceneBBox(-4.8, 4.8, -4.8, 4.8, -1.5, 1.5)
Engine.addEnvironment("Brush")
Engine.setParameter(kRunSimulation, 1)
streamersMenu(["Tiling", ["Tiling",
  ["iGroup", Tiling.iGroup, "Wallpaper group:", tilingNames],
  ["fCell", Tiling.fCell, "Cell:", [1, 5], 1, "units"]]])

startStreamers(function () {
  var symmetry = new Symmetry()
  symmetry.set(tilingGroups[tilingNames[Tiling.iGroup - 1]], Tiling.fCell, new Frame2())
  Engine.addModule(symmetry)
  return symmetry
})
