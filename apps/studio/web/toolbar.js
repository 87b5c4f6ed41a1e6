// The toolbar: run control (play/pause, step, reset), history (undo, redo), export (SVG, PNG,
// PDF, glTF .glb and OBJ for 3D scenes; an animation as WebM or GIF), the events file (save the recording), the pattern-fill mode (a toggle: fill-mode.js),
// opening a file, fitting the view and help. Buttons
// carry aria-labels and their shortcut in the tooltip; setState disables what cannot be done.
// Each button calls actions[action]() (the same names as shortcuts.js).

import { SHORTCUTS, describeKeys } from './shortcuts.js';

// Icons: SVG path data on a 16 × 16 grid (stroked; "solid" ones filled).
const ICONS = {
  play: { d: 'M4 2.5v11l9-5.5z', solid: true },
  pause: { d: 'M4 2.5h3v11H4zM9 2.5h3v11H9z', solid: true },
  step: { d: 'M3 2.5v11l7-5.5zM11.5 2.5h2v11h-2z', solid: true },
  reset: { d: 'M3 8a5 5 0 1 0 1.5-3.5M3 2v3h3' },
  undo: { d: 'M5 3L2 6l3 3M2 6h7.5a4 4 0 0 1 0 8H6' },
  redo: { d: 'M11 3l3 3-3 3M14 6H6.5a4 4 0 0 0 0 8H10' },
  record: { d: 'M8 3.5a4.5 4.5 0 1 0 0 9a4.5 4.5 0 1 0 0-9z', solid: true },
  open: { d: 'M1.5 4V13h12l1.5-6H4.5L3 13M1.5 4h4l1.5 1.5h5V7' },
  fit: { d: 'M2 6V2h4M10 2h4v4M14 10v4h-4M6 14H2v-4' },
  help: { d: 'M6 6a2 2 0 1 1 3 1.7c-.7.4-1 .9-1 1.6V10M8 12.5v.5' },
};

const BUTTONS = [
  { group: 'Run', items: [
    { action: 'playPause', label: 'Play', icon: 'play' },
    { action: 'step', label: 'Step', icon: 'step' },
    { action: 'reset', label: 'Reset', icon: 'reset' } ] },
  { group: 'History', items: [
    { action: 'undo', label: 'Undo', icon: 'undo' },
    { action: 'redo', label: 'Redo', icon: 'redo' } ] },
  { group: 'Export', items: [
    { action: 'exportSvg', label: 'Export SVG', text: 'SVG' },
    { action: 'exportPng', label: 'Export PNG', text: 'PNG' },
    { action: 'exportPdf', label: 'Export PDF', text: 'PDF' },
    { action: 'exportGlb', label: 'Export glTF (.glb)', text: 'GLB' },
    { action: 'exportObj', label: 'Export OBJ', text: 'OBJ' },
    { action: 'exportWebm', label: 'Export animation (WebM): the timeline frames, else every step', text: 'WebM' },
    { action: 'exportGif', label: 'Export animation (GIF): the timeline frames, else every step', text: 'GIF' } ] },
  { group: 'Events', items: [
    { action: 'saveEvents', label: 'Save the recorded events file', text: 'Events', icon: 'record' } ] },
  { group: 'Mode', items: [
    { action: 'patternFill', label: 'Pattern fill mode', text: 'Pattern fill' } ] },
  { group: 'View', items: [
    { action: 'open', label: 'Open a scriptal or SVG file', icon: 'open' },
    { action: 'fit', label: 'Fit the scene in the view', icon: 'fit' },
    { action: 'help', label: 'Keyboard shortcuts', icon: 'help' } ] },
];

function icon(name) {
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('aria-hidden', 'true');
  svg.classList.add('icon');
  setIcon(svg, name);
  return svg;
}

function setIcon(svg, name) {
  const path = document.createElementNS('http://www.w3.org/2000/svg', 'path');
  path.setAttribute('d', ICONS[name].d);
  svg.classList.toggle('solid', !!ICONS[name].solid);
  svg.replaceChildren(path);
}

export class Toolbar {
  constructor(container, actions, mac) {
    this.buttons = new Map();
    for (const group of BUTTONS) {
      const g = document.createElement('div');
      g.className = 'tool-group';
      g.setAttribute('role', 'group');
      g.setAttribute('aria-label', group.group);
      for (const item of group.items) {
        const b = document.createElement('button');
        b.type = 'button';
        b.dataset.action = item.action;
        b.setAttribute('aria-label', item.label);
        const shortcut = SHORTCUTS.find((s) => s.action === item.action);
        b.title = shortcut ? `${item.label} (${describeKeys(shortcut.keys, mac)})` : item.label;
        if (item.icon) b.append(icon(item.icon));
        if (item.text) { const t = document.createElement('span'); t.textContent = item.text; b.append(t); }
        b.addEventListener('click', () => actions[item.action]());
        this.buttons.set(item.action, b);
        g.append(b);
      }
      container.append(g);
    }
    this.setState({ connected: false, opened: false, running: false, canUndo: false, canRedo: false });
  }

  // filling: the pattern-fill mode is on (the model's controls are off; Export PNG saves the fill
  // once there is one: fillReady).
  setState({ connected, opened, running, canUndo, canRedo, filling = false, fillReady = false }) {
    const play = this.buttons.get('playPause');
    setIcon(play.querySelector('.icon'), running ? 'pause' : 'play');
    play.setAttribute('aria-label', running ? 'Pause' : 'Play');
    play.setAttribute('aria-pressed', String(!!running));
    const live = connected && opened;
    for (const a of ['playPause', 'step', 'reset', 'exportSvg', 'exportPng', 'exportPdf', 'exportGlb', 'exportObj', 'exportWebm', 'exportGif', 'saveEvents']) this.buttons.get(a).disabled = !live;
    this.buttons.get('undo').disabled = !live || !canUndo;
    this.buttons.get('redo').disabled = !live || !canRedo;
    this.buttons.get('open').disabled = !connected;
    const fill = this.buttons.get('patternFill');
    fill.setAttribute('aria-pressed', String(filling));
    fill.disabled = !connected;
    if (filling) {
      for (const a of ['playPause', 'step', 'reset', 'undo', 'redo', 'exportSvg', 'exportPdf', 'exportGlb', 'exportObj', 'exportWebm', 'exportGif', 'saveEvents']) this.buttons.get(a).disabled = true;
      this.buttons.get('exportPng').disabled = !fillReady;
    }
  }
}
