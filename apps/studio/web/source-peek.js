// Shows the lines around a log entry's location (file:line:col) in a <dialog>, the line itself
// marked and a caret under the column. The source is a dropped file's text (found by its name), or
// a library file fetched from /files/<root>/<path> (the open scriptal, or a file next to it).

import { withToken } from './access-token.js';

export class SourcePeek {
  constructor(dialog) {
    this.dialog = dialog;
    this.sources = new Map();    // file name → text, for dropped files
  }

  remember(name, text) { this.sources.set(name, text); }

  async source(file, opened) {
    if (this.sources.has(file)) return this.sources.get(file);
    // The server runs a dropped file from a temporary folder: its errors name that path.
    const base = file.split('/').pop();
    if (this.sources.has(base)) return this.sources.get(base);
    if (opened?.root === null || opened?.root === undefined) throw new Error(`${file}: no source is known for it`);
    const folder = opened.path.includes('/') ? opened.path.slice(0, opened.path.lastIndexOf('/') + 1) : '';
    const candidates = [file, opened.path.endsWith(file) ? opened.path : null, folder + base].filter(Boolean);
    for (const path of candidates) {
      const r = await fetch(withToken(`/files/${opened.root}/${path.split('/').map(encodeURIComponent).join('/')}`));
      if (r.ok) return r.text();
    }
    throw new Error(`${file}: not found in the library`);
  }

  async show(location, opened) {
    const pre = this.dialog.querySelector('pre');
    this.dialog.querySelector('.peek-title').textContent = `${location.file}:${location.line}${location.col ? ':' + location.col : ''}`;
    pre.replaceChildren();
    try {
      const lines = (await this.source(location.file, opened)).split(/\r?\n/);
      const from = Math.max(1, location.line - 4), to = Math.min(lines.length, location.line + 4);
      const width = String(to).length;
      for (let n = from; n <= to; n++) {
        const line = document.createElement('span');
        line.className = n === location.line ? 'peek-line peek-hit' : 'peek-line';
        line.textContent = `${String(n).padStart(width)} │ ${lines[n - 1]}`;
        pre.append(line);
        if (n === location.line && location.col > 0) {
          const caret = document.createElement('span');
          caret.className = 'peek-caret';
          caret.textContent = `${' '.repeat(width)} │ ${' '.repeat(location.col - 1)}^`;
          pre.append(caret);
        }
      }
    } catch (error) {
      pre.textContent = error.message;
    }
    this.dialog.showModal();
  }
}
