// frames.js — the Flash timeline the animation tools draw into (fire.js, smoke.js,
// particles.js; included with Engine.evalFile("lib/frames.js")).
//
// Frames: every animation module calls Frames.draws() in the produce of each step whose render
// pass draws one of its frames. The first such call of a step ends the frame before it
// (RenderAPI.command(kCommandNextFrame, kEmptyFrame): the next timeline frame starts empty), so
// a timeline frame holds one step of every animation running, a step that draws nothing makes
// no frame, and the last frame is never an empty one. Only a renderer named "Flash" keeps
// frames (the guard of the shipped tools; deco run and the studio are Flash-style hosts). The
// tool's StartEach calls Frames.startEach().

var Frames = {
  timeline: RenderAPI.getParameter(kRenderAPIname) == "Flash",
  step: 0,      // simulation steps begun
  drawing: -1,  // the step whose frame is the current one (-1: none drawn yet)
  startEach: function () { this.step++ },
  draws: function () {
    if (this.drawing === this.step) return
    if (this.drawing >= 0 && this.timeline) RenderAPI.command(kCommandNextFrame, kEmptyFrame)
    this.drawing = this.step
  }
}
