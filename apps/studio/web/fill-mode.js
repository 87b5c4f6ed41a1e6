// The studio's pattern-fill mode (docs/studio-protocol.md, "Pattern fill"): a form — the pattern
// scriptal (library scriptals in a patterns/ folder), the pattern image (the library's PNGs, or a
// dropped PNG), the area's width × height (800 × 600) — whose every change sends a `fill` request
// with the menu values; the server's `fill` reply becomes the mode's own scene (a SceneStore with
// one image op, 8, drawing the PNG at one scene unit per pixel, y down), shown in the same view,
// and its panels become the menu panel's. A menu change updates the values and sends the request
// again, debounced (DEBOUNCE_MS after the last change). A failed fill leaves the last good one
// shown (the server logs why). Export PNG saves the fill's PNG: it is the full-size fill.

import { SceneStore } from './scene-store.js';
import { OP } from './dsf1.js';

const DEBOUNCE_MS = 120;
const DROP_LIMIT = 700 * 1024;  // base64 grows by 4/3: the message stays under the 1 MiB limit
const FILL_ID = 1;

export const isPatternScriptal = (entry) => /(^|\/)patterns\//.test(entry.path);

export class PatternFillMode {
  // form: the #fill-form element; send(type, fields) → bool; hooks: {enter(), leave(), shown(), panels(p), error(e)}
  constructor(form, send, hooks) {
    this.form = form;
    this.send = send;
    this.hooks = hooks;
    this.active = false;
    this.store = new SceneStore();
    this.values = new Map();   // "owner\u0000name" → {owner, name, value}
    this.result = null;        // the last `fill` reply shown
    this.pending = null;       // the last `fill` reply received (shown once its PNG is decoded)
    this.dropped = null;       // {name, dataUrl}
    this.key = 0;
    this.timer = null;
    this.scriptal = form.querySelector('[name=fill-scriptal]');
    this.pattern = form.querySelector('[name=fill-pattern]');
    this.width = form.querySelector('[name=fill-width]');
    this.height = form.querySelector('[name=fill-height]');
    this.store.images.onReady = (key) => this.showImage(key);
    this.store.images.onError = (e) => hooks.error(e);
    // Another scriptal starts from its own initial values; the other fields keep the menu's.
    this.scriptal.addEventListener('change', () => { this.values.clear(); this.request(); });
    for (const input of [this.pattern, this.width, this.height]) input.addEventListener('change', () => this.request());
  }

  // The library's pattern scriptals and PNGs ({scriptals, images} of /api/library).
  setLibrary(library) {
    const label = (e) => e.title || e.path;  // the library's title is whole already (library_roots.h)
    const option = (e) => new Option(label(e), `${e.root}/${e.path}`);
    this.scriptal.replaceChildren(...(library.scriptals ?? []).filter(isPatternScriptal).map(option));
    this.pattern.replaceChildren(...(library.images ?? []).map(option));
    if (this.dropped) this.pattern.append(new Option(`dropped: ${this.dropped.name}`, 'dropped'));
  }

  // A PNG from the user's disk as the pattern (and the mode on).
  async usePng(file) {
    if (file.size > DROP_LIMIT) throw new Error(`${file.name}: ${file.size} bytes; a dropped pattern may have at most ${DROP_LIMIT}`);
    const dataUrl = await new Promise((resolve, reject) => {
      const reader = new FileReader();
      reader.onload = () => resolve(reader.result);
      reader.onerror = () => reject(reader.error);
      reader.readAsDataURL(file);
    });
    if (!dataUrl.startsWith('data:image/png;base64,')) throw new Error(`${file.name}: not a PNG`);
    this.dropped = { name: file.name, dataUrl };
    this.pattern.querySelector('option[value=dropped]')?.remove();
    this.pattern.append(new Option(`dropped: ${file.name}`, 'dropped'));
    this.pattern.value = 'dropped';
    if (!this.active) this.toggle(); else this.request();
  }

  toggle() {
    this.active = !this.active;
    this.form.hidden = !this.active;
    if (this.active) { this.hooks.enter(); this.request(); if (this.result) this.hooks.panels(this.result.panels); }
    else { clearTimeout(this.timer); this.hooks.leave(); }
  }

  // A menu change in the fill's panels: the request again with the new value, debounced.
  change(owner, name, value) {
    this.values.set(`${owner}\u0000${name}`, { owner, name, value });
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.request(), DEBOUNCE_MS);
  }

  // The `fill` request for the form as it is; false when it cannot be sent.
  request() {
    clearTimeout(this.timer);
    if (!this.active || !this.scriptal.value || !this.pattern.value) return false;
    const [root, ...rest] = this.scriptal.value.split('/');
    const pattern = this.pattern.value === 'dropped' ? this.dropped.dataUrl : this.pattern.value.slice(this.pattern.value.indexOf('/') + 1);
    if (this.pattern.value !== 'dropped' && this.pattern.value.split('/')[0] !== root) {
      this.hooks.error(new Error('the pattern image must be in the scriptal\'s library folder (or dropped)'));
      return false;
    }
    const fields = { path: rest.join('/'), root: Number(root), pattern,
                     width: Number(this.width.value), height: Number(this.height.value), values: [...this.values.values()] };
    return this.send('fill', fields);
  }

  // The server's `fill` reply: its PNG joins the mode's images; it is shown once decoded.
  take(message) {
    this.pending = message;
    this.store.images.add({ key: ++this.key, width: message.width, height: message.height, png: message.png });
    this.hooks.panels(message.panels ?? []);
  }

  showImage(key) {
    if (key !== this.key || !this.pending) return;
    const m = this.pending;
    this.result = m;
    this.store.images.keepOnly(key);
    const box = { minX: 0, minY: 0, maxX: m.width, maxY: m.height };
    const ops = new Float32Array([OP.style, 0, 0, 0, 0, 0, 0, 0, 0, 0, OP.image, key, 1, 0, 0, 1, 0, 0]);
    this.store.apply({ frame: this.store.frame + 1, full: true, sceneBBox: box, yDown: true, removed: [], order: [],
                       changed: [{ id: FILL_ID, renderId: 0, handle: false, inactiveHandle: false, ops }] });
    this.hooks.shown();
  }

  // The file to save for Export PNG: the fill as the server made it.
  exportFile() {
    if (!this.result) return null;
    const stem = this.result.path.replace(/^.*\//, '').replace(/\.[^.]*$/, '');
    return { name: `${stem}-${this.result.width}x${this.result.height}.png`, mime: 'image/png', base64: this.result.png };
  }
}
