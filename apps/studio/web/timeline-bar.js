// The timeline bar: the frames a scriptal made with RenderAPI.command(kCommandNextFrame)
// (docs/studio-protocol.md, `timeline`). Shown once the session reports timeline frames (state
// `timeline` > 0): a slider over the frames, the frame's number, and play-back, which shows the
// frames one after the other (kFps a second) and stops at the last. Each frame picked is a
// `timeline` message; the server answers with that frame's scene. The model drawing again (a
// step, a stroke) shows the live scene, and the slider goes to the last frame.

const kFps = 12;

export class TimelineBar {
  constructor(form, send) {
    this.form = form;
    this.send = send;
    this.slider = form.querySelector('input[type=range]');
    this.label = form.querySelector('output');
    this.playButton = form.querySelector('button');
    this.frames = 0;
    this.timer = null;
    this.slider.addEventListener('input', () => { this.stop(); this.show(Number(this.slider.value)); });
    this.playButton.addEventListener('click', () => (this.timer ? this.stop() : this.play()));
  }

  // From a `state` message: `timeline` frames, `timelineFrame` shown (null: the live scene, the last).
  update({ timeline = 0, timelineFrame = null }) {
    this.frames = timeline;
    this.form.hidden = timeline === 0;
    if (timeline === 0) { this.stop(); return; }
    this.slider.max = String(timeline - 1);
    const shown = timelineFrame ?? timeline - 1;
    if (!this.timer) this.slider.value = String(shown);
    this.label.textContent = `frame ${shown + 1} / ${timeline}`;
  }

  show(index) { this.send('timeline', { index }); }

  play() {
    if (this.frames === 0) return;
    let index = Number(this.slider.value) >= this.frames - 1 ? 0 : Number(this.slider.value);
    this.playButton.setAttribute('aria-pressed', 'true');
    this.playButton.textContent = 'Stop';
    const next = () => {
      this.slider.value = String(index);
      this.show(index);
      if (++index >= this.frames) this.stop();
    };
    next();
    if (this.frames > 1) this.timer = setInterval(next, 1000 / kFps);
  }

  stop() {
    if (this.timer) clearInterval(this.timer);
    this.timer = null;
    this.playButton.setAttribute('aria-pressed', 'false');
    this.playButton.textContent = 'Play frames';
  }
}
