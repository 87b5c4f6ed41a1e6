// Draws a SceneStore's modules onto a 2D canvas context whose transform maps scene units to
// device pixels (view-transform.js canvasMatrix). Each module's ops are compiled once into Path2D
// runs (cached per ops array) and replayed every frame. Line widths are output pixels whatever the
// zoom (non-scaling): the width is divided by the current px-per-unit scale; round caps, miter
// joins with limit 4, as the SVG export (docs/studio-protocol.md, "Ops"). Runs merge only where
// merging cannot change the picture: consecutive strokes of one opaque style, and consecutive
// fills of one opaque style without a stroke. Handles get a distinct overlay (handleStyle). An
// image op (8) draws its picture (image-store.js, by key) with the op's pixel-to-scene map composed
// with the context's transform; a picture whose bitmap is not decoded yet is skipped (the page
// repaints when it arrives).

import { OP, SEG, opLength, forEachSegment } from './dsf1.js';

const DEFAULT_STYLE = Object.freeze({ stroke: 'rgba(0,0,0,1)', fill: null, width: 1, strokeOpaque: true, fillOpaque: false, key: 'default' });

function rgba(r, g, b, a) {
  const c = (v) => Math.round(Math.min(1, Math.max(0, v)) * 255);
  return `rgba(${c(r)},${c(g)},${c(b)},${Math.min(1, Math.max(0, a))})`;
}

function styleFrom(ops, at) {
  const strokeA = ops[at + 4], fillA = ops[at + 8], width = ops[at + 9];
  const stroke = strokeA > 0 && width > 0 ? rgba(ops[at + 1], ops[at + 2], ops[at + 3], strokeA) : null;
  const fill = fillA > 0 ? rgba(ops[at + 5], ops[at + 6], ops[at + 7], fillA) : null;
  return { stroke, fill, width, strokeOpaque: strokeA >= 1, fillOpaque: fillA >= 1, key: `${stroke}|${fill}|${width}` };
}

// ops → [{path: Path2D, style, mode: 'stroke' | 'shape' (fill, then stroke) | 'points', points}]
export function compileOps(ops) {
  const runs = [];
  let style = DEFAULT_STYLE;
  let run = null;
  const open = (mode, mergeable) => {
    if (run && mergeable && run.mode === mode && run.style === style && run.mergeable) return run;
    run = { path: new Path2D(), style, mode, mergeable, points: null };
    runs.push(run);
    return run;
  };
  for (let at = 0; at < ops.length; at += opLength(ops, at)) {
    switch (ops[at]) {
      case OP.style: style = styleFrom(ops, at); run = null; break;
      case OP.polyline: {
        if (!style.stroke) break;
        const p = open('stroke', style.strokeOpaque).path;
        const n = ops[at + 1];
        for (let i = 0; i < n; i++) (i ? p.lineTo : p.moveTo).call(p, ops[at + 2 + 2 * i], ops[at + 3 + 2 * i]);
        break;
      }
      case OP.bezier: {
        if (!style.stroke) break;
        const p = open('stroke', style.strokeOpaque).path;
        p.moveTo(ops[at + 1], ops[at + 2]);
        p.bezierCurveTo(ops[at + 3], ops[at + 4], ops[at + 5], ops[at + 6], ops[at + 7], ops[at + 8]);
        break;
      }
      case OP.polygon: case OP.circle: {
        if (!style.stroke && !style.fill) break;
        const p = open('shape', !style.stroke && style.fillOpaque).path;
        if (ops[at] === OP.circle) {
          p.moveTo(ops[at + 1] + Math.abs(ops[at + 3]), ops[at + 2]);
          p.arc(ops[at + 1], ops[at + 2], Math.abs(ops[at + 3]), 0, 2 * Math.PI);
        } else {
          const n = ops[at + 1];
          for (let i = 0; i < n; i++) (i ? p.lineTo : p.moveTo).call(p, ops[at + 2 + 2 * i], ops[at + 3 + 2 * i]);
          p.closePath();
        }
        break;
      }
      case OP.path: {
        const closed = ops[at + 1] !== 0;
        if (!style.stroke && !(closed && style.fill)) break;
        const p = open(closed ? 'shape' : 'stroke', closed ? !style.stroke && style.fillOpaque : style.strokeOpaque).path;
        forEachSegment(ops, at, (code, q) => {
          if (code === SEG.move) p.moveTo(ops[q + 1], ops[q + 2]);
          else if (code === SEG.line) p.lineTo(ops[q + 1], ops[q + 2]);
          else if (code === SEG.cubic) p.bezierCurveTo(ops[q + 1], ops[q + 2], ops[q + 3], ops[q + 4], ops[q + 5], ops[q + 6]);
          else p.closePath();
        });
        break;
      }
      case OP.image:
        runs.push({ mode: 'image', style, key: ops[at + 1], matrix: Array.from(ops.subarray(at + 2, at + 8)) });
        run = null;
        break;
      case OP.point: {
        // A dot of the line width's diameter in the stroke colour (a zero-length round-capped
        // stroke); its radius depends on the zoom, so it is built at paint time.
        if (!style.stroke) break;
        const r = open('points', style.strokeOpaque);
        (r.points ??= []).push(ops[at + 1], ops[at + 2]);
        break;
      }
      default: break;
    }
  }
  return runs;
}

