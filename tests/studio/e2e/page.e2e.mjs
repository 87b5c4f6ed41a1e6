// The page's own behaviour in chromium, served by `deco studio`, with server messages synthesized
// in the page (decoStudio.client.receive) and what the page sends recorded: the menu panel builds
// every item type of both menu styles and sends 1-based drop-downs, 0/1 checkboxes, colour
// vectors; a repeated menus message keeps the controls; shortcuts send undo/redo/play and Space
// held while dragging pans instead; handles are drawn and picked; the help overlay lists every
// shortcut; the view is retina-sharp (the backing store is devicePixelRatio × its CSS size); a
// dropped SVG becomes shapes to click into (a click inside one sends its scene point) or, asked
// in a dialog, a replacement symbol; the symbols panel enables and resets exposed geometry.
import test from 'node:test';
import assert from 'node:assert/strict';
import { withStudio } from './harness.mjs';
import { SHORTCUTS } from '../../../apps/studio/web/shortcuts.js';

const MENUS = { type: 'menus', panels: [
  { title: 'Flower', owner: 'Flower', items: [
    { type: 'float', name: 'fLength', label: 'Stem length', value: 0.5, min: 0, max: 2, step: 0.01, unit: 'cm' },
    { type: 'integer', name: 'iLeaves', label: 'Leaves', value: 3, min: 1, max: 9 },
    { type: 'boolean', name: 'iBloom', label: 'Flowers', value: 1 },
    { type: 'divider', name: 'sdiv', label: ' ' },
    { type: 'choice', name: 'iShape', label: '$$$/Flower/Shape=Petal shape', value: 2, choices: ['Round', 'Pointed', 'Heart'] },
    { type: 'vector', name: 'vColor', label: 'Petal colour', value: [1, 0, 0] },
    { type: 'string', name: 'sName', label: 'Name', value: 'rose' } ] },
  { title: 'Photoshop-style parameters', owner: 'modelParameters', items: [
    { type: 'float', name: 'scale', label: 'Scale', value: 10, min: 1, max: 100, step: 1 },
    { type: 'boolean', name: 'leaves', label: 'Leaves', value: false } ] },
] };

