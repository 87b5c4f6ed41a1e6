// DSF1: the binary scene update the studio server sends once per rendered frame (see
// docs/studio-protocol.md). decodeFrame(ArrayBuffer) → {frame, full, is3D, sceneBBox, zRange, yDown,
// removed, order, changed: [{id, renderId, handle, inactiveHandle, ops: Float32Array}]} (zRange:
// [minz, maxz] of a 3D update whose setSceneBBox has one, else null); encodeFrame is its
// inverse (tests and the page benchmark build frames with it). Little-endian throughout; ops are
// opcode-prefixed float runs in scene coordinates (OP below). A malformed buffer throws an Error
// naming the byte offset and the field at fault.

// The opcodes (OP) and the segment codes inside a path op (SEG: move x y, line x y, cubic
// x1 y1 x2 y2 x y, close), generated from the server's one table (src/studio/wire_ops.h).
import { OP, SEG } from './wire-ops.js';

export { OP, SEG };
export const MAGIC = 0x31465344;  // "DSF1" read as a little-endian u32
export const HEADER_BYTES = 44;
export const FLAG_FULL = 1;
export const FLAG_3D = 2;          // 3D ops; the header goes on with f32 minz, maxz
export const LIGHTS_ID = 0xfffffffe;  // the module of a 3D scene's Light ops
export const MODULE_HANDLE = 1;
export const MODULE_INACTIVE_HANDLE = 2;

const SEG_FLOATS = [3, 3, 7, 1];

// Floats an op occupies including its opcode; polylines and polygons: 2 + 2n (opcode, n, points),
// paths 3 + m (opcode, closed, m, segment floats).
export function opLength(ops, at) {
  switch (ops[at]) {
    case OP.style: return 10;
    case OP.polyline: case OP.polygon: {
      const n = ops[at + 1];
      if (!(n >= 0) || !Number.isInteger(n)) throw new Error(`op at float ${at}: point count ${n} is not a count`);
      return 2 + 2 * n;
    }
    case OP.circle: return 4;
    case OP.bezier: return 9;
    case OP.point: return 3;
    case OP.image: return 8;  // key, xx yx xy yy x0 y0
    case OP.pick: return 2;
    case OP.material: return 35;
    case OP.facet: return 5 + 3 * count(ops, at, 1, 'corner');
    case OP.mesh: return 3 + 6 * count(ops, at, 1, 'vertex') + 3 * count(ops, at, 2, 'triangle');
    case OP.segment: return 7;
    case OP.light: return 18;
    case OP.path: {
      const m = ops[at + 2];
      if (!(m >= 0) || !Number.isInteger(m)) throw new Error(`op at float ${at}: path length ${m} is not a count`);
      return 3 + m;
    }
    default: throw new Error(`op at float ${at}: unknown opcode ${ops[at]}`);
  }
}

function count(ops, at, k, what) {
  const n = ops[at + k];
  if (!(n >= 0) || !Number.isInteger(n)) throw new Error(`op at float ${at}: ${what} count ${n} is not a count`);
  return n;
}

// Checks that `ops` is a sequence of whole ops (and each path a sequence of whole segments);
// returns the number of primitives (the shape ops: neither style nor pick).
export function countPrimitives(ops) {
  let primitives = 0;
  for (let at = 0; at < ops.length;) {
    const length = opLength(ops, at);
    if (at + length > ops.length) throw new Error(`op at float ${at}: needs ${length} floats, ${ops.length - at} left`);
    if (ops[at] === OP.path) checkSegments(ops, at + 3, at + length);
    if (ops[at] === OP.mesh) checkMesh(ops, at);
    if (ops[at] !== OP.style && ops[at] !== OP.pick && ops[at] !== OP.material && ops[at] !== OP.light) primitives++;
    at += length;
  }
  return primitives;
}

// A mesh op's vertex indices name its vertices.
function checkMesh(ops, at) {
  const nv = ops[at + 1], begin = at + 3 + 6 * nv, end = begin + 3 * ops[at + 2];
  for (let k = begin; k < end; k++) {
    const i = ops[k];
    if (!(i >= 0 && i < nv) || !Number.isInteger(i)) throw new Error(`mesh op at float ${at}: vertex index ${i} at float ${k} is not one of its ${nv} vertices`);
  }
}

function checkSegments(ops, begin, end) {
  for (let at = begin; at < end;) {
    const floats = SEG_FLOATS[ops[at]];
    if (floats === undefined) throw new Error(`path segment at float ${at}: unknown segment code ${ops[at]}`);
    if (at + floats > end) throw new Error(`path segment at float ${at}: needs ${floats} floats, ${end - at} left in the path`);
    at += floats;
  }
}

// Calls visit(code, at) for each segment of the path op at `at` (at: the segment code's index).
export function forEachSegment(ops, at, visit) {
  for (let s = at + 3, end = at + 3 + ops[at + 2]; s < end; s += SEG_FLOATS[ops[s]]) visit(ops[s], s);
}

