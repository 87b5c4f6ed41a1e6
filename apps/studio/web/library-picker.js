// The scriptal picker: GET /api/library ({roots, scriptals: [{path, root, title, group}]}) as a
// filterable list grouped as the server groups it — Tools, Fills, Patterns, Paper, API, then the
// folders of the command line — each entry its whole title over its path. Choosing an entry calls
// onPick({path, root, title}); the entry of the open scriptal is marked (aria-current).

import { withToken } from './access-token.js';

export const GROUPS = ['Tools', 'Fills', 'Patterns', 'Paper', 'API'];

// The entries in group order (the known groups first, then the others as they come), each
// group's in library order: [[group, entries]].
export function grouped(entries) {
  const groups = new Map(GROUPS.map((g) => [g, []]));
  for (const e of entries) {
    const g = e.group ?? 'Library';
    if (!groups.has(g)) groups.set(g, []);
    groups.get(g).push(e);
  }
  return [...groups].filter(([, list]) => list.length > 0);
}

// An entry's label: its whole title over its path (two spans, .title and .file).
export function entryLabel(e) {
  const title = document.createElement('span');
  title.className = 'title';
  title.textContent = e.title || e.path;
  const file = document.createElement('span');
  file.className = 'file';
  file.textContent = e.path;
  return [title, file];
}

export class LibraryPicker {
  constructor(container, filterInput, onPick) {
    this.container = container;
    this.filterInput = filterInput;
    this.onPick = onPick;
    this.entries = [];
    this.roots = [];
    this.current = null;
    filterInput.addEventListener('input', () => this.render());
  }

  async load() {
    const response = await fetch(withToken('/api/library'));
    if (!response.ok) throw new Error(`GET /api/library: HTTP ${response.status}: ${(await response.text()).trim()}`);
    const library = await response.json();
    this.library = library;
    this.roots = library.roots ?? [];
    this.entries = library.scriptals ?? [];
    this.render();
  }

  markCurrent(path, root) {
    this.current = path === null ? null : `${root}/${path}`;
    for (const b of this.container.querySelectorAll('button[data-key]')) {
      if (b.dataset.key === this.current) b.setAttribute('aria-current', 'true'); else b.removeAttribute('aria-current');
    }
  }

  render() {
    const words = this.filterInput.value.toLowerCase().split(/\s+/).filter(Boolean);
    const shown = this.entries.filter((e) => words.every((w) => `${e.path} ${e.title}`.toLowerCase().includes(w)));
    this.container.replaceChildren();
    if (shown.length === 0) {
      const p = document.createElement('p');
      p.className = 'empty';
      p.textContent = this.entries.length ? 'No scriptal matches.' : 'The library is empty.';
      this.container.append(p);
      return;
    }
    for (const [group, entries] of grouped(shown)) {
      const h = document.createElement('h4');
      h.textContent = group;
      const list = document.createElement('ul');
      this.container.append(h, list);
      for (const e of entries) list.append(this.entry(e));
    }
  }

  entry(e) {
    const rootName = this.roots.find((r) => r.index === e.root)?.name ?? `root ${e.root}`;
    const b = document.createElement('button');
    b.type = 'button';
    b.dataset.key = `${e.root}/${e.path}`;
    b.dataset.path = e.path;
    b.append(...entryLabel(e));
    b.title = `${rootName}/${e.path}`;
    if (b.dataset.key === this.current) b.setAttribute('aria-current', 'true');
    b.addEventListener('click', () => this.onPick(e));
    const li = document.createElement('li');
    li.append(b);
    return li;
  }
}
