// The 2D canvas view of the scene: a devicePixelRatio backing store (sharp on retina screens),
// redraw on demand (one requestAnimationFrame per change), the scene window drawn as a white
// page, pan (Space+drag, middle-button drag, two-finger scroll), zoom about the pointer (wheel,
// Ctrl+wheel/pinch), fit. Pointer input that is not a pan goes to onPointer(phase, event, x, y)
// with canvas-relative CSS coordinates; the hovered handle is highlighted and gets a grab cursor.
// Overlays (e.g. shapes to click into) register with addOverlay(paint(ctx, unit, hoverScene)).
// The scene (all but handles and overlays) is painted into a cache bitmap; while the view only
// pans or zooms the cache is drawn moved and scaled, and repainted sharp 150 ms after the last
// move. A scene update repaints it at once, or, when it only appended modules, paints just those
// onto the cache.

import { ViewTransform } from './view-transform.js';
import { paintScene, paintModules, paintHandles } from './scene-painter.js';

const SETTLE_MS = 150;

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
    this.cache = document.createElement('canvas');
    this.cacheCtx = this.cache.getContext('2d');
    this.cacheView = null;       // {scale, tx, ty} the cache was painted at; null: repaint it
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

  // Paints newly appended modules onto the cache at the transform it was painted with.
  appendToCache(ids) {
    const c = this.cacheView;
    const ctx = this.cacheCtx;
    ctx.setTransform(this.dpr * c.scale, 0, 0, this.dpr * this.transform.ySign * c.scale, this.dpr * c.tx, this.dpr * c.ty);
    paintModules(ctx, ids.map((id) => this.store.modules.get(id)), 1 / c.scale, this.store.images);
  }

  // Paints the scene (background, scene window, every module but handles) into the cache.
  repaintCache() {
    const ctx = this.cacheCtx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#e9ecef';
    ctx.fillRect(0, 0, this.cache.width, this.cache.height);
    ctx.setTransform(...this.transform.canvasMatrix(this.dpr));
    const box = this.store.sceneBBox;
    if (box) {
      ctx.shadowColor = 'rgba(0,0,0,0.18)';
      ctx.shadowBlur = 8 * this.dpr;
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(box.minX, box.minY, box.maxX - box.minX, box.maxY - box.minY);
      ctx.shadowColor = 'transparent';
      ctx.shadowBlur = 0;
    }
    paintScene(ctx, this.store, 1 / this.transform.scale);
    const { scale, tx, ty } = this.transform;
    this.cacheView = { scale, tx, ty };
  }

  draw() {
    this.dirty = false;
    const t = this.transform, c = this.cacheView;
    const moved = c && (c.scale !== t.scale || c.tx !== t.tx || c.ty !== t.ty);
    if (!c) this.repaintCache();
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (moved) {
      // The cache, moved and scaled to the current view, until the view settles.
      ctx.fillStyle = '#e9ecef';
      ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
      const k = t.scale / c.scale;
      ctx.setTransform(k, 0, 0, k, this.dpr * (t.tx - k * c.tx), this.dpr * (t.ty - k * c.ty));
      clearTimeout(this.settleTimer);
      this.settleTimer = setTimeout(() => { this.cacheView = null; this.invalidate(); }, SETTLE_MS);
    }
    ctx.drawImage(this.cache, 0, 0);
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