export function decodeFrame(buffer) {
  const bytes = buffer instanceof ArrayBuffer ? buffer : buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength);
  const view = new DataView(bytes);
  let at = 0;
  const need = (count, what) => {
    if (at + count > view.byteLength) throw new Error(`DSF1: ${what} at byte ${at} needs ${count} bytes, the frame has ${view.byteLength - at} left`);
  };
  const u32 = (what) => { need(4, what); const v = view.getUint32(at, true); at += 4; return v; };
  const f32 = (what) => { need(4, what); const v = view.getFloat32(at, true); at += 4; return v; };

  const magic = u32('magic');
  if (magic !== MAGIC) throw new Error(`DSF1: bad magic 0x${magic.toString(16)} at byte 0 (expected 0x${MAGIC.toString(16)})`);
  const frame = u32('frame');
  const flags = u32('flags');
  const changedCount = u32('changedCount');
  const removedCount = u32('removedCount');
  const orderCount = u32('orderCount');
  const box = [f32('sceneBBox'), f32('sceneBBox'), f32('sceneBBox'), f32('sceneBBox')];
  const yDown = u32('yDown') !== 0;
  const is3D = (flags & FLAG_3D) !== 0;
  const z = is3D ? [f32('zRange'), f32('zRange')] : [NaN, NaN];
  const ids = (count, what) => {
    need(4 * count, what);
    const out = new Array(count);
    for (let i = 0; i < count; i++) { out[i] = view.getUint32(at, true); at += 4; }
    return out;
  };
  const removed = ids(removedCount, 'removed');
  const order = ids(orderCount, 'order');
  const changed = [];
  for (let i = 0; i < changedCount; i++) {
    const id = u32(`module ${i} id`);
    const renderId = u32(`module ${id} renderId`);
    const moduleFlags = u32(`module ${id} flags`);
    const floatCount = u32(`module ${id} floatCount`);
    need(4 * floatCount, `module ${id} ops`);
    // A copy (the ops outlive the message buffer); every field is 4 bytes, so `at` is aligned
    // (Float32Array reads the platform's order: little-endian on every browser's hardware).
    const ops = new Float32Array(bytes.slice(at, at + 4 * floatCount));
    try {
      countPrimitives(ops);
    } catch (e) {
      throw new Error(`DSF1: module ${id} (ops at byte ${at}): ${e.message}`);
    }
    at += 4 * floatCount;
    changed.push({ id, renderId, handle: (moduleFlags & MODULE_HANDLE) !== 0,
                   inactiveHandle: (moduleFlags & MODULE_INACTIVE_HANDLE) !== 0, ops });
  }
  if (at !== view.byteLength) throw new Error(`DSF1: ${view.byteLength - at} bytes after the last module (byte ${at})`);
  const sceneBBox = box.some(Number.isNaN) ? null : { minX: box[0], minY: box[1], maxX: box[2], maxY: box[3] };
  const zRange = z.some(Number.isNaN) ? null : z;
  return { frame, full: (flags & FLAG_FULL) !== 0, is3D, sceneBBox, zRange, yDown, removed, order, changed };
}

// The inverse of decodeFrame: {frame, full, is3D, sceneBBox|null, zRange|null, yDown, removed, order, changed}.
export function encodeFrame({ frame = 0, full = false, is3D = false, sceneBBox = null, zRange = null, yDown = false,
                              removed = [], order = [], changed = [] }) {
  let size = HEADER_BYTES + (is3D ? 8 : 0) + 4 * (removed.length + order.length);
  for (const m of changed) size += 16 + 4 * m.ops.length;
  const view = new DataView(new ArrayBuffer(size));
  let at = 0;
  const u32 = (v) => { view.setUint32(at, v, true); at += 4; };
  const f32 = (v) => { view.setFloat32(at, v, true); at += 4; };
  u32(MAGIC); u32(frame); u32((full ? FLAG_FULL : 0) | (is3D ? FLAG_3D : 0)); u32(changed.length); u32(removed.length); u32(order.length);
  const box = sceneBBox ? [sceneBBox.minX, sceneBBox.minY, sceneBBox.maxX, sceneBBox.maxY] : [NaN, NaN, NaN, NaN];
  box.forEach(f32);
  u32(yDown ? 1 : 0);
  if (is3D) (zRange ?? [NaN, NaN]).forEach(f32);
  removed.forEach(u32);
  order.forEach(u32);
  for (const m of changed) {
    u32(m.id); u32(m.renderId ?? 0);
    u32((m.handle ? MODULE_HANDLE : 0) | (m.inactiveHandle ? MODULE_INACTIVE_HANDLE : 0));
    u32(m.ops.length);
    new Float32Array(view.buffer, at, m.ops.length).set(m.ops);
    at += 4 * m.ops.length;
  }
  return view.buffer;
}
