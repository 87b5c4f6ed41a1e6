// Pass timing from inside a scriptal, for bench/growth. The engine calls StartEach before each
// produce pass and StartEachRender / EndEachRender around each render pass (docs/scriptal-api.md
// "Global functions the engine calls by name"), so
//   produce = StartEachRender - StartEach,  render = EndEachRender - StartEachRender.
// Each step prints one line to stderr (Engine.message):
//   bench-pass step=K produce_ms=P render_ms=R
// Date.now() has millisecond resolution; bench/growth reads only the large final steps.

var __benchT0 = 0, __benchT1 = 0, __benchStep = 0

function StartEach() {
  __benchStep = __benchStep + 1
  __benchT0 = Date.now()
}

function StartEachRender(api) {
  __benchT1 = Date.now()
}

function EndEachRender(api) {
  var t2 = Date.now()
  Engine.message("bench-pass step=", __benchStep, " produce_ms=", __benchT1 - __benchT0,
                 " render_ms=", t2 - __benchT1)
}
