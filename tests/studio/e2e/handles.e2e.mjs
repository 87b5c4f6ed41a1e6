// End to end (issue 5): scriptals/tools/symmetry-brush.js draws its centre and axis as handles
// (kDecoHandleFlag); the page draws them apart and picks them under the pointer; dragging the
// centre handle moves it (the scriptal sees the handle through the Brush environment); undo
// puts it back.
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio, openScriptal, toPage, drag, settle } from './harness.mjs';

// The circles drawn by pickable handle modules, largest first: {x, y, r}.
const handles = (page) => page.evaluate(() => {
  const out = [];
  for (const m of window.decoStudio.store.modules.values()) {
    if (!m.handle) continue;
    m.parts.forEach((b) => { if (b && Math.abs((b.maxX - b.minX) - (b.maxY - b.minY)) < 1e-4 && b.maxX > b.minX) out.push({ x: (b.minX + b.maxX) / 2, y: (b.minY + b.maxY) / 2, r: (b.maxX - b.minX) / 2 }); });
  }
  return out.sort((a, b) => b.r - a.r);
});

test('a handle is picked and dragged; undo puts it back', () => withStudio('handles', async ({ page, screenshot }) => {
  await openScriptal(page, /^tools\/symmetry-brush\.js$/);
  await settle(page);
  const before = await handles(page);
  assert.ok(before.length >= 2, `the symmetry brush shows ${before.length} handle discs`);
  const centre = before[0];   // the larger disc
  await screenshot('handles-0-opened');

  const [[cx, cy]] = await toPage(page, [[centre.x, centre.y]]);
  await page.mouse.move(cx, cy);
  await page.waitForFunction(() => window.decoStudio.view.hoverHandle !== null);
  const hovered = await page.evaluate(() => window.decoStudio.view.hoverHandle.bounds);
  assert.ok(Math.abs((hovered.minX + hovered.maxX) / 2 - centre.x) < 1e-4, 'the page picks the centre disc, not the line under it');
  assert.equal(await page.$eval('#view', (c) => c.style.cursor), 'grab');
  // The axis line between the discs is an inactive handle: the server never picks it, so hovering
  // it (halfway to the axis disc) shows no handle either.
  const axis = before[1];
  const [[lx, ly]] = await toPage(page, [[(centre.x + axis.x) / 2, (centre.y + axis.y) / 2]]);
  await page.mouse.move(lx, ly);
  await page.waitForFunction(() => window.decoStudio.view.hoverHandle === null);
  assert.equal(await page.$eval('#view', (c) => c.style.cursor), 'crosshair');
  await page.mouse.move(cx, cy);
  await page.waitForFunction(() => window.decoStudio.view.hoverHandle !== null);
  const target = [centre.x + 3, centre.y + 2];
  const path = Array.from({ length: 10 }, (_, i) => [centre.x + 0.3 * (i + 1), centre.y + 0.2 * (i + 1)]);
  await drag(page, await toPage(page, [[centre.x, centre.y], ...path]));
  await settle(page);
  await screenshot('handles-1-dragged');
  const moved = (await handles(page))[0];
  assert.ok(Math.hypot(moved.x - target[0], moved.y - target[1]) < 0.5, `the centre handle is at ${moved.x}, ${moved.y}, dragged to ${target}`);
  const [[mx, my]] = await toPage(page, [target]);
  await page.mouse.move(mx + 1, my);
  const picked = await page.evaluate(() => window.decoStudio.view.hoverHandle?.bounds);
  assert.ok(picked && Math.abs((picked.minX + picked.maxX) / 2 - target[0]) < 0.5 && picked.maxX - picked.minX < 1,
            `at its new place the pointer picks the centre disc, not the axis line: ${JSON.stringify(picked)}`);

  await page.keyboard.press('Control+z');
  await settle(page);
  const back = (await handles(page))[0];
  assert.ok(Math.hypot(back.x - centre.x, back.y - centre.y) < 1e-3, `undo: the centre handle is back at ${back.x}, ${back.y}`);
}));
