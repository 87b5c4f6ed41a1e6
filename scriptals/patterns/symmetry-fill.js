// symmetry-fill.js — Symmetry Fill (paper Figure 17): one copy of the pattern, the motif, repeated
// over the area by any of the 17 wallpaper groups. Unlike the other pattern scriptals this one
// draws from a module, not from its top level: pattern fills run modules too, and the Symmetry
// object (paper Section 5.2) repeats the motif module's render calls under each of its
// transforms. Flash-style menu (Engine.makeMenu, owner `symmetry`), the group a drop-down.
//
// What it shows: a module's render(api) drawing pattern.render(api) in a fill; new Symmetry,
// set(kSymmetryWallpaper…, uStep[, vStep], frame) over the y-down scene of the area (0…kpsSize,
// declared with Engine.setSceneBBox so that only the copies touching the area are made), the
// motif placed off every mirror and rotation centre so that the group shows.
//
// Run: deco fill scriptals/patterns/symmetry-fill.js --pattern scriptals/patterns/tile.png \
//        --size 512x512 -o symmetry.png --set iGroup=p4g --set fCell=3

var groupNames = ["p1", "p2", "pm", "pg", "cm", "pmm", "pmg", "pgg", "cmm", "p4", "p4m", "p4g",
                  "p3", "p3m1", "p31m", "p6", "p6m"]
var groupTypes = [kSymmetryWallpaperP1, kSymmetryWallpaperP2, kSymmetryWallpaperPM, kSymmetryWallpaperPG,
                  kSymmetryWallpaperCM, kSymmetryWallpaperPMM, kSymmetryWallpaperPMG, kSymmetryWallpaperPGG,
                  kSymmetryWallpaperCMM, kSymmetryWallpaperP4, kSymmetryWallpaperP4M, kSymmetryWallpaperP4G,
                  kSymmetryWallpaperP3, kSymmetryWallpaperP3M1, kSymmetryWallpaperP31M, kSymmetryWallpaperP6,
                  kSymmetryWallpaperP6M]

var settings = {}
Engine.makeMenu(settings, ["Symmetry Fill",
  ["iGroup", 11, "Wallpaper group", groupNames],
  ["fCell", 2.5, "Lattice step (pattern sizes)", [1, 20], 2],
  ["fScale", 0.8, "Motif scale", [0.05, 8], 2],
  ["fAngle", 20, "Motif turn", [-180, 180], 0, "degrees"]])

var pattern = RenderAPI.getParameter(kpsPattern)
var patternSize = pattern.getSize()
var area = RenderAPI.getParameter(kpsSize)
var step = Math.max(patternSize.x, patternSize.y) * settings.fCell
Engine.setSceneBBox(0, area.x, 0, area.y)

// The motif: the pattern at its frame, drawn by the engine's render pass.
function Motif(frame) { this.frame = frame }
Motif.prototype.produce = function () { return kDontCallAgain }
Motif.prototype.render = function (api) {
  api.scale(settings.fScale)
  pattern.render(api)
}

var symmetry = new Symmetry
Engine.addModule(symmetry)
var lattice = new Frame2
var name = groupNames[settings.iGroup - 1]
var type = groupTypes[settings.iGroup - 1]
if (name.charAt(1) >= "3" && name.charAt(1) <= "6") symmetry.set(type, step, lattice)   // square or hexagonal
else symmetry.set(type, step, step * 0.8, lattice)
var motifFrame = new Frame2
motifFrame.setPosition(step * 0.3, step * 0.22)
motifFrame.rotateDeg(-settings.fAngle)   // y down: clockwise on screen
symmetry.addModule(Engine.addModule(new Motif(motifFrame)))
