// scriptals/paper/lsystem.js with pass marks for bench/lsystem/run: "lsystem-mark produce-begin K"
// (StartEach) and "lsystem-mark produce-end K MS" (StartEachRender, MS the pass's wall time by
// Date.now()) on stderr; the driver reads the process's CPU time as each line arrives.
var __lsystemStep = 0, __lsystemT0 = 0

function StartEach() {
  __lsystemStep = __lsystemStep + 1
  Engine.message("lsystem-mark produce-begin ", __lsystemStep)
  __lsystemT0 = Date.now()
}

function StartEachRender(api) {
  Engine.message("lsystem-mark produce-end ", __lsystemStep, " ", Date.now() - __lsystemT0)
}

Engine.evalFile("../../scriptals/paper/lsystem.js")
