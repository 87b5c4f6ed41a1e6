// End to end (issue 5): the menu panel of scriptals/api/menus.js (Engine.makeMenu, Flash style,
// two panels with every item type) is shown with labels and units; moving the branch-angle
// slider calls variableUpdated and the vine grows again at the new angle; the change is an undo
// point (undo changes the scene, redo brings the new vine back; undo brings the value from
// before the change back too: history.e2e.mjs).
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio, openScriptal, settle, scenePoints } from './harness.mjs';

const MENUS = /^api\/menus\.js$/;
const signature = (points) => points.map(([x, y]) => `${x.toFixed(3)},${y.toFixed(3)}`).join(' ');

async function grow(page) {
  if (!(await page.evaluate(() => window.decoStudio.state.running))) await page.click('button[data-action="playPause"]');
  await settle(page);
  return signature(await scenePoints(page));
}

test('a slider change makes the model respond; it is an undo point', () => withStudio('menu', async ({ page, screenshot }) => {
  await openScriptal(page, MENUS);
  await page.waitForSelector('#menu-panels .menu-row');
  const panels = await page.$$eval('#menu-panels section.menu h3', (hs) => hs.map((h) => h.textContent));
  assert.deepEqual(panels, ['Initial parameters', 'Module Line parameters']);
  const kinds = await page.$$eval('#menu-panels .menu-row', (rs) => Object.fromEntries(rs.map((r) => [r.dataset.name, r.className.split(' ')[1]])));
  assert.deepEqual(kinds, { vcolor: 'kind-color', iangle: 'kind-slider', fsceneScale: 'kind-slider', iLeaf: 'kind-dropdown', sPath: 'kind-text',
                            flength: 'kind-slider', iShowJoints: 'kind-checkbox', bMirror: 'kind-checkbox', iLeafEvery: 'kind-slider' });
  assert.equal(await page.$$eval('#menu-panels hr', (h) => h.length), 1, 'the divider');
  assert.equal(await page.textContent('.menu-row[data-name=iangle] .unit'), '°');
  assert.equal(await page.textContent('.menu-row[data-name=fsceneScale] label'), 'Pattern scale:', 'a $$$/Key=Text label shows its text');

  const before = await grow(page);
  const angle = Number(await page.inputValue('[name=iangle]'));
  await screenshot('menu-0-grown');

  await page.$eval('[name=iangle]', (input) => {
    input.value = String(Number(input.value) + 40);
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.dispatchEvent(new Event('change', { bubbles: true }));
  });
  const after = await grow(page);
  await screenshot('menu-1-angle-changed');
  assert.notEqual(after, before, 'the vine grows again at the new angle');
  assert.equal(Number(await page.inputValue('[name=iangle]')), angle + 40);

  assert.equal(await page.evaluate(() => window.decoStudio.state.canUndo), true, 'a menu change is an undo point');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => window.decoStudio.state.canRedo);
  await settle(page);
  assert.notEqual(signature(await scenePoints(page)), after, 'undo takes the regrown vine away');
  await page.keyboard.press('Control+Shift+Z');
  await page.waitForFunction(() => !window.decoStudio.state.canRedo);
  assert.equal(await grow(page), after, 'redo brings it back');
}));
