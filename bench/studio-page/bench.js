// Runs in the page: decodes the benchmark scene into the studio's SceneStore, then times, per
// frame, (a) a full repaint by the studio's SceneView (what a scene update costs: every module
// drawn), (b) a frame while panning (the view draws its cached bitmap moved), and (c) the baseline:
// the same ops drawn as one plain canvas path with one stroke. Each timing ends with a 1-pixel
// getImageData so the rasterisation is inside it. Then (d) a stroke's frame: an update appending
// 10 modules (100 primitives) onto the scene, decoded, applied and drawn.
// window.runBench(modules, frames) → {appendMs[], primitives, bytes, decodeMs, firstPaintMs,
// pageMs[], panMs[], baselineMs[], canvas, dpr}.
// Then the runner drives a pan session with real wheel input (run: bursts of moves with pauses
// longer than the view's 150 ms settle time between them); window.startSession() records, per
// frame the view draws, its time and, per wheel input, the delay from the event's timestamp to
// the end of the frame that shows it, as well as the page's long tasks and sharp repaints;
// window.endSession() → {frames: [{ms, inputs}], delays[], longTasks[], sharpMs[]}.
import { decodeFrame, opLength, OP } from '/static/dsf1.js';
import { SceneStore } from '/static/scene-store.js';
import { SceneView, sameView } from '/static/view.js';
import { benchScene } from '/bench/scene.js';

const canvas = document.getElementById('view');
const flush = (ctx) => ctx.getImageData(0, 0, 1, 1);

function baselinePaint(ctx, store, view) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = '#e9ecef';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.setTransform(...view.transform.canvasMatrix(view.dpr));
  ctx.lineWidth = 1 / view.transform.scale;
  ctx.strokeStyle = '#264d26';
  ctx.beginPath();
  for (const m of store.modules.values()) {
    const ops = m.ops;
    for (let at = 0; at < ops.length; at += opLength(ops, at)) {
      const op = ops[at];
      if (op === OP.polyline || op === OP.polygon) {
        for (let i = 0, n = ops[at + 1]; i < n; i++) (i ? ctx.lineTo : ctx.moveTo).call(ctx, ops[at + 2 + 2 * i], ops[at + 3 + 2 * i]);
      } else if (op === OP.circle) {
        ctx.moveTo(ops[at + 1] + ops[at + 3], ops[at + 2]);
        ctx.arc(ops[at + 1], ops[at + 2], ops[at + 3], 0, 2 * Math.PI);
      }
    }
  }
  ctx.stroke();
}

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));

window.runBench = async (modules, frames) => {
  const buffer = benchScene(modules);
  const store = new SceneStore();
  const view = new SceneView(canvas, store);
  let t = performance.now();
  store.apply(decodeFrame(buffer));
  const decodeMs = performance.now() - t;
  await nextFrame();
  view.transform.fit(store.sceneBBox, view.cssWidth, view.cssHeight, 24);
  view.fitted = true;
  view.cacheView = null;
  const ctx = canvas.getContext('2d');
  t = performance.now();
  view.draw();            // compiles every module's Path2D runs, then paints
  flush(ctx);
  const firstPaintMs = performance.now() - t;
  const pageMs = [], panMs = [], baselineMs = [];
  for (let i = 0; i < frames; i++) {
    view.transform.panBy(i % 2 ? -1 : 1, 0);
    await nextFrame();
    t = performance.now();
    view.draw();
    flush(ctx);
    panMs.push(performance.now() - t);
    await nextFrame();
    view.cacheView = null;   // as after a scene update
    t = performance.now();
    view.draw();
    flush(ctx);
    pageMs.push(performance.now() - t);
    await nextFrame();
    t = performance.now();
    baselinePaint(ctx, store, view);
    flush(ctx);
    baselineMs.push(performance.now() - t);
  }
  const appendMs = [];
  for (let i = 0; i < frames; i++) {
    const update = benchScene(10, { seed: 100 + i, firstId: modules + 1 + 10 * i, full: false, frame: 2 + i });
    await nextFrame();
    t = performance.now();
    store.apply(decodeFrame(update));
    view.sceneChanged();
    view.draw();
    flush(ctx);
    appendMs.push(performance.now() - t);
  }
  window.benchView = view;
  return { appendMs, primitives: store.primitiveCount(), bytes: buffer.byteLength, decodeMs, firstPaintMs, pageMs, panMs, baselineMs,
           canvas: [canvas.width, canvas.height], dpr: devicePixelRatio };
};
window.startSession = () => {
  const view = window.benchView, ctx = canvas.getContext('2d');
  const session = { frames: [], delays: [], longTasks: [], sharpMs: [] };
  let inputs = [], sharpStart = null;
  canvas.addEventListener('wheel', (e) => inputs.push(e.timeStamp));
  const sharpen = view.sharpen.bind(view);
  view.sharpen = () => { sharpen(); if (view.sharpening && sharpStart === null) sharpStart = performance.now(); };
  const draw = view.draw.bind(view);
  view.draw = () => {
    const t = performance.now();
    draw();
    flush(ctx);
    const end = performance.now();
    session.frames.push({ ms: end - t, inputs: inputs.length });
    for (const at of inputs) session.delays.push(end - at);
    inputs = [];
    if (!view.sharpening) {
      if (sharpStart !== null && view.cacheView && sameView(view.cacheView, view.transform)) session.sharpMs.push(end - sharpStart);
      sharpStart = null;
    }
  };
  const observer = new PerformanceObserver((list) => { for (const e of list.getEntries()) session.longTasks.push(e.duration); });
  observer.observe({ type: 'longtask' });
  window.endSession = () => { observer.disconnect(); view.draw = draw; view.sharpen = sharpen; return session; };
};
window.benchReady = true;
