// DSF1 decoding (apps/studio/web/dsf1.js): hand-built little-endian buffers, round trips, and
// every malformed-buffer error naming its byte offset or field.
import test from 'node:test';
import assert from 'node:assert/strict';
import { decodeFrame, encodeFrame, countPrimitives, MAGIC, HEADER_BYTES, OP } from '../../../apps/studio/web/dsf1.js';

// A frame written field by field, independently of encodeFrame.
function handFrame() {
  const words = [];
  const u = (v) => words.push(['u', v]);
  const f = (v) => words.push(['f', v]);
  u(MAGIC); u(7); u(1); u(2); u(1); u(2);     // frame 7, full, 2 changed, 1 removed, order of 2
  f(-5); f(0); f(5); f(10); u(0);            // bbox, y up
  u(99);                                       // removed
  u(4); u(3);                                  // order
  u(3); u(0); u(0); u(6); f(OP.polyline); f(2); f(0); f(0); f(1); f(2);
  u(4); u(9); u(1); u(4); f(OP.circle); f(1); f(1); f(0.5);
  const view = new DataView(new ArrayBuffer(words.length * 4));
  words.forEach(([t, v], i) => (t === 'u' ? view.setUint32(i * 4, v, true) : view.setFloat32(i * 4, v, true)));
  return view.buffer;
}

test('decodes a hand-written frame', () => {
  const d = decodeFrame(handFrame());
  assert.equal(d.frame, 7);
  assert.equal(d.full, true);
  assert.deepEqual(d.sceneBBox, { minX: -5, minY: 0, maxX: 5, maxY: 10 });
  assert.equal(d.yDown, false);
  assert.deepEqual(d.removed, [99]);
  assert.deepEqual(d.order, [4, 3]);
  assert.equal(d.changed.length, 2);
  assert.deepEqual([...d.changed[0].ops], [OP.polyline, 2, 0, 0, 1, 2]);
  assert.equal(d.changed[0].handle, false);
  assert.equal(d.changed[1].renderId, 9);
  assert.equal(d.changed[1].handle, true);
  assert.equal(d.changed[1].inactiveHandle, false);
});

test('the header is 44 bytes and NaN means no scene window', () => {
  const buffer = encodeFrame({ frame: 3, yDown: true });
  assert.equal(buffer.byteLength, HEADER_BYTES);
  const d = decodeFrame(buffer);
  assert.equal(d.sceneBBox, null);
  assert.equal(d.yDown, true);
  assert.equal(d.full, false);
});

test('encode → decode round trip, also from a Uint8Array view at an offset', () => {
  const frame = { frame: 12, full: false, sceneBBox: { minX: 0, minY: 0, maxX: 550, maxY: 400 }, yDown: true,
                  removed: [5, 6], order: [],
                  changed: [{ id: 0, renderId: 0, handle: false, inactiveHandle: true,
                              ops: new Float32Array([OP.style, 1, 0, 0, 1, 0, 0, 1, 0.5, 2, OP.bezier, 0, 0, 1, 1, 2, 1, 3, 0, OP.point, 4, 4]) }] };
  const bytes = new Uint8Array(encodeFrame(frame));
  const padded = new Uint8Array(bytes.length + 3);
  padded.set(bytes, 3);
  for (const input of [bytes.buffer, padded.subarray(3)]) {
    const d = decodeFrame(input);
    assert.equal(d.frame, 12);
    assert.deepEqual(d.removed, [5, 6]);
    assert.equal(d.changed[0].inactiveHandle, true);
    assert.deepEqual([...d.changed[0].ops], [...frame.changed[0].ops]);
  }
});

test('countPrimitives counts every op kind but style', () => {
  const ops = new Float32Array([OP.style, 0, 0, 0, 1, 0, 0, 0, 0, 1, OP.polygon, 3, 0, 0, 1, 0, 0, 1, OP.circle, 0, 0, 1, OP.point, 1, 1]);
  assert.equal(countPrimitives(ops), 3);
});

