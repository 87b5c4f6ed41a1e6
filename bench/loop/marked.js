// bench/loop/timed.js with the wall-clock time (Date.now, ms) of each pass's start on stderr,
// for bench/loop/profile: "bench-mark step=K produce=T0 render=T1" as each render pass begins,
// so that perf samples can be cut to step K's produce pass [T0, T1].
Engine.evalFile("timed.js")
var __benchTimedStartEach = StartEach, __benchTimedStartEachRender = StartEachRender, __benchMark0 = 0
StartEach = function () {
  __benchMark0 = Date.now()
  __benchTimedStartEach()
}
StartEachRender = function (api) {
  Engine.message("bench-mark step=", __benchStep + 0, " produce=", __benchMark0, " render=", Date.now())
  __benchTimedStartEachRender(api)
}
