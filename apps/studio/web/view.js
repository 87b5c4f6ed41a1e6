// The 2D canvas view of the scene: a devicePixelRatio backing store (sharp on retina screens),
// redraw on demand (one requestAnimationFrame per change), the scene window drawn as a white
// page, pan (Space+drag, middle-button drag, two-finger scroll), zoom about the pointer (wheel,
// Ctrl+wheel/pinch), fit. Pointer input that is not a pan goes to onPointer(phase, event, x, y)
// with canvas-relative CSS coordinates; the hovered handle is highlighted and gets a grab cursor.
// Overlays (e.g. shapes to click into) register with addOverlay(paint(ctx, unit, hoverScene)).
// The scene (all but handles and overlays) is painted into a cache bitmap; while the view only
// pans or zooms the cache is drawn moved and scaled, and 150 ms after the last move it is
// repainted sharp in slices between frames into a spare bitmap (cache-repaint.js), which replaces
// the cache when complete; the next move gives that repaint up. A scene update repaints the cache
// at once, or, when it only appended modules, paints just those onto the cache (and the spare).

import { ViewTransform } from './view-transform.js';
import { paintModules, paintHandles } from './scene-painter.js';
import { CacheRepaint, BACKGROUND } from './cache-repaint.js';

const SETTLE_MS = 150;

// Whether two view transforms ({scale, tx, ty}) show the scene alike.
export const sameView = (a, b) => a.scale === b.scale && a.tx === b.tx && a.ty === b.ty;

