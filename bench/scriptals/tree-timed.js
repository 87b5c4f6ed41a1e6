// Listing 1's tree without collisions (scriptals/paper/tree-unpruned.js) with the pass timers of timing.js.
Engine.evalFile("timing.js")
Engine.evalFile("../../scriptals/paper/tree-unpruned.js")
