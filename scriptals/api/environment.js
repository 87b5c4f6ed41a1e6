// environment.js — environments (paper Section 6; docs/scriptal-api.md "Environments", "Module
// callbacks").
//
// A tree like Listing 1's that thins itself out where it gets crowded, using the example
// environmental library Density (examples/environments/density.cpp), which counts the
// primitives rendered into it per square cell. What it shows:
//   - Engine.addEnvironment("Density") defines the global EnvironmentDensity; a second
//     instance of the same library under another object name is independent of the first;
//   - an environment is a RenderAPI: `this.render(env, 1)` draws the module's line into it
//     (the second argument says "for an environment"), with the module's frame applied;
//   - after each produce pass the engine calls environmentDensity(engine, environment) on every
//     module that defines it — here in a seeded random order (kRandomEnvironment);
//   - a registered method (EnvironmentDensity.count) and query() (name/value pairs → object);
//   - delayedQuery(point, object, "method", params…): the environment answers once all modules
//     have asked, most crowded cell first, so the crowded cells are thinned before the others;
//   - removing a module tells every environment, so the counts go down as branches go;
//   - commonQuery on EnvironmentCoarse serves the modules, which have no environmentCoarse;
//   - setParamValue / getMenu, and an environment's own drawing (the coarse cells' outlines).
//
// Run: deco run scriptals/api/environment.js --env-path build/environments --steps 7 -o environment.svg
//      (the library is searched in the --env-path folders, DECO_ENV_PATH and the install folder,
//      never in the scriptal's own folder)

function Branch(frame, depth) {
  this.frame = frame
  this.depth = depth
}

Branch.prototype.produce = function (engine) {
  if (this.depth >= 8) return kDontCallAgain
  for (var side = -1; side <= 1; side += 2) {
    var f = new Frame2(this.frame)
    f.advance(1)
    f.rotateDeg(-side * 28)
    engine.addModule(new Branch(f, this.depth + 1))
  }
  return kDontCallAgain
}

Branch.prototype.render = function (api, byEnvironment) {
  if (byEnvironment !== 1) api.Color(kStrokeColor, 0.15, 0.25 + 0.07 * this.depth, 0.15)
  api.Line()
}

// The middle of the branch's line, where Density counts it.
Branch.prototype.middle = function () {
  return new Vector2(this.frame.px + 0.5 * this.frame.hx, this.frame.py + 0.5 * this.frame.hy)
}

// Register the line, then ask to be judged when every new branch has registered.
Branch.prototype.environmentDensity = function (engine, environment) {
  this.render(environment, 1)
  environment.delayedQuery(this.middle(), this, "judge", engine)
  return kDontCallAgain
}

// Called by Density, most crowded cell first; the count is taken again, as branches judged
// before this one may have gone.
Branch.prototype.judge = function (engine, countWhenAsked) {
  if (EnvironmentDensity.count(this.middle()) > 2) engine.removeModule(this)
}

Engine.addEnvironment("Density")
Engine.addEnvironment("Density", "EnvironmentCoarse", kEnvDontProcessEvents)
EnvironmentDensity.setParamValue("cell", 0.75)
EnvironmentCoarse.setParamValue("cell", 3)
EnvironmentCoarse.setParamValue("show", 1)

// Serves every module for EnvironmentCoarse (none defines environmentCoarse).
EnvironmentCoarse.prototype.commonQuery = function (module, engine) {
  module.render(this, 1)
  return kDontCallAgain
}

Engine.setParameter(kRandomEnvironment, 1)
Engine.addModule(new Branch(new Frame2(), 0))
Engine.setSceneBBox(-6, 6, 0, 9)

// After the last step: what the environments hold.
var steps = 0
function StartEachRender() {
  if (++steps < 7) return
  var fine = EnvironmentDensity.query(), coarse = EnvironmentCoarse.query()
  Engine.message("Density: ", fine.primitives, " lines in ", fine.cells, " cells; Coarse: ",
                 coarse.primitives, " lines in ", coarse.cells, " cells; menu: ",
                 EnvironmentCoarse.getMenu().map(function (item) { return item.name }).join(", "))
}