test('menus, shortcuts, handles, help and a sharp view', () => withStudio('page', async ({ page, screenshot }) => {
  await page.evaluate(() => {
    const { client, state } = window.decoStudio;
    window.sent = [];
    client.send = (type, fields = {}) => { window.sent.push({ type, ...fields }); return true; };
    state.opened = { path: 'synthetic.js', root: 0 };
  });
  const receive = (m) => page.evaluate((msg) => window.decoStudio.client.receive(JSON.stringify(msg)), m);
  // What the page sent since the last call; with `count`, waits until that many are there first.
  const sent = async (count = 0) => {
    if (count) await page.waitForFunction((n) => window.sent.length >= n, count);
    return page.evaluate(() => window.sent.splice(0));
  };

  await receive(MENUS);
  const rows = await page.$$eval('#menu-panels .menu-row', (rs) => rs.map((r) => `${r.dataset.owner}.${r.dataset.name}:${r.className.split(' ')[1]}`));
  assert.deepEqual(rows, ['Flower.fLength:kind-slider', 'Flower.iLeaves:kind-slider', 'Flower.iBloom:kind-checkbox', 'Flower.iShape:kind-dropdown',
                         'Flower.vColor:kind-color', 'Flower.sName:kind-text', 'modelParameters.scale:kind-slider', 'modelParameters.leaves:kind-checkbox']);
  assert.equal(await page.$$eval('#menu-panels hr', (h) => h.length), 1);
  assert.equal(await page.textContent('label[for="' + await page.$eval('[name=iShape]', (e) => e.id) + '"]'), 'Petal shape');
  assert.equal(await page.textContent('.menu-row[data-name=fLength] .unit'), 'cm');
  // Every control has a label the accessibility tree names it by.
  for (const name of ['fLength', 'iLeaves', 'iBloom', 'iShape', 'vColor', 'sName', 'scale', 'leaves']) {
    assert.ok(await page.$eval(`[name=${name}]`, (e) => e.labels.length > 0 && e.labels[0].textContent.length > 0), `${name} is labelled`);
  }
  await screenshot('page-0-menus');

  await page.fill('.menu-row[data-name=fLength] .menu-number', '1.25');
  await page.press('.menu-row[data-name=fLength] .menu-number', 'Enter');
  await page.click('[name=iBloom]');
  await page.selectOption('[name=iShape]', '3');
  await page.$eval('[name=vColor]', (e) => { e.value = '#00ff00'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  await page.fill('[name=sName]', 'tulip');
  await page.press('[name=sName]', 'Enter');
  await page.click('[name=leaves]');
  await page.focus('[name=iLeaves]');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => window.sent.some((m) => m.name === 'iLeaves'));
  await page.waitForTimeout(100);   // (a duplicate commit of the slider would come within a frame)
  const menuMessages = (await sent()).filter((m) => m.type === 'menu').map(({ owner, name, value }) => [owner, name, value]);
  assert.equal(menuMessages.filter(([, n]) => n === 'iLeaves').length, 1, 'one keyboard step of a slider is one menu change');
  const last = new Map(menuMessages.map(([o, n, v]) => [`${o}.${n}`, v]));
  assert.deepEqual(Object.fromEntries(last), { 'Flower.fLength': 1.25, 'Flower.iBloom': 0, 'Flower.iShape': 3, 'Flower.vColor': [0, 1, 0],
                                               'Flower.sName': 'tulip', 'modelParameters.leaves': true, 'Flower.iLeaves': 4 });

  // The same structure again (the server's echo): the controls stay, the values follow.
  const idBefore = await page.$eval('[name=fLength]', (e) => e.id);
  await receive({ ...MENUS, panels: [{ ...MENUS.panels[0], items: MENUS.panels[0].items.map((i) => (i.name === 'fLength' ? { ...i, value: 1.25 } : i)) }, MENUS.panels[1]] });
  assert.equal(await page.$eval('[name=fLength]', (e) => e.id), idBefore);
  assert.equal(await page.inputValue('.menu-row[data-name=fLength] .menu-number'), '1.25');
  // A bad item is reported in the log, the rest shown.
  await receive({ type: 'menus', panels: [{ title: 'T', owner: 'T', items: [{ type: 'knob', name: 'k', value: 1 }, { type: 'float', name: 'fOk', value: 1 }] }] });
  assert.deepEqual(await page.$$eval('#menu-panels .menu-row', (rs) => rs.map((r) => r.dataset.name)), ['fOk']);
  assert.match(await page.textContent('#log-list'), /menu item "k": unknown type "knob"/);

  // Shortcuts (the canvas focused): Ctrl+Z, Ctrl+Shift+Z, a Space tap, '.', Shift+R.
  await page.focus('#view');
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+Shift+Z');
  await page.keyboard.press('Space');
  await page.keyboard.press('.');
  await page.keyboard.press('Shift+R');
  assert.deepEqual((await sent(5)).map((m) => m.type), ['undo', 'redo', 'play', 'step', 'reset']);

  // A scene with a handle; Space held while dragging pans (no pointer message, no play).
  const frame = await page.evaluate(async () => {
    const { encodeFrame, OP } = await import('/static/dsf1.js');
    const style = [OP.style, 0, 0, 0, 1, 0.2, 0.6, 0.2, 1, 1];
    const frameBytes = encodeFrame({ frame: 5, full: true, sceneBBox: { minX: 0, minY: 0, maxX: 100, maxY: 100 }, yDown: true, changed: [
      { id: 1, ops: new Float32Array([...style, OP.polygon, 4, 10, 10, 90, 10, 90, 90, 10, 90]) },
      { id: 2, handle: true, ops: new Float32Array([OP.pick, 1, ...style, OP.circle, 50, 50, 3]) } ] });
    window.decoStudio.view.fitted = false;
    window.decoStudio.client.receive(frameBytes);
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const { view } = window.decoStudio;
    return { dpr: devicePixelRatio, backing: [view.canvas.width, view.canvas.height], css: [view.cssWidth, view.cssHeight],
             handle: view.transform.sceneToScreen(50, 50), rect: view.canvas.getBoundingClientRect().toJSON() };
  });
  assert.equal(frame.dpr, 2);
  assert.deepEqual(frame.backing, frame.css.map((v) => Math.round(v * 2)), 'the backing store is 2× the CSS size');
  const hx = frame.rect.left + frame.handle.x, hy = frame.rect.top + frame.handle.y;
  await page.mouse.move(hx, hy);
  assert.equal(await page.evaluate(() => window.decoStudio.view.hoverHandle?.module.id), 2, 'the handle is picked under the pointer');
  assert.equal(await page.$eval('#view', (c) => c.style.cursor), 'grab');
  await page.waitForTimeout(50);
  await screenshot('page-1-handle');
  await page.mouse.down(); await page.mouse.move(hx + 20, hy + 10, { steps: 4 }); await page.mouse.up();
  await page.waitForFunction(() => window.sent.some((m) => m.phase === 'up'));
  const stroke = (await sent()).filter((m) => m.type === 'pointer');
  assert.deepEqual([stroke[0].phase, stroke.at(-1).phase], ['down', 'up']);
  assert.ok(Math.abs(stroke[0].x - 50) < 0.5 && Math.abs(stroke[0].y - 50) < 0.5, `the handle drag starts at (50, 50) in scene units: ${stroke[0].x}, ${stroke[0].y}`);

  const txBefore = await page.evaluate(() => window.decoStudio.view.transform.tx);
  await page.keyboard.down('Space');
  await page.mouse.move(hx - 100, hy); await page.mouse.down(); await page.mouse.move(hx - 40, hy, { steps: 5 }); await page.mouse.up();
  await page.keyboard.up('Space');
  assert.ok(Math.abs(await page.evaluate(() => window.decoStudio.view.transform.tx) - txBefore - 60) < 1, 'Space+drag pans by the drag');
  assert.deepEqual((await sent()).map((m) => m.type), [], 'a pan sends nothing (and a Space held to pan does not toggle play)');
  // The wheel zooms about the pointer: the scene point under it stays.
  const [mx, my] = [Math.round(hx), Math.round(hy)];
  const at = (x, y) => page.evaluate(([cx, cy]) => window.decoStudio.view.transform.screenToScene(cx, cy), [x - frame.rect.left, y - frame.rect.top]);
  const scale = () => page.evaluate(() => window.decoStudio.view.transform.scale);
  const [under, s0] = [await at(mx, my), await scale()];
  await page.mouse.move(mx, my);
  await page.mouse.wheel(0, -200);
  await page.waitForFunction((s) => window.decoStudio.view.transform.scale > s, s0);
  const after = await at(mx, my);
  assert.ok(Math.abs(after.x - under.x) < 1e-6 && Math.abs(after.y - under.y) < 1e-6, `the wheel zooms about the pointer: ${JSON.stringify([under, after])}`);

  // A dropped SVG with no symbols to replace: shapes to click into; a click inside sends `click`.
  const drop = (name, text) => page.evaluate(([n, t]) => {
    const data = new DataTransfer();
    data.items.add(new File([t], n, { type: 'image/svg+xml' }));
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, [name, text]);
  const square = '<svg xmlns="http://www.w3.org/2000/svg"><g transform="translate(20 20)"><rect width="30" height="30"/></g></svg>';
  await page.evaluate(() => window.decoStudio.view.fit());
  await drop('square.svg', square);
  await page.waitForFunction(() => window.decoStudio.shapes.loaded);
  assert.deepEqual(await sent(1), [{ type: 'shapes', svg: square }]);
  assert.equal(await page.isVisible('#tool-mode'), true);
  const inside = await page.evaluate(() => {
    const { view } = window.decoStudio, r = view.canvas.getBoundingClientRect();
    const p = view.transform.sceneToScreen(35, 35);
    return [Math.round(r.left + p.x), Math.round(r.top + p.y)];
  });
  await page.mouse.click(inside[0], inside[1]);
  const clicks = await sent(1);
  assert.equal(clicks.length, 1);
  assert.equal(clicks[0].type, 'click');
  assert.ok(Math.abs(clicks[0].x - 35) < 1 && Math.abs(clicks[0].y - 35) < 1, `click at ${clicks[0].x}, ${clicks[0].y}`);
  assert.equal(await page.evaluate(() => window.decoStudio.shapes.shapeAt({ x: 35, y: 35 })), 0, 'the group transform moved the rect');
  assert.equal(await page.evaluate(() => window.decoStudio.shapes.shapeAt({ x: 10, y: 10 })), -1);
  await screenshot('page-2-shapes');
  await page.check('#tool-brush');
  await page.mouse.click(inside[0], inside[1]);
  assert.deepEqual((await sent(2)).map((m) => `${m.type}:${m.phase}`), ['pointer:down', 'pointer:up'], 'the Brush tool strokes again');

  // With exposed symbols, a dropped SVG asks; "Replace" sends `symbol` with the panel's colour.
  await receive({ type: 'opened', path: 'synthetic.js', root: 0, name: 'synthetic.js', sceneBBox: [0, 0, 100, 100], yDown: true,
                  exposed: [{ index: 0, name: 'boundary', kind: 'callback' }, { index: 1, name: 'leaf', kind: 'geometry' }] });
  assert.deepEqual(await page.$$eval('#symbols .symbol-row label', (ls) => ls.map((l) => l.textContent)), ['boundary', 'leaf']);
  await page.$eval('#symbols input[type=color][data-index="1"]', (e) => { e.value = '#ff0000'; });
  await drop('leaf.svg', square);
  await page.waitForSelector('#svg-dialog[open]');
  await page.selectOption('#svg-use', '1');
  await page.click('#svg-dialog button[value=ok]');
  assert.deepEqual(await sent(1), [{ type: 'symbol', index: 1, svg: square, color: [1, 0, 0] }]);
  await page.uncheck('#symbol-enable-1');
  await page.click('#symbols .symbol-row:nth-child(2) button:has-text("Default")');
  assert.deepEqual(await sent(2), [{ type: 'enableSymbol', index: 1, enabled: false }, { type: 'symbol', index: 1, svg: null, color: [1, 0, 0] }]);
  await drop('not-svg.svg', 'this is not svg');
  await page.waitForFunction(() => document.querySelector('#svg-dialog').open);
  await page.click('#svg-dialog button[value=ok]');
  await page.waitForFunction(() => /not-svg\.svg: not an SVG file/.test(document.querySelector('#log-list').textContent));
  assert.deepEqual(await sent(), [], 'a file that is not SVG is not sent');

  // '?' opens the help with every shortcut; Escape closes it.
  await page.keyboard.press('?');
  await page.waitForSelector('#help-dialog[open]');
  assert.equal(await page.$$eval('#help-dialog tbody tr', (r) => r.length) >= SHORTCUTS.length, true);
  for (const s of SHORTCUTS) assert.ok((await page.textContent('#help-dialog')).includes(s.description), s.description);
  await screenshot('page-3-help');
  await page.keyboard.press('Escape');
  assert.equal(await page.$('#help-dialog[open]'), null);
}));
