// What a scriptal shows when it is first opened (`opened.input`, docs/studio-protocol.md): a
// model that needs no input starts growing (the page sends `play`, and `pause` past
// AUTO_PLAY_MODULES unless the user took over); a tool that waits for input
// gets a hint over the canvas until the first stroke; a click-into-shapes tool gets the
// library's default shapes to click into (`opened.defaultShapes`, unless shapes were loaded); a
// boundary tool gets the default shape as its boundary, drawn as a dashed outline (the page's
// overlay: never exported), and plays; it keeps the last boundary it was given across a live reload.

import { withToken } from './access-token.js';
import { parseShapes } from './shapes-overlay.js';

export const AUTO_PLAY_MODULES = 200_000;

const HINTS = {
  stroke: (name) => `Drag on the canvas to paint with ${name}.`,
  click: () => 'Click into one of the dashed shapes to fill it — or drop an SVG file of shapes of your own.',
  boundary: () => 'It grows inside the dashed outline. Symbols → Replace… gives it a shape of your own.',
};

async function fetchFile({ root, path }) {
  const response = await fetch(withToken(`/files/${root}/${path.split('/').map(encodeURIComponent).join('/')}`));
  if (!response.ok) throw new Error(`GET /files/${root}/${path}: HTTP ${response.status}`);
  return response.text();
}

export class FirstRun {
  // page: {boundary (a ShapesOverlay), loadShapes(name, svg), symbols (a SymbolsPanel), send,
  // pointerTool('brush' | 'click'), log(entry), error}
  constructor(hint, canvas, page) {
    this.hint = hint;
    this.page = page;
    this.input = 'none';
    this.boundarySvg = null;
    this.autoPlaying = false;   // it runs because it was opened: the page may pause it
    canvas.addEventListener('pointerdown', () => { this.hint.hidden = true; this.autoPlaying = false; });
  }

  async opened(m, state, same) {
    this.input = m.input ?? null;   // (a server that does not say: nothing happens on its own)
    if (!same) {
      this.boundarySvg = null;
      this.page.boundary.set([]);
      const hint = HINTS[this.input];
      this.hint.textContent = hint ? hint(m.name ?? m.path) : '';
      this.hint.hidden = !hint;
      // Shapes loaded for another tool stay, but the pointer goes back to strokes unless this one clicks.
      if (this.input && this.input !== 'click') this.page.pointerTool('brush');
      this.autoPlaying = this.input === 'none';
      if (this.autoPlaying) this.page.send('play');
    }
    try {
      if (this.input === 'click' && !state.lastShapes && m.defaultShapes) {
        this.page.loadShapes(m.defaultShapes.path.split('/').pop(), await fetchFile(m.defaultShapes));
      } else if (this.input === 'click' && !same && state.lastShapes) {
        this.page.pointerTool('click');
      } else if (this.input === 'boundary') {
        const svg = this.boundarySvg ?? (m.defaultShapes ? await fetchFile(m.defaultShapes) : null);
        if (svg) { this.page.symbols.replace(0, svg); this.page.send('play'); }
      }
    } catch (error) {
      this.page.error(error);
    }
  }

  // A symbol was replaced (svg null: back to the scriptal's default, whose outline the page does not know).
  symbolReplaced(index, svg) {
    if (this.input !== 'boundary' || index !== 0) return;
    this.boundarySvg = svg;
    try { this.page.boundary.set(svg ? parseShapes(svg) : []); } catch (error) { this.page.error(error); }
  }

  update(state) {
    if (!state.opened) this.hint.hidden = true;
    if (this.autoPlaying && state.running && state.modules > AUTO_PLAY_MODULES) {
      this.autoPlaying = false;
      this.page.send('pause');
      this.page.log({ level: 'info', text: `paused at step ${state.step} (${state.modules} modules): press Play to let it grow on` });
    }
  }
}
