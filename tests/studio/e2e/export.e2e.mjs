// End to end (issue 5): after a stroke, Export SVG / PNG / PDF download files of the scene, and
// the saved events file, replayed by `deco run --events`, gives the exported SVG byte for byte.
// The PNG's size is chosen in the export dialog (issue 15): 2× is twice `deco run`'s 800 pixels.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { withStudio, openScriptal, toPage, drag, settle, strokePath, parseArgs } from './harness.mjs';

const FLOWER_BRUSH = /flower[-_ ]?brush/i;
const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');

async function download(page, selector, artifacts, name, confirm = null) {
  const click = async () => { await page.click(selector); if (confirm) await confirm(); };
  const [file] = await Promise.all([page.waitForEvent('download', { timeout: 20_000 }), click()]);
  const target = path.join(artifacts, name ?? file.suggestedFilename());
  await file.saveAs(target);
  return { name: file.suggestedFilename(), bytes: fs.readFileSync(target), target };
}

test('export SVG, PNG and PDF; the events file replays to the same SVG', () => withStudio('export', async ({ page, screenshot, artifacts }) => {
  const entry = await openScriptal(page, FLOWER_BRUSH);
  await settle(page);
  await drag(page, await toPage(page, await strokePath(page)));
  await settle(page);
  await screenshot('export-0-scene');

  const svg = await download(page, 'button[data-action="exportSvg"]', artifacts, 'export.svg');
  assert.match(svg.name, /\.svg$/);
  const text = svg.bytes.toString('utf8');
  const parsed = await page.evaluate((t) => {
    const doc = new DOMParser().parseFromString(t, 'image/svg+xml');
    if (doc.querySelector('parsererror')) return { error: doc.querySelector('parsererror').textContent };
    return { root: doc.documentElement.localName, shapes: doc.querySelectorAll('path, polyline, polygon, line, circle, ellipse, rect').length };
  }, text);
  assert.equal(parsed.error, undefined, `the SVG is not well-formed: ${parsed.error}`);
  assert.equal(parsed.root, 'svg');
  assert.ok(parsed.shapes > 10, `the exported SVG draws ${parsed.shapes} shapes`);

  const png = await download(page, 'button[data-action="exportPng"]', artifacts, 'export.png', async () => {
    await page.waitForSelector('#export-dialog[open]');
    assert.match(await page.textContent('#export-dialog [data-scale="2"]'), /2×\s*1600 × \d+ px/);
    await page.check('#export-dialog input[name=export-size][value="2"]');
    await page.click('#export-dialog button[value=ok]');
  });
  assert.deepEqual([...png.bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'PNG signature');
  const [width, height] = [png.bytes.readUInt32BE(16), png.bytes.readUInt32BE(20)];
  assert.equal(Math.max(width, height), 1600, `the 2× PNG is ${width} × ${height}`);
  const pdf = await download(page, 'button[data-action="exportPdf"]', artifacts, 'export.pdf');
  assert.equal(pdf.bytes.subarray(0, 5).toString('latin1'), '%PDF-');
  assert.match(pdf.bytes.subarray(-1024).toString('latin1'), /%%EOF\s*$/);

  const events = await download(page, 'button[data-action="saveEvents"]', artifacts, 'export.events.json');
  const recording = JSON.parse(events.bytes.toString('utf8'));
  assert.equal(recording['deco-events'], 1);
  const pointer = recording.events.filter((e) => /^pointer/.test(e.type));
  assert.ok(pointer.length >= 10, `the recording holds ${pointer.length} pointer events`);
  assert.deepEqual([pointer[0].type, pointer.at(-1).type], ['pointerdown', 'pointerup']);

  // Replayed headless, the recording gives the studio's own SVG export, byte for byte.
  const { deco } = parseArgs();
  const replayed = path.join(artifacts, 'export.replayed.svg');
  execFileSync(deco, ['run', path.join(repo, 'scriptals', entry.path), '--events', events.target, '-o', replayed], { stdio: 'pipe' });
  assert.ok(fs.readFileSync(replayed).equals(svg.bytes), `${replayed} differs from the studio's export ${svg.target}`);
}));
