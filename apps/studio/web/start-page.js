// The start page: the library as a gallery over the scene while no scriptal is open (and again
// from the library's Gallery button) — one card per scriptal, in the library's groups (Tools,
// Fills, Patterns, Paper, API, …), each with the server's thumbnail (GET /api/thumbnail: the
// scriptal run headless, a small PNG) and its whole title. Choosing a card calls onPick(entry).

import { withToken } from './access-token.js';
import { grouped, entryLabel } from './library-picker.js';

export function thumbnailUrl(entry) {
  return withToken(`/api/thumbnail?root=${entry.root}&path=${encodeURIComponent(entry.path)}`);
}

export class StartPage {
  constructor(container, onPick) {
    this.container = container;
    this.onPick = onPick;
    this.auto = false;
  }

  // auto: shown because nothing is open yet (not asked for): the first scene hides it.
  show(entries, auto = false) {
    this.auto = auto;
    this.container.replaceChildren();
    const h = document.createElement('h2');
    h.textContent = 'Pick a tool or a model to start';
    this.container.append(h);
    for (const [group, list] of grouped(entries)) {
      const section = document.createElement('section');
      const title = document.createElement('h3');
      title.textContent = group;
      const grid = document.createElement('div');
      grid.className = 'gallery-grid';
      for (const e of list) grid.append(this.card(e));
      section.append(title, grid);
      this.container.append(section);
    }
    this.container.hidden = false;
  }

  hide() { this.container.hidden = true; }
  get shown() { return !this.container.hidden; }

  card(e) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'gallery-card';
    b.dataset.path = e.path;
    const img = document.createElement('img');
    img.loading = 'lazy';
    img.alt = '';
    img.width = 240;
    img.height = 180;
    img.src = thumbnailUrl(e);
    img.addEventListener('error', () => b.classList.add('no-thumbnail'));
    b.append(img, ...entryLabel(e));
    b.addEventListener('click', () => this.onPick(e));
    return b;
  }
}
