// End to end (issue 14, the studio's 3D view): a 3D scriptal (scriptals/3d/tree.js: generalized
// cylinders lit by its own sun) shows in the WebGL view with lit pixels; a right-drag orbits and
// the picture changes; the toolbar exports a .glb that parses (magic "glTF") and is the bytes
// `deco run -o tree.glb` writes. A brush in 3D maps the pointer onto the plane through the scene's
// centre facing the camera: the scriptal below draws a mark at the Brush's mousepos, which must
// be the point (with its z) the page sent. WebGL in headless chromium: ANGLE over SwiftShader
// (the CPU), which needs --enable-unsafe-swiftshader: playwright-core passes it.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { withStudio, openScriptal, settle, parseArgs } from './harness.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');

// The 3D view's pixels: how many differ from the background, and a coarse fingerprint.
function pixels(page) {
  return page.evaluate(() => {
    const { view3d } = window.decoStudio;
    view3d.render();
    const gl = view3d.renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const d = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, d);
    let lit = 0, shades = new Set();
    const sample = [];
    for (let i = 0; i < d.length; i += 4) {
      const bg = Math.abs(d[i] - 0xe9) + Math.abs(d[i + 1] - 0xec) + Math.abs(d[i + 2] - 0xef) < 6;
      if (!bg) { lit++; shades.add((d[i] >> 4) << 8 | (d[i + 1] >> 4) << 4 | d[i + 2] >> 4); }
      if (i % (4 * 997) === 0) sample.push(d[i], d[i + 1], d[i + 2]);
    }
    return { lit, shades: shades.size, total: w * h, sample };
  });
}

const differing = (a, b) => a.sample.filter((v, i) => Math.abs(v - b.sample[i]) > 8).length;

// The download whose file name ends like `name`: an OBJ export also downloads its .mtl, and the
// two may arrive in either order.
async function download(page, selector, artifacts, name) {
  const predicate = (d) => path.extname(d.suggestedFilename()) === path.extname(name);
  const [file] = await Promise.all([page.waitForEvent('download', { predicate, timeout: 30_000 }), page.click(selector)]);
  const target = path.join(artifacts, name);
  await file.saveAs(target);
  return { name: file.suggestedFilename(), bytes: fs.readFileSync(target), target };
}

test('a 3D scriptal shows lit in the WebGL view, orbits, and exports a .glb', () => withStudio('view3d', async ({ page, screenshot, artifacts }) => {
  await openScriptal(page, /^3d\/tree\.js$/);
  await settle(page);
  assert.equal(await page.evaluate(() => window.decoStudio.store.is3D), true, 'the tree is a 3D scene');
  assert.equal(await page.evaluate(() => [document.querySelector('#view3d').hidden, document.querySelector('#view').hidden].join()), 'false,true');
  await screenshot('view3d-0-opened');
  const first = await pixels(page);
  assert.ok(first.lit > 0.03 * first.total, `only ${first.lit} of ${first.total} pixels are not the background`);
  assert.ok(first.shades > 20, `the model is drawn in ${first.shades} shades: not lit`);

  // Orbit: a right-drag turns the camera; the picture changes.
  const box = await page.$eval('#view3d', (c) => { const r = c.getBoundingClientRect(); return { x: r.left + r.width / 2, y: r.top + r.height / 2 }; });
  await page.mouse.move(box.x, box.y);
  await page.mouse.down({ button: 'right' });
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + 20 * i, box.y + 4 * i);
  await page.mouse.up({ button: 'right' });
  const azimuth = await page.evaluate(() => window.decoStudio.view3d.orbit.azimuth);
  assert.ok(Math.abs(azimuth - 35) > 30, `the orbit turned the azimuth from 35 to ${azimuth}`);
  const turned = await pixels(page);
  await screenshot('view3d-1-orbited');
  assert.ok(differing(first, turned) > 20, 'the orbit did not change the picture');
  assert.ok(turned.lit > 0.03 * turned.total);
  // The tree grows by itself when opened (no input needed), so its step moves on; a stroke would
  // show as an undo point.
  await page.waitForTimeout(500);
  assert.equal(await page.evaluate(() => window.decoStudio.state.canUndo), false, 'orbiting sends no stroke');
  // The session's own record: the server answers in order, so a pointer sent by the orbit is in it.
  const events = await download(page, 'button[data-action="saveEvents"]', artifacts, 'view3d.events.json');
  const recorded = JSON.parse(events.bytes.toString('utf8')).events.filter((e) => /^pointer/.test(e.type));
  assert.deepEqual(recorded, [], 'orbiting records no pointer event');

  const glb = await download(page, 'button[data-action="exportGlb"]', artifacts, 'view3d.glb');
  assert.equal(glb.name, 'tree.glb');
  assert.equal(glb.bytes.subarray(0, 4).toString('latin1'), 'glTF', 'glb magic');
  assert.equal(glb.bytes.readUInt32LE(4), 2, 'glTF version 2');
  assert.equal(glb.bytes.readUInt32LE(8), glb.bytes.length, 'the header length is the file length');
  const jsonLength = glb.bytes.readUInt32LE(12);
  const gltf = JSON.parse(glb.bytes.subarray(20, 20 + jsonLength).toString('utf8'));
  assert.ok(gltf.meshes.length > 0 && gltf.asset.version === '2.0', 'the JSON chunk describes meshes');
  const { deco } = parseArgs();
  const cli = path.join(artifacts, 'view3d.cli.glb');
  execFileSync(deco, ['run', path.join(repo, 'scriptals/3d/tree.js'), '-o', cli, '-q'], { stdio: 'pipe' });
  assert.ok(fs.readFileSync(cli).equals(glb.bytes), 'the page\'s .glb is the bytes of `deco run -o tree.glb`');

  const obj = await download(page, 'button[data-action="exportObj"]', artifacts, 'view3d.obj');
  assert.equal(obj.name, 'tree.obj');
  assert.match(obj.bytes.toString('utf8'), /^v -?\d/m, 'the OBJ lists vertices');
}));