const compiled = new WeakMap();
export function runsOf(module) {
  let runs = compiled.get(module.ops);
  if (!runs) { runs = compileOps(module.ops); compiled.set(module.ops, runs); }
  return runs;
}

const handleStyle = { stroke: 'rgba(21,101,192,1)', fill: 'rgba(21,101,192,0.18)', inactive: 'rgba(120,130,140,0.8)' };

// The context's current colours and width: setting a colour parses a CSS string, so runs set only
// what differs from the previous run (one Pen per paint pass).
class Pen {
  constructor(ctx, unit, images = null) {
    this.ctx = ctx; this.unit = unit; this.images = images; this.fill = null; this.stroke = null; this.width = -1;
  }
  setFill(colour) { if (colour !== this.fill) { this.ctx.fillStyle = colour; this.fill = colour; } }
  setStroke(colour, width) {
    if (colour !== this.stroke) { this.ctx.strokeStyle = colour; this.stroke = colour; }
    if (width !== this.width) { this.ctx.lineWidth = width * this.unit; this.width = width; }
  }
}

// Draws one module's runs; `pen.unit` is the size of one CSS pixel in scene units.
function paintRuns(pen, runs) {
  const ctx = pen.ctx;
  for (const r of runs) {
    const s = r.style;
    if (r.mode === 'image') {
      const bitmap = pen.images?.bitmap(r.key);
      if (!bitmap) continue;
      ctx.save();  // restores the pen's colours and width as they were
      ctx.transform(...r.matrix);
      ctx.imageSmoothingEnabled = true;
      ctx.drawImage(bitmap, 0, 0);
      ctx.restore();
      continue;
    }
    if (r.mode === 'points') {
      pen.setFill(s.stroke);
      const radius = s.width * pen.unit / 2;
      ctx.beginPath();
      for (let i = 0; i < r.points.length; i += 2) {
        ctx.moveTo(r.points[i] + radius, r.points[i + 1]);
        ctx.arc(r.points[i], r.points[i + 1], radius, 0, 2 * Math.PI);
      }
      ctx.fill();
      continue;
    }
    if (r.mode === 'shape' && s.fill) { pen.setFill(s.fill); ctx.fill(r.path); }
    if (s.stroke) { pen.setStroke(s.stroke, s.width); ctx.stroke(r.path); }
  }
}

// A handle module: its own drawing, then a halo of its geometry — blue, or dashed grey for inactive
// handles only (scene-store.js: the wire's flags are per module) — and, under the pointer, a ring
// around the hovered primitive.
function paintHandle(ctx, module, runs, unit, hoveredPart, images) {
  paintRuns(new Pen(ctx, unit, images), runs);
  const inactive = !module.handle;
  ctx.strokeStyle = inactive ? handleStyle.inactive : handleStyle.stroke;
  ctx.lineWidth = 2 * unit;
  ctx.setLineDash(inactive ? [4 * unit, 3 * unit] : []);
  for (const r of runs) if (r.path) ctx.stroke(r.path);
  ctx.setLineDash([]);
  const b = hoveredPart === null ? null : module.parts?.[hoveredPart];
  if (!b) return;
  const cx = (b.minX + b.maxX) / 2, cy = (b.minY + b.maxY) / 2;
  ctx.beginPath();
  ctx.arc(cx, cy, Math.hypot(b.maxX - b.minX, b.maxY - b.minY) / 2 + 4 * unit, 0, 2 * Math.PI);
  ctx.fillStyle = handleStyle.fill;
  ctx.fill();
  ctx.lineWidth = 2.5 * unit;
  ctx.stroke();
}

function setLineStyle(ctx) {
  ctx.lineJoin = 'miter';
  ctx.miterLimit = 4;
  ctx.lineCap = 'round';
}

// Paints the given modules (an iterable, in order), leaving out handles; `images`: the
// ImageStore image ops draw from.
export function paintModules(ctx, modules, unit, images = null) {
  const painter = new ModulePainter(ctx, unit, images);
  for (const m of modules) painter.paint(m);
}

// One pass of paintModules taken a module at a time (cache-repaint.js paints in slices): the
// line style set once, one Pen for the whole pass, so the context gets the same calls as from
// paintModules.
export class ModulePainter {
  constructor(ctx, unit, images = null) {
    setLineStyle(ctx);
    this.pen = new Pen(ctx, unit, images);
  }

  paint(module) { if (!isHandleModule(module)) paintRuns(this.pen, runsOf(module)); }
}

const isHandleModule = (m) => m.handle || m.inactiveHandle;

// Paints the handle modules, in draw order, over the rest (the view keeps them out of its cache:
// they change look under the pointer). `hovered`: store.handleAt's answer, or null.
export function paintHandles(ctx, store, unit, hovered = null) {
  setLineStyle(ctx);
  for (const m of store.drawOrder()) {
    if (isHandleModule(m)) paintHandle(ctx, m, runsOf(m), unit, hovered?.module.id === m.id ? hovered.part : null, store.images);
  }
}
