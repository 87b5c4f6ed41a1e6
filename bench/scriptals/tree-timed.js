// Listing 1's tree (scriptals/paper/tree.js) with the pass timers of timing.js.
Engine.evalFile("timing.js")
Engine.evalFile("../../scriptals/paper/tree.js")
