// The 3D view of a 3D scene (the store's is3D; docs/studio-protocol.md, "3D scenes"): a WebGL
// canvas drawn by three.js on demand (one requestAnimationFrame per change), with the scriptal's
// lights or the CLI's default ones (deco-shading.js) and an orbit camera (orbit-camera.js)
// that starts at the CLI's default view. Each scene update rebuilds the objects of the modules it
// touched only (scene3d-objects.js). Gestures: left-drag brushes (the pointer mapped onto the
// plane through the scene box's centre facing the camera, with its z: onPointer(phase, event,
// canvasX, canvasY) and brushTransform), right-drag or Alt+left-drag orbits, middle-drag or Shift+right-drag pans, the wheel
// dollies; F (fit) goes back to the default view.

import * as THREE from './vendor/three/three.module.js';
import { LIGHTS_ID } from './dsf1.js';
import { lightUniforms, setLights, lightsOf, defaultLights } from './deco-shading.js';
import { moduleObject } from './scene3d-objects.js';
import { OrbitCamera } from './orbit-camera.js';

export const BACKGROUND = 0xe9ecef;

export class Scene3DView {
  constructor(canvas, store) {
    this.canvas = canvas;
    this.store = store;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setClearColor(BACKGROUND);
    this.scene = new THREE.Scene();
    this.orbit = new OrbitCamera();
    this.lights = lightUniforms();
    this.materials = new Map();
    this.objects = new Map();   // module id → THREE.Group
    this.sceneLights = [];      // the scriptal's (the LIGHTS_ID module), [] none
    this.fitted = false;
    this.dirty = false;
    this.drag = null;           // {pointerId, mode: 'brush'|'orbit'|'pan', x, y}
    this.onPointer = () => {};
    this.frames = 0;            // frames rendered (the benchmark reads it)
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.listen();
  }

  get active() { return !this.canvas.hidden; }

  resize() {
    const rect = this.canvas.getBoundingClientRect();
    if (rect.width < 1 || rect.height < 1) return;
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setSize(rect.width, rect.height, false);
    this.orbit.setAspect(rect.width / rect.height);
    this.invalidate();
  }

  invalidate() {
    if (this.dirty || !this.active) return;
    this.dirty = true;
    requestAnimationFrame(() => this.render());
  }

  // Every module's objects anew (a new store, or the view shown again).
  rebuild() {
    for (const id of [...this.objects.keys()]) this.drop(id);
    this.sceneChanged([...this.store.modules.keys()]);
  }

  drop(id) {
    const o = this.objects.get(id);
    if (!o) return;
    this.scene.remove(o);
    o.dispose();
    this.objects.delete(id);
  }

  // After a scene update: `touched` the module ids it changed or removed.
  sceneChanged(touched) {
    for (const id of touched) {
      this.drop(id);
      const m = this.store.modules.get(id);
      if (id === LIGHTS_ID) { this.sceneLights = m ? lightsOf(m.ops) : []; continue; }
      if (!m) continue;
      const o = moduleObject(m.ops, this.materials, this.lights);
      this.objects.set(id, o);
      this.scene.add(o);
    }
    for (const id of [...this.objects.keys()]) if (!this.store.modules.has(id)) this.drop(id);
    if (!this.fitted && this.objects.size) this.fit();
    this.invalidate();
  }

  // The scene box: setSceneBBox when it has a z range, else the bounds of what is drawn.
  sceneBox() {
    const b = this.store.sceneBBox, z = this.store.zRange;
    if (b && z) return new THREE.Box3(new THREE.Vector3(b.minX, b.minY, z[0]), new THREE.Vector3(b.maxX, b.maxY, z[1]));
    return new THREE.Box3().setFromObject(this.scene);
  }

  fit() {
    this.orbit.fit(this.sceneBox());
    this.fitted = true;
    this.invalidate();
  }

  render() {
    this.dirty = false;
    setLights(this.lights, this.sceneLights.length ? this.sceneLights : defaultLights(this.orbit.camera));
    this.renderer.render(this.scene, this.orbit.camera);
    this.frames++;
  }

  canvasPoint(e) {
    const r = this.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  // An object with screenToScene(canvasX, canvasY) → {x, y, z} on the brushing plane, for
  // pointer-input.js (null off the plane).
  get brushTransform() {
    return {
      screenToScene: (x, y) => {
        const r = this.canvas.getBoundingClientRect();
        return this.orbit.brushPoint((x / r.width) * 2 - 1, 1 - (y / r.height) * 2);
      },
    };
  }

  listen() {
    const c = this.canvas;
    c.addEventListener('contextmenu', (e) => e.preventDefault());
    c.addEventListener('pointerdown', (e) => {
      c.focus({ preventScroll: true });
      if (this.drag) return;
      const mode = e.button === 1 || (e.button === 2 && e.shiftKey) ? 'pan'
        : e.button === 2 || (e.button === 0 && e.altKey) ? 'orbit' : e.button === 0 ? 'brush' : null;
      if (!mode) return;
      this.drag = { pointerId: e.pointerId, mode, x: e.clientX, y: e.clientY };
      c.setPointerCapture(e.pointerId);
      if (mode === 'brush') this.onPointer('down', e, ...this.canvasPoint(e));
      else c.style.cursor = mode === 'pan' ? 'move' : 'grabbing';
      e.preventDefault();
    });
    c.addEventListener('pointermove', (e) => {
      const d = this.drag;
      if (!d || d.pointerId !== e.pointerId) return;
      if (d.mode === 'brush') {
        const events = e.getCoalescedEvents?.() ?? [];
        for (const sub of events.length ? events : [e]) this.onPointer('move', sub, ...this.canvasPoint(sub));
        return;
      }
      const dx = e.clientX - d.x, dy = e.clientY - d.y;
      d.x = e.clientX; d.y = e.clientY;
      if (d.mode === 'orbit') this.orbit.orbit(dx, dy);
      else this.orbit.pan(dx, dy, c.getBoundingClientRect().height);
      this.invalidate();
    });
    const end = (e) => {
      const d = this.drag;
      if (!d || d.pointerId !== e.pointerId) return;
      this.drag = null;
      c.style.cursor = 'crosshair';
      if (d.mode === 'brush') this.onPointer('up', e, ...this.canvasPoint(e));
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      const pixels = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaMode === 2 ? e.deltaY * 400 : e.deltaY;
      this.orbit.dolly(Math.exp(pixels * 0.0015));
      this.invalidate();
    }, { passive: false });
  }
}
