// Deco Studio's page: wires the protocol client, the scene store and view, the panels and the
// keyboard together (one concept per module; this file only connects them). window.decoStudio
// exposes the live objects for the browser tests and for debugging from the console.

import { StudioClient } from './protocol.js';
import { SceneStore } from './scene-store.js';
import { SceneView } from './view.js';
import { Scene3DView } from './view3d.js';
import { pointerMessage } from './pointer-input.js';
import { MenuPanel } from './menu-panel.js';
import { Toolbar } from './toolbar.js';
import { LogPanel } from './log-panel.js';
import { LibraryPicker } from './library-picker.js';
import { FileDrop, readText } from './file-drop.js';
import { ShapesOverlay, parseShapes } from './shapes-overlay.js';
import { SymbolsPanel } from './symbols-panel.js';
import { HelpOverlay } from './help-overlay.js';
import { SourcePeek } from './source-peek.js';
import { matchShortcut } from './shortcuts.js';
import { saveFileMessage, saveText } from './save-file.js';
import { PatternFillMode } from './fill-mode.js';
import { TimelineBar } from './timeline-bar.js';
import { token, withToken } from './access-token.js';
import { ExportDialog } from './export-dialog.js';
import { FirstRun } from './first-run.js';
import { StartPage } from './start-page.js';

const $ = (selector) => document.querySelector(selector);
const mac = /Mac|iPhone|iPad/.test(navigator.platform);

const store = new SceneStore();
const view = new SceneView($('#view'), store);
const view3d = new Scene3DView($('#view3d'), store);
store.images.onReady = () => view.imagesChanged();
const shapes = new ShapesOverlay();
view.addOverlay((ctx, unit, pointer) => shapes.paint(ctx, unit, pointer));
const boundary = new ShapesOverlay({ hover: false });  // the shape a fill tool fills
view.addOverlay((ctx, unit, pointer) => boundary.paint(ctx, unit, pointer));
const client = new StudioClient(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}${withToken('/ws')}`);
const send = (type, fields) => client.send(type, fields);

// What the session shows: the open scriptal, its run state, and what to re-open after a reconnect.
// lastOpen becomes the request of the last `open` that succeeded (its `opened` came back).
const state = { connected: false, opened: null, running: false, idle: true, busy: false, canUndo: false, canRedo: false,
                step: 0, modules: 0, frame: 0, pendingOpen: null, lastOpen: null, lastShapes: null, session: null };

const log = new LogPanel($('#log-list'), (location) => peek.show(location, state.opened));
const peek = new SourcePeek($('#peek-dialog'));
const pageError = (error) => log.add({ level: 'error', text: error.message ?? String(error) });
store.images.onError = pageError;
if (!token) pageError(new Error('this address has no ?token=…: open the URL that `deco studio` printed'));
const menus = new MenuPanel($('#menu-panels'), (owner, name, value, continues) => {
  if (fill.active) fill.change(owner, name, value); else send('menu', { owner, name, value, continues });
}, pageError);
// The pattern-fill mode shows its own scene and panels; the model's come back when it ends.
let modelPanels = [];
const fill = new PatternFillMode($('#fill-form'), send, {
  enter: () => { show3D(false); startPage.hide(); view.store = fill.store; view.cacheView = null; view.fitted = false; view.sceneChanged(); refreshChrome(); },
  leave: () => { view.store = store; view.cacheView = null; view.fitted = false; show3D(store.is3D); view.sceneChanged(); menus.show(modelPanels); refreshChrome(); },
  shown: () => {
    const size = `${fill.result.width}x${fill.result.height}`;
    if (size !== fill.shownSize) { fill.shownSize = size; view.fitted = false; }
    view.sceneChanged();
    refreshChrome();
  },
  panels: (panels) => menus.show(panels),
  error: pageError,
});
const symbols = new SymbolsPanel($('#symbols'), send, readText, (index, svg) => firstRun.symbolReplaced(index, svg));
const help = new HelpOverlay($('#help-dialog'), mac);
const pick = (entry) => {
  if (fill.active) fill.toggle();
  open({ path: entry.path, root: entry.root });
};
const library = new LibraryPicker($('#library-list'), $('#library-filter'), pick);
const startPage = new StartPage($('#start-page'), pick);
$('#show-gallery').addEventListener('click', () => startPage.show(library.entries));

function open(request) {
  state.pendingOpen = request;
  if (request.source !== undefined) peek.remember(request.name, request.source);
  if (!send('open', request)) pageError(new Error('not connected to the studio server'));
}

function loadShapes(name, svg) {
  try { shapes.set(parseShapes(svg, name)); } catch (error) { pageError(error); return; }
  state.lastShapes = svg;
  send('shapes', { svg });
  shapes.shown = true;
  $('#tool-mode').hidden = false;
  $('#tool-click').checked = true;
  view.invalidate();
  log.add({ level: 'info', text: `${name}: ${shapes.paths.length} shape(s) to click into` });
}

const files = new FileDrop(document.body, $('#svg-dialog'), {
  scriptal: (name, source) => open({ source, name }),
  shapes: loadShapes,
  symbol: (index, name, svg) => symbols.replace(index, svg),
  png: (file) => fill.usePng(file),
  exposed: () => symbols.exposed,
  error: pageError,
});

// What acts on the model does nothing while the pattern-fill mode is on (its buttons are off too;
// this covers the shortcuts).
const onModel = (act) => () => { if (!fill.active) act(); };
const actions = {
  playPause: onModel(() => send(state.running ? 'pause' : 'play')),
  step: onModel(() => send('step')),
  reset: onModel(() => send('reset')),
  undo: onModel(() => send('undo')),
  redo: onModel(() => send('redo')),
  exportSvg: onModel(() => send('export', { format: 'svg' })),
  exportPng: () => {
    if (!fill.active) { exportDialog.open(); return; }
    const file = fill.exportFile();
    if (file) { saveFileMessage(file); log.add({ level: 'info', text: `exported ${file.name}` }); }
  },
  patternFill: () => fill.toggle(),
  exportPdf: onModel(() => send('export', { format: 'pdf' })),
  exportGlb: onModel(() => send('export', { format: 'glb' })),
  exportObj: onModel(() => send('export', { format: 'obj' })),
  exportWebm: onModel(() => send('export', { format: 'webm' })),
  exportGif: onModel(() => send('export', { format: 'gif' })),
  saveEvents: onModel(() => send('recording')),
  open: () => files.choose(),
  fit: () => (view3d.active ? view3d.fit() : view.fit()),
  help: () => help.toggle(),
  close: () => { for (const d of document.querySelectorAll('dialog[open]')) d.close(); },
};
const toolbar = new Toolbar($('#toolbar'), actions, mac);
const exportDialog = new ExportDialog($('#export-dialog'), () => store.sceneBBox ?? store.contentBounds(),
                                      (size) => send('export', { format: 'png', ...size }));
const firstRun = new FirstRun($('#first-run-hint'), view.canvas,
                              { boundary, loadShapes, symbols, send, log: (entry) => log.add(entry), error: pageError,
                                pointerTool: (name) => {
                                  // The shapes to click into belong to click tools: hidden for the others.
                                  $(`#tool-${name}`).checked = true;
                                  shapes.shown = name === 'click';
                                  $('#tool-mode').hidden = !(shapes.shown && shapes.loaded);
                                  view.invalidate();
                                } });
