// tree-unpruned.js — Listing 1 (tree.js) without its collision test: the same modules, with
// the environmentCollision method taken away, so no line is ever removed and each step adds
// one generation: after N steps the tree has 2^(N+1) - 1 lines, overlapping. Give --steps:
// left to run until it stops, the tree would double every step until the module limit
// (--max-modules) ends the run. The L-system of Listing 2 (lsystem.js) draws the same tree, a
// test checks, so both show the same window: the whole tree of 8 steps, wider than tree.js's
// (with collision it never spreads so far). The benchmarks in bench/ grow this one.
//
// Run: deco run scriptals/paper/tree-unpruned.js --steps 8 -o tree.svg

Engine.evalFile("tree.js")
// The engine notes a module's methods when it is added: start again with the method gone.
delete ModuleLine.prototype.environmentCollision
Engine.clearModules()
initialModule1 = new ModuleLine(new Frame2())  // tree.js's global names the new first module
Engine.addModule(initialModule1)
Engine.setSceneBBox(-8, 8, -3, 9)
