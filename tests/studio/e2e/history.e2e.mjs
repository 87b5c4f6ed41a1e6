// End to end (issue 15, studio bugs): undo after a menu change gives the vine from before it,
// not an empty scene; one slider drag is one undo step; the status line follows a model while it
// grows (`state` during play); a slow step shows the busy indicator; editing the open scriptal
// reloads it with a message, still playing.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { withStudio, openScriptal, settle, scenePoints } from './harness.mjs';

const MENUS = /^api\/menus\.js$/;
const signature = (points) => points.map(([x, y]) => `${x.toFixed(3)},${y.toFixed(3)}`).join(' ');
const studio = () => window.decoStudio;

// A dropped scriptal: one module a step for `steps` steps, `slowStep` (if any) taking 1.5 s.
const grower = (steps, slowStep = -1) => `
Engine.setSceneBBox(0, ${Math.min(steps, 160)}, -4, 4)
function Dot(i) { this.i = i }
Dot.prototype.produce = function () {
  if (this.i == ${slowStep}) { var until = Date.now() + 1500; while (Date.now() < until) {} }
  if (this.i + 1 < ${steps}) Engine.addModule(new Dot(this.i + 1))
  return kDontCallAgain
}
Dot.prototype.render = function (api) { api.Circle(new Vector3(this.i + 0.5, 0, 0), 0.4) }
Engine.addModule(new Dot(0))
`;

test('undo after a menu change brings the vine back; one slider drag is one undo step', () => withStudio('history-menu', async ({ page, screenshot }) => {
  await openScriptal(page, MENUS);
  await page.waitForFunction(() => window.decoStudio.state.opened && window.decoStudio.state.idle);
  const vine = signature(await scenePoints(page));
  assert.ok(vine.length > 0, 'the vine grew');
  const frame = await page.evaluate(() => window.decoStudio.store.frame);
  await page.selectOption('[name=iLeaf]', '2');
  await page.waitForFunction((f) => window.decoStudio.store.frame !== f, frame);
  await settle(page);
  assert.notEqual(signature(await scenePoints(page)), vine, 'round leaves');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => window.decoStudio.state.canRedo);
  await settle(page);
  await screenshot('history-0-menu-undone');
  assert.equal(signature(await scenePoints(page)), vine, 'undo gives the vine from before the change');
  assert.equal(await page.inputValue('[name=iLeaf]'), '3', 'and the menu value from before it');

  // A mouse drag along the branch-angle slider: many values, one undo step.
  const angle = await page.inputValue('[name=iangle]');
  const box = await page.locator('[name=iangle]').boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width / 2, y);
  await page.mouse.down();
  for (let i = 1; i <= 12; i++) { await page.mouse.move(box.x + box.width * (0.5 + 0.03 * i), y); await page.waitForTimeout(40); }
  await page.mouse.up();
  await page.waitForFunction((a) => document.querySelector('[name=iangle]').value !== a, angle);
  await settle(page);
  const recording = await page.evaluate(() => new Promise((resolve) => {
    const { client } = window.decoStudio;
    client.addEventListener('message', function got({ detail }) {
      if (detail.type === 'recording') { client.removeEventListener('message', got); resolve(detail.events); }
    });
    client.send('recording');
  }));
  const moves = recording.events.filter((e) => e.type === 'menu' && e.name === 'iangle');
  assert.ok(moves.length >= 3, `the drag sent ${moves.length} values (a live preview)`);
  assert.ok(moves.slice(1).every((e) => e.continues), 'every value after the first continues the drag');
  await page.keyboard.press('Control+z');
  await page.waitForFunction((a) => document.querySelector('[name=iangle]').value === a, angle);
  await settle(page);
  assert.equal(signature(await scenePoints(page)), vine, 'one undo takes the whole drag back');
}));

test('the status line counts the steps while the model grows; a slow step shows the busy indicator', () => withStudio('history-play', async ({ page, screenshot }) => {
  await page.evaluate((source) => window.decoStudio.client.send('open', { source, name: 'grower.js' }), grower(150, 60));
  const seen = new Set();
  let busy = false;
  const until = Date.now() + 20_000;
  while (Date.now() < until) {
    const now = await page.evaluate(() => ({ text: document.querySelector('#status').textContent, busy: document.querySelector('#status').classList.contains('busy'),
                                              step: window.decoStudio.state.step, idle: window.decoStudio.state.idle }));
    const step = /step (\d+)/.exec(now.text)?.[1];
    if (step) seen.add(step);
    // (A session process that starts slowly may be busy before its first step too.)
    if (now.busy && /Working…/.test(now.text) && now.step >= 55 && !busy) { busy = true; await screenshot('history-1-busy'); }
    if (now.step >= 149 && now.idle) break;
    await page.waitForTimeout(50);
  }
  assert.ok(seen.size >= 5, `the status line showed the steps ${[...seen].join(', ')}`);
  assert.ok(busy, 'the 1.5 s step showed the busy indicator');
  await page.waitForFunction(() => !document.querySelector('#status').classList.contains('busy'));
  assert.match(await page.textContent('#status'), /Finished · step 1\d\d · 150 modules/);
}));

const folder = fs.mkdtempSync(path.join(os.tmpdir(), 'deco-history-e2e-'));
fs.writeFileSync(path.join(folder, 'grower.js'), grower(100000));
test('editing the open scriptal reloads it with a message, still playing', () => withStudio('history-reload', async ({ page }) => {
  const logged = () => page.$$eval('#log-list li', (items) => items.map((li) => li.textContent));
  await openScriptal(page, /^grower\.js$/);
  await page.waitForFunction(() => window.decoStudio.state.running && window.decoStudio.state.step > 5);
  fs.writeFileSync(path.join(folder, 'grower.js'), grower(100000).replace('0.4)', '0.3)'));
  await page.waitForFunction(() => [...document.querySelectorAll('#log-list li')].some((li) => /reloaded grower\.js/.test(li.textContent)), null, { timeout: 10_000 });
  assert.ok((await logged()).some((t) => /reloaded grower\.js \(playing\)/.test(t)));
  const step = await page.evaluate(() => window.decoStudio.state.step);
  await page.waitForFunction((s) => window.decoStudio.state.running && window.decoStudio.state.step > s + 5, step);
}, [folder]));