const timeline = new TimelineBar($('#timeline'), send);

function refreshChrome() {
  toolbar.setState({ ...state, opened: state.opened !== null, filling: fill.active, fillReady: fill.result !== null });
  const status = $('#status');
  status.textContent = !state.connected ? 'Disconnected — reconnecting…'
    : fill.active ? (fill.result ? `Pattern fill · ${fill.result.path} · ${fill.result.width} × ${fill.result.height} px` : 'Pattern fill — choose a scriptal and a pattern')
    : !state.opened ? 'Connected — pick a scriptal'
    : `${state.busy ? 'Working…' : !state.running ? 'Paused' : !state.idle ? 'Growing' : state.modules ? 'Finished' : 'Ready'} · step ${state.step} · ${state.modules} modules · ${store.primitiveCount()} primitives`;
  status.classList.toggle('busy', state.connected && state.busy);
  firstRun.update(state);
  $('#connection').dataset.state = state.connected ? 'open' : 'closed';
  $('#connection').textContent = state.connected ? `session ${state.session ?? '…'}` : 'offline';
}

client.addEventListener('status', ({ detail }) => {
  state.connected = detail === 'open';
  if (detail === 'open') {
    store.images.clear();
    // A new connection is a new session: bring back what was open.
    if (state.lastOpen) send('open', state.lastOpen);
    if (state.lastShapes) send('shapes', { svg: state.lastShapes });
    fill.request();
  } else if (detail === 'closed') {
    state.running = false;
  }
  refreshChrome();
});

client.addEventListener('message', ({ detail: m }) => {
  switch (m.type) {
    case 'hello':
      state.session = m.session;
      if (m.version !== 1) log.add({ level: 'warning', text: `the server speaks protocol version ${m.version}; this page, version 1` });
      break;
    case 'opened': {
      const same = state.opened && state.opened.path === m.path && state.opened.root === m.root && state.opened.name === m.name;
      state.opened = m;
      const p = state.pendingOpen;
      if (p && (p.source !== undefined ? m.root === null && m.name === p.name : m.path === p.path && m.root === p.root)) {
        state.lastOpen = p;
        state.pendingOpen = null;
      }
      if (!same) { view.fitted = false; view3d.fitted = false; log.add({ level: 'info', text: `opened ${m.name ?? m.path}` }); }
      startPage.hide();
      symbols.show(m.exposed);
      library.markCurrent(m.root === null ? null : m.path, m.root);
      document.title = `${m.name ?? m.path} — Deco Studio`;
      $('#scriptal-name').textContent = m.name ?? m.path;
      firstRun.opened(m, state, same);
      break;
    }
    case 'busy': state.busy = !!m.busy; break;
    case 'menus': modelPanels = m.panels ?? []; if (!fill.active) menus.show(modelPanels); break;
    case 'fill': fill.take(m); break;
    case 'state':
      Object.assign(state, { running: !!m.running, idle: m.idle !== false, step: m.step, modules: m.modules, canUndo: !!m.canUndo, canRedo: !!m.canRedo, frame: m.frame,
                             timeline: m.timeline ?? 0, timelineFrame: m.timelineFrame ?? null });
      timeline.update(state);
      break;
    case 'log': log.add(m); break;
    case 'image': try { store.images.add(m); } catch (error) { pageError(error); } break;
    case 'file': saveFileMessage(m); log.add({ level: 'info', text: `exported ${m.name}` }); break;
    case 'recording': {
      const base = (state.opened?.name ?? 'session').replace(/\.[^.]*$/, '');
      saveText(`${base}.events.json`, JSON.stringify(m.events, null, 2) + '\n');
      break;
    }
    case 'error':
      log.add({ level: 'error', text: `server: ${m.message}${m.request ? ` (${m.request})` : ''}` });
      break;
    default:
      log.add({ level: 'warning', text: `unknown message type "${m.type}" from the server` });
  }
  refreshChrome();
});

