// The scriptal picker: GET /api/library ({roots, scriptals: [{path, root, title}]}) as a filterable
// list grouped by root and folder. Choosing an entry calls onPick({path, root, title}); the entry
// of the open scriptal is marked (aria-current).

import { withToken } from './access-token.js';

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
    let heading = null, list = null;
    for (const e of shown) {
      const rootName = this.roots.find((r) => r.index === e.root)?.name ?? `root ${e.root}`;
      const slash = e.path.lastIndexOf('/');
      const folder = `${rootName}${slash >= 0 ? '/' + e.path.slice(0, slash) : ''}`;
      if (folder !== heading) {
        heading = folder;
        const h = document.createElement('h4');
        h.textContent = folder;
        list = document.createElement('ul');
        this.container.append(h, list);
      }
      const b = document.createElement('button');
      b.type = 'button';
      b.dataset.key = `${e.root}/${e.path}`;
      b.dataset.path = e.path;
      const title = document.createElement('span');
      title.className = 'title';
      // Titles often repeat the file name ("tree.js — the paper's …"): shown once, below.
      const fileName = e.path.slice(slash + 1);
      title.textContent = (e.title || e.path).replace(new RegExp(`^\\S*${fileName.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}\\s*[—–:-]\\s*`), '') || fileName;
      const file = document.createElement('span');
      file.className = 'file';
      file.textContent = fileName;
      b.append(title, file);
      b.title = `${rootName}/${e.path}`;
      if (b.dataset.key === this.current) b.setAttribute('aria-current', 'true');
      b.addEventListener('click', () => this.onPick(e));
      const li = document.createElement('li');
      li.append(b);
      list.append(li);
    }
  }
}