// A mark (a small triangle facing +z) at the Brush's mousepos each step of a stroke, in a scene with a z range.
const BRUSH_3D = `// brush-3d: a mark at each mousepos of the Brush
Engine.addEnvironment("Brush")
Engine.setSceneBBox(-2, 2, -2, 2, -2, 2)
function Mark(at) { this.at = at }
Mark.prototype.render = function (api) {
  var p = this.at
  api.Color(kFillColor, 0.9, 0.4, 0.1, 1)
  api.Polygon([new Vector3(p.x - 0.2, p.y - 0.2, p.z), new Vector3(p.x + 0.2, p.y - 0.2, p.z), new Vector3(p.x, p.y + 0.2, p.z)])
}
function Marker() {}
Marker.prototype.produce = function (engine) {
  var mouse = EnvironmentBrush.query(kBrushGetMouseInfo)
  if (!mouse.buttondown) return kDontCallAgain
  engine.addModule(new Mark(mouse.mousepos))
  return kCallAgain
}
Engine.setInitialObject({ produce: function (engine) { engine.addModule(new Marker()) } })
`;

test('brushing in 3D sends points on the plane facing the camera, with z, to the scriptal', async () => {
  const folder = fs.mkdtempSync(path.join(os.tmpdir(), 'deco-view3d-'));
  fs.writeFileSync(path.join(folder, 'brush-3d.js'), BRUSH_3D);
  try {
    await withStudio('view3d-brush', async ({ page, screenshot }) => {
      await openScriptal(page, /brush-3d\.js$/);
      await settle(page);
      assert.equal(await page.evaluate(() => window.decoStudio.store.is3D), true);
      await page.evaluate(() => {
        const { client } = window.decoStudio;
        window.sentPointers = [];
        const send = client.send.bind(client);
        client.send = (type, fields) => { if (type === 'pointer') window.sentPointers.push(fields); return send(type, fields); };
      });
      const r = await page.$eval('#view3d', (c) => { const b = c.getBoundingClientRect(); return { x: b.left, y: b.top, w: b.width, h: b.height }; });
      await page.mouse.move(r.x + r.w * 0.4, r.y + r.h * 0.4);
      await page.mouse.down();
      for (let i = 1; i <= 4; i++) { await page.mouse.move(r.x + r.w * (0.4 + 0.04 * i), r.y + r.h * 0.4); await page.waitForTimeout(20); }
      await page.mouse.up();
      await settle(page);
      await screenshot('view3d-brush');
      const sent = await page.evaluate(() => window.sentPointers);
      assert.ok(sent.length >= 3, `${sent.length} pointer messages`);
      assert.ok(sent.every((p) => Number.isFinite(p.z)), 'every pointer message carries z');
      assert.ok(sent.some((p) => Math.abs(p.z) > 0.05), 'the plane facing the camera (azimuth 35) is not z = 0');
      // Each point lies on the plane through the box's centre (0, 0, 0) facing the camera.
      const normal = await page.evaluate(() => window.decoStudio.view3d.orbit.camera.getWorldDirection(new window.decoStudio.view3d.orbit.target.constructor()).toArray());
      for (const p of sent) assert.ok(Math.abs(p.x * normal[0] + p.y * normal[1] + p.z * normal[2]) < 1e-3, `(${p.x}, ${p.y}, ${p.z}) is off the plane`);
      // The marks: Facets at the mousepos the Brush reported, z included.
      const marks = await page.evaluate(() => {
        const out = [];
        for (const m of window.decoStudio.store.modules.values())
          for (let at = 0; at < m.ops.length;) {
            const op = m.ops[at];
            if (op === 11) out.push([m.ops[at + 5] + 0.2, m.ops[at + 6] + 0.2, m.ops[at + 7]]);
            at += op === 10 ? 35 : op === 11 ? 5 + 3 * m.ops[at + 1] : op === 1 ? 10 : 1e9;
          }
        return out;
      });
      assert.ok(marks.length >= 2, `${marks.length} marks drawn`);
      for (const [x, y, z] of marks)
        assert.ok(sent.some((p) => Math.hypot(p.x - x, p.y - y, p.z - z) < 1e-4), `the mark at (${x}, ${y}, ${z}) is at no point the page sent`);
    }, [folder]);
  } finally {
    fs.rmSync(folder, { recursive: true, force: true });
  }
});