// A 3D scene shows in the 3D view instead of the 2D canvas.
function show3D(on) {
  if (on === view3d.active) return;
  view3d.canvas.hidden = !on;
  view.canvas.hidden = on;
  if (on) { view3d.resize(); view3d.rebuild(); } else view.resize();
}

client.addEventListener('scene', ({ detail }) => {
  if (startPage.auto) startPage.hide();  // a scene to look at (the Gallery button's page stays)
  const touched = store.apply(detail);
  if (view.store === store) show3D(store.is3D);
  if (view3d.active) view3d.sceneChanged(detail.full ? [...store.modules.keys(), ...view3d.objects.keys()] : touched);
  else view.sceneChanged();
  refreshChrome();
});
client.addEventListener('protocol-error', ({ detail }) => pageError(detail));

// Pointer input: strokes to the session, or clicks into shapes in the click tool.
let stroke = null;
view.onPointer = (phase, event, x, y) => {
  if (!state.opened || fill.active) return;
  if (shapes.loaded && $('#tool-click').checked) {
    if (phase === 'down') stroke = { x, y };
    if (phase === 'up' && stroke && Math.hypot(x - stroke.x, y - stroke.y) < 5) {
      const p = view.transform.screenToScene(x, y);
      send('click', { x: p.x + 0, y: p.y + 0 });
    }
    if (phase === 'up') stroke = null;
    return;
  }
  if (phase === 'down') stroke = { start: event.timeStamp };
  if (!stroke) return;
  const message = pointerMessage(phase, event, x, y, view3d.active ? view3d.brushTransform : view.transform, stroke.start);
  if (message) send('pointer', message);
  if (phase === 'up') stroke = null;
};
view3d.onPointer = view.onPointer;

// Keyboard: shortcuts anywhere but in text fields; other keys on the canvas go to the model
// (down, and then up; modifier keys only as the modifier fields of other keys).
const MODIFIERS = new Set(['Control', 'Shift', 'Alt', 'Meta', 'AltGraph', 'CapsLock']);
const keysToModel = new Set();
const typing = (e) => e.target.closest?.('input:not([type=range]):not([type=checkbox]):not([type=color]), select, textarea');
const keyMessage = (e, phase) => ({ key: e.key, phase, shift: e.shiftKey, ctrl: e.ctrlKey, alt: e.altKey, meta: e.metaKey });
document.addEventListener('keydown', (e) => {
  if (typing(e) && e.key !== 'Escape') return;
  if (e.key === ' ' && !e.ctrlKey && !e.metaKey && !e.altKey) {
    if (!e.repeat) view.setSpaceHeld(true);
    e.preventDefault();
    return;
  }
  const action = matchShortcut(e, mac);
  if (action) {
    if (action === 'close' && !document.querySelector('dialog[open]')) return;
    e.preventDefault();
    actions[action]();
    return;
  }
  if ((e.target === view.canvas || e.target === view3d.canvas) && state.opened && !fill.active && !MODIFIERS.has(e.key)) {
    keysToModel.add(e.key);
    send('key', keyMessage(e, 'down'));
  }
});
document.addEventListener('keyup', (e) => {
  if (e.key === ' ') {
    if (view.spaceHeld && !view.setSpaceHeld(false) && !typing(e) && state.opened) actions.playPause();
    return;
  }
  if (keysToModel.delete(e.key) && state.opened) send('key', keyMessage(e, 'up'));
});
window.addEventListener('blur', () => view.setSpaceHeld(false));

for (const radio of document.querySelectorAll('#tool-mode input')) radio.addEventListener('change', () => view.canvas.focus());

library.load().then(() => {
  fill.setLibrary(library.library);
  if (!state.opened && !state.pendingOpen) startPage.show(library.entries, true);
}).catch(pageError);
client.connect();
refreshChrome();

window.decoStudio = { store, view, view3d, client, state, shapes, boundary, actions, fill, timeline, startPage };
