// One repaint of the view's cache bitmap (view.js): the background, the scene window drawn as a
// white page and every module but handles, at one view transform. It is painted whole (finish:
// after a scene update, when there is nothing else to show) or in slices of about SLICE_MS run
// as background tasks (inSlices: the sharp repaint after a pan or zoom), so that input and frames
// go first and a 100k-primitive scene never blocks the page for the whole repaint. A canvas
// records its drawing and rasterises it later, in one piece, so a slice paints in batches of
// about BATCH_PRIMITIVES and ends each with a 1-pixel read, which has the batch rasterised
// within the slice. Both ways make the same drawing calls in the same order on one context
// (reads change no pixel), so their pixels are the same. Modules an update appends while the
// slices run are painted at the end (append).

import { ModulePainter } from './scene-painter.js';

const SLICE_MS = 6;
const BATCH_PRIMITIVES = 256;

export const BACKGROUND = '#e9ecef';  // around the scene window (the view fills with it too)

// Runs `fn` once pending input and frames have had their turn (a plain task where the browser
// has no task scheduler).
const later = globalThis.scheduler?.postTask
  ? (fn) => { globalThis.scheduler.postTask(fn, { priority: 'background' }); }
  : (fn) => { setTimeout(fn, 0); };

export class CacheRepaint {
  // `canvas`: the bitmap to paint (the view's backing-store size); `transform`: the view's
  // ViewTransform, read now; `dpr`: device pixels per CSS pixel.
  constructor(canvas, store, transform, dpr) {
    const { scale, tx, ty } = transform;
    this.view = { scale, tx, ty };   // the transform the bitmap shows
    this.canvas = canvas;
    this.store = store;
    this.matrix = transform.canvasMatrix(dpr);
    this.dpr = dpr;
    this.modules = [...store.drawOrder()];
    this.next = -1;                  // -1: the background first, then the index of the next module
    this.painter = null;
    this.cancelled = false;
  }

  get done() { return this.next >= this.modules.length; }

  // Modules appended to the scene (after every module the repaint started with).
  append(modules) { for (const m of modules) this.modules.push(m); }

  // Paints batches until every module is painted or performance.now() passes `deadline`;
  // returns done.
  paintUntil(deadline) {
    if (this.next < 0) this.paintBackground();
    const ctx = this.painter.pen.ctx;
    while (!this.done && performance.now() < deadline) {
      for (let primitives = 0; !this.done && primitives < BATCH_PRIMITIVES;) {
        const m = this.modules[this.next++];
        this.painter.paint(m);
        primitives += m.primitives;
      }
      ctx.getImageData(0, 0, 1, 1);
    }
    return this.done;
  }

  finish() {
    if (this.next < 0) this.paintBackground();
    while (!this.done) this.painter.paint(this.modules[this.next++]);
    return this;
  }

  // Paints in slices, each a background task of about SLICE_MS, then calls onDone(this) unless
  // cancel() was called first.
  inSlices(onDone) {
    const slice = () => {
      if (this.cancelled) return;
      if (this.paintUntil(performance.now() + SLICE_MS)) onDone(this);
      else later(slice);
    };
    later(slice);
  }

  cancel() { this.cancelled = true; }

  paintBackground() {
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = BACKGROUND;
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.setTransform(...this.matrix);
    const box = this.store.sceneBBox;
    if (box) {
      ctx.shadowColor = 'rgba(0,0,0,0.18)';
      ctx.shadowBlur = 8 * this.dpr;
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(box.minX, box.minY, box.maxX - box.minX, box.maxY - box.minY);
      ctx.shadowColor = 'transparent';
      ctx.shadowBlur = 0;
    }
    this.painter = new ModulePainter(ctx, 1 / this.view.scale, this.store.images);
    this.next = 0;
  }
}
