// Shapes to click into (Figure 7, left): the closed shapes of an SVG file, drawn over the scene as
// dashed outlines, the one under the pointer tinted. Coordinates are the SVG's user units taken as
// scene units (as the server reads them), with each element's and its ancestors' `transform`.
// Reads <path>, <polygon>, <rect>, <circle> and <ellipse>. The same overlay, without the hover
// tint ({hover: false}), draws a fill tool's boundary (the shape it fills; page only, never exported).

const SHAPES = 'path, polygon, rect, circle, ellipse';

function elementPath(el) {
  const n = (name) => Number(el.getAttribute(name) ?? 0);
  const p = new Path2D();
  switch (el.localName) {
    case 'path': return new Path2D(el.getAttribute('d') ?? '');
    case 'polygon': {
      const v = (el.getAttribute('points') ?? '').trim().split(/[\s,]+/).map(Number);
      for (let i = 0; i + 1 < v.length; i += 2) (i ? p.lineTo : p.moveTo).call(p, v[i], v[i + 1]);
      p.closePath();
      return p;
    }
    case 'rect': p.rect(n('x'), n('y'), n('width'), n('height')); return p;
    case 'circle': p.arc(n('cx'), n('cy'), n('r'), 0, 2 * Math.PI); return p;
    case 'ellipse': p.ellipse(n('cx'), n('cy'), n('rx'), n('ry'), 0, 0, 2 * Math.PI); return p;
    default: return p;
  }
}

function cumulativeMatrix(el) {
  let m = new DOMMatrix();
  for (let e = el; e && e.transform; e = e.parentElement) {
    const t = e.transform.baseVal.consolidate();
    if (t) m = new DOMMatrix([t.matrix.a, t.matrix.b, t.matrix.c, t.matrix.d, t.matrix.e, t.matrix.f]).multiply(m);
  }
  return m;
}

// SVG text → [Path2D] in scene units; throws when the text is not SVG or holds no shape.
export function parseShapes(svgText, name = 'the SVG file') {
  const doc = new DOMParser().parseFromString(svgText, 'image/svg+xml');
  const error = doc.querySelector('parsererror');
  if (error) throw new Error(`${name}: not an SVG file (${error.textContent.trim().split('\n')[0]})`);
  if (doc.documentElement.localName !== 'svg') throw new Error(`${name}: the root element is <${doc.documentElement.localName}>, not <svg>`);
  const paths = [];
  for (const el of doc.querySelectorAll(SHAPES)) {
    if (el.closest('defs, clipPath, mask, symbol')) continue;
    const path = new Path2D();
    path.addPath(elementPath(el), cumulativeMatrix(el));
    paths.push(path);
  }
  if (paths.length === 0) throw new Error(`${name}: holds no path, polygon, rect, circle or ellipse`);
  return paths;
}

export class ShapesOverlay {
  constructor({ hover = true } = {}) {
    this.hover = hover;
    this.shown = true;   // false: kept, not drawn (another tool is open)
    this.paths = [];
    this.probe = new OffscreenCanvas(1, 1).getContext('2d');
  }

  set(paths) { this.paths = paths; }
  get loaded() { return this.paths.length > 0; }

  shapeAt(point) {
    if (!point) return -1;
    for (let i = this.paths.length - 1; i >= 0; i--) if (this.probe.isPointInPath(this.paths[i], point.x, point.y)) return i;
    return -1;
  }

  // view.js overlay: (ctx in scene units, unit = one CSS px in scene units, pointer in scene units)
  paint(ctx, unit, pointer) {
    if (!this.paths.length || !this.shown) return;
    const hover = this.hover ? this.shapeAt(pointer) : -1;
    ctx.lineWidth = 1.5 * unit;
    ctx.setLineDash([5 * unit, 4 * unit]);
    ctx.strokeStyle = 'rgba(194,24,91,0.9)';
    this.paths.forEach((p, i) => {
      if (i === hover) { ctx.fillStyle = 'rgba(194,24,91,0.10)'; ctx.fill(p); }
      ctx.stroke(p);
    });
    ctx.setLineDash([]);
  }
}
