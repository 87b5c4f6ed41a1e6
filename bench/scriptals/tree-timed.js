// Listing 1's tree (tree.js) with the pass timers of timing.js.
Engine.evalFile("timing.js")
Engine.evalFile("tree.js")
