// Listing 1's tree without collisions (scriptals/paper/tree-unpruned.js) with the pass timers of timing.js, under a
// rotational symmetry of order 6 (bench/symmetry): every module joins it (kUpdateTopology).
Engine.evalFile("timing.js")
Engine.evalFile("../../scriptals/paper/tree-unpruned.js")
var benchSymmetry = new Symmetry
benchSymmetry.set(kSymmetryRotation, 6)
Engine.addModule(benchSymmetry)
benchSymmetry.addModule(initialModule1)