export class SceneView {
  constructor(canvas, store) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.store = store;
    this.transform = new ViewTransform();
    this.overlays = [];
    this.onPointer = () => {};
    this.hoverHandle = null;
    this.hoverScene = null;
    this.spaceHeld = false;
    this.pannedWithSpace = false;
    this.panning = null;        // {pointerId, x, y} during a pan
    this.brushing = null;       // pointerId during a stroke
    this.fitted = false;
    this.dirty = false;
    // The cache bitmaps are read a pixel at a time (cache-repaint.js): rasterised on the CPU.
    const bitmap = () => { const b = document.createElement('canvas'); b.getContext('2d', { willReadFrequently: true }); return b; };
    this.cache = bitmap();
    this.cacheView = null;       // {scale, tx, ty} the cache was painted at; null: repaint it
    this.spare = bitmap();       // what the sharp repaint paints into, then the cache
    this.sharpening = null;      // the CacheRepaint of the spare in progress, or null
    this.settleTimer = null;
    this.cssWidth = 0;
    this.cssHeight = 0;
    this.dpr = 1;
    this.resize();
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.watchPixelRatio();
    this.listen();
  }

  // A window moved to a screen of another density: a new backing store (the query is made anew
  // for each ratio).
  watchPixelRatio() {
    matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', () => {
      this.resize();
      this.watchPixelRatio();
    }, { once: true });
  }

  resize() {
    const rect = this.canvas.getBoundingClientRect();
    this.dpr = window.devicePixelRatio || 1;
    this.cssWidth = Math.max(1, rect.width);
    this.cssHeight = Math.max(1, rect.height);
    const w = Math.round(this.cssWidth * this.dpr), h = Math.round(this.cssHeight * this.dpr);
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w; this.canvas.height = h;
      this.cache.width = w; this.cache.height = h;
      this.spare.width = w; this.spare.height = h;
      // The spare's memory taken now, with the cache's repaint, not in the first slice of the
      // first sharp repaint (~100 ms at 2560 × 1600).
      const spare = this.spare.getContext('2d');
      spare.fillRect(0, 0, w, h);
      spare.getImageData(0, 0, 1, 1);
      this.cacheView = null;
    }
    if (!this.fitted) this.fit(); else this.invalidate();
  }

  invalidate() {
    if (this.dirty) return;
    this.dirty = true;
    requestAnimationFrame(() => this.draw());
  }

  // Frames the scene window (or, without one, what is drawn); y direction from the scene.
  fit() {
    this.transform.yDown = this.store.yDown;
    const box = this.store.sceneBBox ?? this.store.contentBounds();
    if (box) { this.transform.fit(box, this.cssWidth, this.cssHeight, 24); this.fitted = true; }
    this.invalidate();
  }

  // A picture of an image op arrived (decoded): the cache is painted anew.
  imagesChanged() {
    this.cacheView = null;
    this.invalidate();
  }

  // Called after each scene update: the first frame with a window fits the view.
  sceneChanged() {
    if (this.transform.yDown !== this.store.yDown) { this.transform.yDown = this.store.yDown; this.fitted = false; }
    if (this.store.appended && this.cacheView) this.appendToCache(this.store.appended);
    else this.cacheView = null;
    if (!this.fitted) this.fit(); else this.invalidate();
  }

  // Paints newly appended modules onto the cache at the transform it was painted with, and
  // has the sharp repaint in progress paint them too.
  appendToCache(ids) {
    const c = this.cacheView;
    const modules = ids.map((id) => this.store.modules.get(id));
    const ctx = this.cache.getContext('2d');
    ctx.setTransform(this.dpr * c.scale, 0, 0, this.dpr * this.transform.ySign * c.scale, this.dpr * c.tx, this.dpr * c.ty);
    paintModules(ctx, modules, 1 / c.scale, this.store.images);
    this.sharpening?.append(modules);
  }

  // Paints the scene into the cache at the current transform, at once.
  repaintCache() {
    this.stopSharpening();
    this.cacheView = new CacheRepaint(this.cache, this.store, this.transform, this.dpr).finish().view;
  }

  // The view settled after a move: the spare is painted at the current transform in slices and
  // then becomes the cache, unless the cache was replaced or dropped meanwhile (a scene update).
  sharpen() {
    const base = this.cacheView;
    if (!base || sameView(base, this.transform) || this.sharpening) return;
    const job = this.sharpening = new CacheRepaint(this.spare, this.store, this.transform, this.dpr);
    job.inSlices(() => {
      this.sharpening = null;
      if (this.cacheView !== base) return;
      [this.cache, this.spare] = [this.spare, this.cache];
      this.cacheView = job.view;
      this.invalidate();
    });
  }

  stopSharpening() {
    this.sharpening?.cancel();
    this.sharpening = null;
  }

  draw() {
    this.dirty = false;
    const t = this.transform;
    if (this.sharpening && !sameView(this.sharpening.view, t)) this.stopSharpening();
    const c = this.cacheView;
    const moved = c && !sameView(c, t);
    if (!c) this.repaintCache();
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (moved) {
      // The cache, moved and scaled to the current view, until the view settles; by nearest
      // pixels (resampling 2560 × 1600 pixels costs a CPU canvas ~35 ms a frame, this ~2 ms).
      ctx.fillStyle = BACKGROUND;
      ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
      const k = t.scale / c.scale;
      ctx.setTransform(k, 0, 0, k, this.dpr * (t.tx - k * c.tx), this.dpr * (t.ty - k * c.ty));
      ctx.imageSmoothingEnabled = false;
      if (!this.sharpening) {
        clearTimeout(this.settleTimer);
        this.settleTimer = setTimeout(() => this.sharpen(), SETTLE_MS);
      }
    }
    ctx.drawImage(this.cache, 0, 0);
    ctx.imageSmoothingEnabled = true;
    ctx.setTransform(...t.canvasMatrix(this.dpr));
    const unit = 1 / t.scale;
    paintHandles(ctx, this.store, unit, this.hoverHandle);
    for (const paint of this.overlays) paint(ctx, unit, this.hoverScene);
  }

  addOverlay(paint) { this.overlays.push(paint); this.invalidate(); }

  canvasPoint(event) {
    const rect = this.canvas.getBoundingClientRect();
    return { x: event.clientX - rect.left, y: event.clientY - rect.top };
  }

  listen() {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => {
      c.focus({ preventScroll: true });
      const p = this.canvasPoint(e);
      if (e.button === 1 || (e.button === 0 && this.spaceHeld)) {
        this.panning = { pointerId: e.pointerId, x: p.x, y: p.y };
        if (this.spaceHeld) this.pannedWithSpace = true;
        c.setPointerCapture(e.pointerId);
        c.style.cursor = 'grabbing';
        e.preventDefault();
        return;
      }
      if (e.button !== 0 || this.brushing !== null) return;
      this.brushing = e.pointerId;
      c.setPointerCapture(e.pointerId);
      if (this.hoverHandle) c.style.cursor = 'grabbing';
      this.onPointer('down', e, p.x, p.y);
      e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      const p = this.canvasPoint(e);
      if (this.panning && e.pointerId === this.panning.pointerId) {
        this.transform.panBy(p.x - this.panning.x, p.y - this.panning.y);
        this.panning.x = p.x; this.panning.y = p.y;
        this.invalidate();
        return;
      }
      const s = this.transform.screenToScene(p.x, p.y);
      this.hoverScene = s;
      if (this.brushing === e.pointerId) {
        // Coalesced events keep a fast stroke's full resolution.
        const events = e.getCoalescedEvents?.() ?? [];
        for (const sub of events.length ? events : [e]) {
          const q = this.canvasPoint(sub);
          this.onPointer('move', sub, q.x, q.y);
        }
        return;
      }
      const hit = this.store.handleAt(s.x, s.y);  // the server's pick rule and radius
      const key = (h) => (h ? `${h.module.id}:${h.part}` : '');
      if (key(hit) !== key(this.hoverHandle)) this.invalidate();
      this.hoverHandle = hit;
      c.style.cursor = this.spaceHeld ? 'grab' : hit ? 'grab' : 'crosshair';
      if (this.overlays.length) this.invalidate();
    });
    const end = (e) => {
      if (this.panning && e.pointerId === this.panning.pointerId) {
        this.panning = null;
        c.style.cursor = this.spaceHeld ? 'grab' : 'crosshair';
        return;
      }
      if (this.brushing !== e.pointerId) return;
      this.brushing = null;
      const p = this.canvasPoint(e);
      this.onPointer('up', e, p.x, p.y);
      c.style.cursor = this.hoverHandle ? 'grab' : 'crosshair';
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener('pointerleave', () => { this.hoverScene = null; if (this.overlays.length) this.invalidate(); });
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      const p = this.canvasPoint(e);
      const pixels = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaMode === 2 ? e.deltaY * this.cssHeight : e.deltaY;
      if (e.ctrlKey || e.deltaMode !== 0 || Math.abs(e.deltaX) < 1e-9) {
        this.transform.zoomAbout(p.x, p.y, Math.exp(-pixels * (e.ctrlKey ? 0.01 : 0.0015)));
      } else {
        this.transform.panBy(-e.deltaX, -e.deltaY);   // a touchpad's two-finger scroll
      }
      this.invalidate();
    }, { passive: false });
    c.addEventListener('auxclick', (e) => { if (e.button === 1) e.preventDefault(); });
  }

  // Space held: a drag pans. On release, returns whether a pan happened while it was held (the
  // app toggles play/pause on a tap only).
  setSpaceHeld(held) {
    const panned = this.pannedWithSpace;
    this.spaceHeld = held;
    this.pannedWithSpace = false;
    if (!this.panning) this.canvas.style.cursor = held ? 'grab' : 'crosshair';
    return !held && panned;
  }
}
