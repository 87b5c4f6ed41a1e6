// The page's copy of the session's scene: module id → {renderId, handle, inactiveHandle, ops,
// bounds, primitives, parts}, the draw order and the scene window, kept current by applying decoded DSF1 updates
// (dsf1.js) in frame order, and the `image` messages' pictures (image-store.js: an image op's
// bounds need its picture's size, which arrives before the update that uses it). Pure (no DOM): the view draws from it, the tests read it. Bounds are
// axis-aligned boxes in scene units ({minX, minY, maxX, maxY}, null when a module draws nothing).
// Handles: the wire flags a whole module (bit0 handle, bit1 inactive handle), so a module that
// draws both an active handle and inactive handle geometry carries both bits. The page takes bit0
// as "has handles the user can pick" (picking is per primitive: `parts`, the boxes of a handle
// module's primitives) and bit1 alone as "inactive handles only" (drawn as such, never picked).

import { OP, SEG, opLength, forEachSegment, countPrimitives } from './dsf1.js';
import { ImageStore } from './image-store.js';

export class SceneStore {
  constructor(images = new ImageStore()) {
    this.images = images;  // key → picture of the image ops (op 8)
    this.modules = new Map();
    this.order = [];       // module ids in draw order, as last sent (plus ids that arrived since)
    this.sceneBBox = null;
    this.yDown = false;
    this.is3D = false;     // the ops are 3D ops (the 3D view draws them: view3d.js)
    this.zRange = null;    // [minz, maxz] of setSceneBBox in a 3D scene, else null
    this.frame = -1;
    this.primitives = 0;   // non-style ops of every module, kept as modules come and go
    this.version = 0;      // increases with every applied update: the view redraws when it moved
    this.appended = null;  // after apply: the ids the update appended when it only appended new
                           // modules at the end of the draw order, same window (the view paints just those), else null
  }

  clear() {
    this.modules.clear();
    this.primitives = 0;
    this.order = [];
    this.appended = null;
    this.version++;
  }

  // Applies one decoded frame; returns the ids whose drawing changed or went away.
  apply(update) {
    let appendOnly = !update.full && update.removed.length === 0 && update.order.length === 0 &&
      update.yDown === this.yDown && sameBox(update.sceneBBox, this.sceneBBox);
    if (update.full) { this.modules.clear(); this.order = []; this.primitives = 0; }
    const touched = [];
    for (const id of update.removed) {
      const gone = this.modules.get(id);
      if (!gone) continue;
      this.primitives -= gone.primitives;
      this.modules.delete(id);
      touched.push(id);
    }
    for (const m of update.changed) {
      const old = this.modules.get(m.id);
      if (old) { appendOnly = false; this.primitives -= old.primitives; }
      const isNew = !old;
      const primitives = countPrimitives(m.ops);
      this.primitives += primitives;
      const sizeOf = (key) => this.images.size(key);
      const parts = m.handle ? primitiveBounds(m.ops, sizeOf) : null;
      this.modules.set(m.id, { id: m.id, renderId: m.renderId, handle: m.handle, inactiveHandle: m.inactiveHandle,
                               ops: m.ops, bounds: parts ? parts.reduce(unionBounds, null) : opsBounds(m.ops, sizeOf), primitives, parts });
      if (isNew && update.order.length === 0) this.order.push(m.id);
      touched.push(m.id);
    }
    if (update.order.length > 0) this.order = update.order.slice();
    else if (update.removed.length > 0) this.order = this.order.filter((id) => this.modules.has(id));
    this.sceneBBox = update.sceneBBox;
    this.yDown = update.yDown;
    this.is3D = !!update.is3D;
    this.zRange = update.zRange ?? null;
    this.frame = update.frame;
    this.appended = appendOnly ? update.changed.map((m) => m.id) : null;
    this.version++;
    return touched;
  }

