// scriptals/paper/loop-subdivision.js with the pass timers of bench/scriptals/timing.js, for
// bench/loop: one "bench-pass step=K produce_ms=P render_ms=R" line per step on stderr.
Engine.evalFile("../scriptals/timing.js")
Engine.evalFile("../../scriptals/paper/loop-subdivision.js")
