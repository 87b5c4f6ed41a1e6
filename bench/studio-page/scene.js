// The page benchmark's scene: `modules` modules of 10 primitives each (a style, 4 three-point
// stems, a style, 5 five-point leaves and a flower circle), scattered over a 1000 × 1000 scene
// by a seeded generator, as one DSF1 frame (dsf1.js encodeFrame): a full one by default, or an
// update appending modules firstId… (a brush stroke adding to the scene). Deterministic per seed.
import { encodeFrame, OP } from '/static/dsf1.js';

function generator(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 4294967296);
}

export function benchScene(modules, { seed = 1, firstId = 1, full = true, frame = 1 } = {}) {
  const random = generator(seed);
  const changed = [];
  for (let id = firstId; id < firstId + modules; id++) {
    const ops = [];
    const x = random() * 1000, y = random() * 1000;
    ops.push(OP.style, 0.25, 0.4, 0.15, 1, 0, 0, 0, 0, 1);
    for (let i = 0; i < 4; i++) {
      const a = random() * 2 * Math.PI;
      ops.push(OP.polyline, 3, x, y, x + 3 * Math.cos(a), y + 3 * Math.sin(a), x + 6 * Math.cos(a + 0.2), y + 6 * Math.sin(a + 0.2));
    }
    ops.push(OP.style, 0.1, 0.35, 0.1, 1, 0.3, 0.7, 0.25, 1, 0.5);
    for (let i = 0; i < 5; i++) {
      const a = random() * 2 * Math.PI, cx = x + 5 * Math.cos(a), cy = y + 5 * Math.sin(a);
      ops.push(OP.polygon, 5);
      for (let k = 0; k < 5; k++) ops.push(cx + 1.5 * Math.cos(a + k * 1.256), cy + 0.8 * Math.sin(a + k * 1.256));
    }
    ops.push(OP.circle, x, y, 1.2);
    changed.push({ id, renderId: 0, ops: new Float32Array(ops) });
  }
  return encodeFrame({ frame, full, sceneBBox: { minX: 0, minY: 0, maxX: 1000, maxY: 1000 }, yDown: true, changed });
}
