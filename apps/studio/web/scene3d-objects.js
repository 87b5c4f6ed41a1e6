// The three.js objects of one module's 3D ops (docs/studio-protocol.md, "3D scenes"): Facet
// ops as triangle fans and Mesh ops as indexed meshes, both with their normals, in the materials
// of the Material ops before them (deco-shading.js); Segment ops as line segments in the stroke
// colour of the Style op before them. Ops of 2D drawing (none are sent in a 3D update) are
// skipped. moduleObject returns a THREE.Group, whose dispose() frees its GPU buffers.

import * as THREE from './vendor/three/three.module.js';
import { OP, opLength } from './dsf1.js';
import { surfaceMaterial } from './deco-shading.js';

// Materials by their operands, shared by the modules of a view (`cache`: a Map).
function materialFor(cache, operands, lights) {
  const key = Array.from(operands).join(',');
  let m = cache.get(key);
  if (!m) { m = surfaceMaterial(operands, lights); cache.set(key, m); }
  return m;
}

export function moduleObject(ops, cache, lights) {
  const group = new THREE.Group();
  let material = null;
  let fan = null;                    // {positions, normals} of the Facets since the last Material op
  let stroke = [0, 0, 0];
  const lines = { positions: [], colors: [] };
  const flushFan = () => {
    if (!fan || fan.positions.length === 0) return;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(fan.positions, 3));
    g.setAttribute('normal', new THREE.Float32BufferAttribute(fan.normals, 3));
    group.add(new THREE.Mesh(g, material));
    fan = null;
  };
  for (let at = 0; at < ops.length; at += opLength(ops, at)) {
    switch (ops[at]) {
      case OP.style: stroke = [ops[at + 1], ops[at + 2], ops[at + 3]]; break;
      case OP.material:
        flushFan();
        material = materialFor(cache, ops.subarray(at + 1, at + 35), lights);
        break;
      case OP.facet: {
        if (!material) break;  // the server sends a Material op before every surface
        fan ??= { positions: [], normals: [] };
        const n = ops[at + 1], normal = ops.subarray(at + 2, at + 5), c = at + 5;
        for (let i = 1; i + 1 < n; i++)
          for (const k of [0, i, i + 1]) {
            fan.positions.push(ops[c + 3 * k], ops[c + 3 * k + 1], ops[c + 3 * k + 2]);
            fan.normals.push(normal[0], normal[1], normal[2]);
          }
        break;
      }
      case OP.mesh: {
        if (!material) break;
        flushFan();
        const nv = ops[at + 1], nt = ops[at + 2], p = at + 3;
        const g = new THREE.BufferGeometry();
        // Views into the op list (no copy); the indices as integers.
        g.setAttribute('position', new THREE.BufferAttribute(ops.subarray(p, p + 3 * nv), 3));
        g.setAttribute('normal', new THREE.BufferAttribute(ops.subarray(p + 3 * nv, p + 6 * nv), 3));
        const index = nv > 65535 ? new Uint32Array(3 * nt) : new Uint16Array(3 * nt);
        index.set(ops.subarray(p + 6 * nv, p + 6 * nv + 3 * nt));
        g.setIndex(new THREE.BufferAttribute(index, 1));
        group.add(new THREE.Mesh(g, material));
        break;
      }
      case OP.segment:
        lines.positions.push(...ops.subarray(at + 1, at + 7));
        lines.colors.push(...stroke, ...stroke);
        break;
      default: break;
    }
  }
  flushFan();
  if (lines.positions.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(lines.positions, 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(lines.colors, 3));
    group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true })));
  }
  group.dispose = () => group.traverse((o) => {
    o.geometry?.dispose();
    if (o.isLineSegments) o.material.dispose();  // surface materials are the cache's
  });
  return group;
}
