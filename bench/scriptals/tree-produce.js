// Listing 1's tree without collisions (scriptals/paper/tree-unpruned.js) without a render method: the engine skips the
// render pass for every module, so a run costs load + produce passes (+ writing an empty
// drawing). A cross-check of the in-scriptal produce timing by whole-process wall time
// (bench/growth, "produce-only").
Engine.evalFile("timing.js")
Engine.evalFile("../../scriptals/paper/tree-unpruned.js")
// The engine notes a module's methods when it is added: start again with render gone.
delete ModuleLine.prototype.render
Engine.clearModules()
Engine.addModule(new ModuleLine(new Frame2()))