test('path ops (7): whole segments are counted, broken ones refused', () => {
  const square = [OP.path, 1, 13, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 3];
  assert.equal(countPrimitives(new Float32Array([...square, OP.path, 0, 10, 0, 0, 0, 2, 1, 1, 2, 2, 3, 3])), 2);
  assert.throws(() => countPrimitives(new Float32Array([OP.path, 0, 2, 0, 0])), /path segment at float 3: needs 3 floats, 2 left in the path/);
  assert.throws(() => countPrimitives(new Float32Array([OP.path, 0, 1, 9])), /unknown segment code 9/);
  assert.throws(() => countPrimitives(new Float32Array([OP.path, 0, 0.5])), /path length 0.5 is not a count/);
  const d = decodeFrame(encodeFrame({ changed: [{ id: 1, ops: new Float32Array(square) }] }));
  assert.deepEqual([...d.changed[0].ops], square);
});

test('malformed frames are refused with the place at fault', () => {
  assert.throws(() => decodeFrame(new ArrayBuffer(8)), /bad magic|needs/);
  const wrongMagic = new DataView(encodeFrame({}));
  wrongMagic.setUint32(0, 0x12345678, true);
  assert.throws(() => decodeFrame(wrongMagic.buffer), /bad magic 0x12345678 at byte 0/);
  const truncated = handFrame().slice(0, 60);
  assert.throws(() => decodeFrame(truncated), /at byte \d+ needs \d+ bytes/);
  const trailing = new Uint8Array(HEADER_BYTES + 4);
  trailing.set(new Uint8Array(encodeFrame({})));
  assert.throws(() => decodeFrame(trailing.buffer), /4 bytes after the last module/);
  const badOp = encodeFrame({ changed: [{ id: 8, ops: new Float32Array([42, 0, 0]) }] });
  assert.throws(() => decodeFrame(badOp), /module 8 .*unknown opcode 42/);
  const shortOp = encodeFrame({ changed: [{ id: 2, ops: new Float32Array([OP.polyline, 3, 0, 0]) }] });
  assert.throws(() => decodeFrame(shortOp), /module 2 .*needs 8 floats, 4 left/);
  const countCount = encodeFrame({ changed: [{ id: 1, ops: new Float32Array([OP.polygon, 1.5, 0, 0]) }] });
  assert.throws(() => decodeFrame(countCount), /point count 1.5 is not a count/);
});

// 3D updates (docs/studio-protocol.md, "3D scenes"): flags bit1, the z range after the header,
// 3D ops whose lengths come from their counts.
test('a 3D frame: its flag, its z range and its mesh, facet, material, segment and light ops', () => {
  const material = [OP.material, ...new Array(34).fill(0.5)];
  const mesh = [OP.mesh, 3, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 1, 2];
  const facet = [OP.facet, 3, 0, 0, 1, 0, 0, 2, 1, 0, 2, 0, 1, 2];
  const segment = [OP.segment, 0, 0, 0, 1, 1, 1];
  const light = [OP.light, 0, 1, 2, 3, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 0, 0];
  const ops = new Float32Array([...material, ...mesh, ...facet, ...segment]);
  const bytes = encodeFrame({ frame: 3, full: true, is3D: true, sceneBBox: { minX: -1, minY: -2, maxX: 1, maxY: 2 }, zRange: [-3, 3],
                              changed: [{ id: 1, ops }, { id: 0xfffffffe, ops: new Float32Array(light) }] });
  assert.equal(bytes.byteLength, HEADER_BYTES + 8 + 32 + 4 * (ops.length + light.length));
  const d = decodeFrame(bytes);
  assert.equal(d.is3D, true);
  assert.deepEqual(d.zRange, [-3, 3]);
  assert.deepEqual([...d.changed[0].ops], [...ops]);
  assert.equal(countPrimitives(d.changed[0].ops), 3, 'mesh, facet and segment; the material is no primitive');
  assert.equal(countPrimitives(d.changed[1].ops), 0, 'a light is no primitive');
  assert.equal(decodeFrame(encodeFrame({ is3D: true })).zRange, null, 'NaN: no z range');
  assert.equal(decodeFrame(encodeFrame({})).is3D, false);
});

test('a mesh op whose index names no vertex is refused', () => {
  const bad = new Float32Array([OP.mesh, 3, 1, ...new Array(18).fill(0), 0, 1, 3]);
  assert.throws(() => decodeFrame(encodeFrame({ is3D: true, changed: [{ id: 1, ops: bad }] })),
                /module 1 .*vertex index 3 at float 23 is not one of its 3 vertices/);
});