  // Modules in draw order: the sent order first, then any module the order does not name (by id).
  *drawOrder() {
    const seen = new Set();
    for (const id of this.order) {
      const m = this.modules.get(id);
      if (m && !seen.has(id)) { seen.add(id); yield m; }
    }
    if (seen.size === this.modules.size) return;
    const rest = [...this.modules.keys()].filter((id) => !seen.has(id)).sort((a, b) => a - b);
    for (const id of rest) yield this.modules.get(id);
  }

  primitiveCount() { return this.primitives; }

  // The union of every module's bounds (null for an empty scene).
  contentBounds() {
    let box = null;
    for (const m of this.modules.values()) box = unionBounds(box, m.bounds);
    return box;
  }

  // The handle under (x, y) by the server's pick rule (src/host/handle_picker.h, docs/studio-
  // protocol.md "Handles"): among the shapes drawn under a pick op 1, the last in draw order that
  // holds the point (closed shapes, even-odd) or lies within `radius` of it (outlines, open
  // shapes). The radius is the server's: 1 % of the scene box's longer side, else 0.05.
  // {module, part (its index in module.parts), bounds} or null.
  handleAt(x, y, radius = this.pickRadius()) {
    let hit = null;
    for (const m of this.drawOrder()) {
      if (!m.handle) continue;
      let pickable = false, part = -1;
      for (let at = 0; at < m.ops.length; at += opLength(m.ops, at)) {
        const op = m.ops[at];
        if (op === OP.style) continue;
        if (op === OP.pick) { pickable = m.ops[at + 1] !== 0; continue; }
        part++;
        if (pickable && opHits(m.ops, at, x, y, radius)) hit = { module: m, part, bounds: m.parts[part] };
      }
    }
    return hit;
  }

  pickRadius() {
    const b = this.sceneBBox;
    return b ? 0.01 * Math.max(b.maxX - b.minX, b.maxY - b.minY) : 0.05;
  }
}

// Whether the shape op at `at` is hit at (x, y) within `radius`, as the server's Picker tests what
// PathCanvas emits (the wire's shapes are those): Béziers as 32 chords, closed shapes by their
// inside too, images never.
export function opHits(ops, at, x, y, radius) {
  const r2 = radius * radius;
  const near = (ax, ay, bx, by) => segmentDistanceSquared(x, y, ax, ay, bx, by) <= r2;
  const rings = [];
  const point = (i) => [ops[i], ops[i + 1]];
  const cubic = (ring, p0, p1, p2, p3) => {
    for (let i = 1; i <= 32; i++) ring.push(bezierPoint(p0, p1, p2, p3, i / 32));
  };
  let closed = false;
  switch (ops[at]) {
    case OP.circle: return Math.hypot(ops[at + 1] - x, ops[at + 2] - y) <= Math.abs(ops[at + 3]) + radius;
    case OP.point: return Math.hypot(ops[at + 1] - x, ops[at + 2] - y) <= radius;
    case OP.polyline: case OP.polygon: {
      const ring = [];
      for (let i = 0, n = ops[at + 1]; i < n; i++) ring.push(point(at + 2 + 2 * i));
      rings.push(ring);
      closed = ops[at] === OP.polygon;
      break;
    }
    case OP.bezier: {
      const ring = [point(at + 1)];
      cubic(ring, point(at + 1), point(at + 3), point(at + 5), point(at + 7));
      rings.push(ring);
      break;
    }
    case OP.path:
      closed = ops[at + 1] !== 0;
      forEachSegment(ops, at, (code, s) => {
        if (code === SEG.move) rings.push([point(s + 1)]);
        else if (code === SEG.line) rings[rings.length - 1].push(point(s + 1));
        else if (code === SEG.cubic) {
          const ring = rings[rings.length - 1];
          cubic(ring, ring[ring.length - 1], point(s + 1), point(s + 3), point(s + 5));
        }
      });
      break;
    default: return false;
  }
  let inside = false;
  for (const ring of rings) {
    if (closed) ring.push(ring[0]);
    if (ring.length === 1 && Math.hypot(ring[0][0] - x, ring[0][1] - y) <= radius) return true;
    for (let i = 1; i < ring.length; i++) {
      const [ax, ay] = ring[i - 1], [bx, by] = ring[i];
      if (near(ax, ay, bx, by)) return true;
      if (closed && (ay > y) !== (by > y) && x < ax + (y - ay) * (bx - ax) / (by - ay)) inside = !inside;
    }
  }
  return inside;
}

