// Breakdown variant (bench/growth --breakdown): the tree's module list without any model work.
// Modules have no frame, produce only adds two children, render draws nothing. What remains is
// the engine's per-module plumbing: the C++ → JS call of each produce and render, the
// Engine.addModule crossing into C++, the command-stream flushes and the call-again results.
Engine.evalFile("timing.js")

function ModuleBare() {}

ModuleBare.prototype.produce = function (engine) {
  engine.addModule(new ModuleBare())
  engine.addModule(new ModuleBare())
  return kDontCallAgain
}

ModuleBare.prototype.render = function (renderapi) {}

Engine.addModule(new ModuleBare())