function segmentDistanceSquared(px, py, ax, ay, bx, by) {
  const dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
  const t = length2 > 0 ? Math.min(1, Math.max(0, ((px - ax) * dx + (py - ay) * dy) / length2)) : 0;
  const ex = ax + t * dx - px, ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

// De Casteljau, as src/core/bezier.h evaluates a cubic.
function bezierPoint(p0, p1, p2, p3, t) {
  const lerp = (a, b) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
  const a = lerp(p0, p1), b = lerp(p1, p2), c = lerp(p2, p3);
  return lerp(lerp(a, b), lerp(b, c));
}

function sameBox(a, b) {
  return a === b || (a !== null && b !== null && a.minX === b.minX && a.minY === b.minY && a.maxX === b.maxX && a.maxY === b.maxY);
}

export function unionBounds(a, b) {
  if (!a) return b ? { ...b } : null;
  if (!b) return a;
  return { minX: Math.min(a.minX, b.minX), minY: Math.min(a.minY, b.minY),
           maxX: Math.max(a.maxX, b.maxX), maxY: Math.max(a.maxY, b.maxY) };
}

// The box around every point the op at `at` draws (bezier control points included: a safe
// bound); null for a style op. An image op's box is that of its picture's four corners mapped to
// the scene; sizeOf(key) → {width, height} (null when unknown: then only its origin).
export function opBounds(ops, at, sizeOf = () => null) {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const add = (x, y) => {
    if (x < minX) minX = x; if (x > maxX) maxX = x;
    if (y < minY) minY = y; if (y > maxY) maxY = y;
  };
  switch (ops[at]) {
    case OP.polyline: case OP.polygon:
      for (let i = 0, n = ops[at + 1]; i < n; i++) add(ops[at + 2 + 2 * i], ops[at + 3 + 2 * i]);
      break;
    case OP.circle: {
      const r = Math.abs(ops[at + 3]);
      add(ops[at + 1] - r, ops[at + 2] - r); add(ops[at + 1] + r, ops[at + 2] + r);
      break;
    }
    case OP.bezier:
      for (let i = 0; i < 4; i++) add(ops[at + 1 + 2 * i], ops[at + 2 + 2 * i]);
      break;
    case OP.point: add(ops[at + 1], ops[at + 2]); break;
    case OP.image: {
      const [xx, yx, xy, yy, x0, y0] = ops.subarray(at + 2, at + 8);
      const size = sizeOf(ops[at + 1]);
      const w = size ? size.width : 0, h = size ? size.height : 0;
      for (const [u, v] of [[0, 0], [w, 0], [0, h], [w, h]]) add(xx * u + xy * v + x0, yx * u + yy * v + y0);
      break;
    }
    case OP.path:
      forEachSegment(ops, at, (code, s) => {
        if (code === SEG.move || code === SEG.line) add(ops[s + 1], ops[s + 2]);
        else if (code === SEG.cubic) for (let i = 0; i < 3; i++) add(ops[s + 1 + 2 * i], ops[s + 2 + 2 * i]);
      });
      break;
    default: break;
  }
  return minX <= maxX ? { minX, minY, maxX, maxY } : null;
}

// The boxes of each primitive (non-style op) of an op list, in order.
export function primitiveBounds(ops, sizeOf) {
  const boxes = [];
  for (let at = 0; at < ops.length; at += opLength(ops, at)) if (ops[at] !== OP.style && ops[at] !== OP.pick) boxes.push(opBounds(ops, at, sizeOf));
  return boxes;
}

// The box around everything an op list draws (null when it draws nothing).
export function opsBounds(ops, sizeOf) {
  let box = null;
  for (let at = 0; at < ops.length; at += opLength(ops, at)) box = unionBounds(box, opBounds(ops, at, sizeOf));
  return box;
}
