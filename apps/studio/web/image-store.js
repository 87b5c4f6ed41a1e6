// The pictures that image ops (op 8, docs/studio-protocol.md) draw: the server's `image` messages
// ({key, width, height, png}), kept by key for the whole connection. The size is known as soon as
// the message arrives (scene bounds need it); the decoded bitmap comes later, asynchronously,
// through `decode` (createImageBitmap in the page; tests pass their own), and onReady(key) then
// tells the view to repaint. A malformed message throws an Error naming the field.

export function decodePng(base64) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return createImageBitmap(new Blob([bytes], { type: 'image/png' }));
}

export class ImageStore {
  constructor(decode = decodePng) {
    this.decode = decode;
    this.sizes = new Map();    // key → {width, height}
    this.bitmaps = new Map();  // key → what decode resolved to (an ImageBitmap)
    this.onReady = () => {};
    this.onError = () => {};
  }

  add(message) {
    const { key, width, height, png } = message;
    for (const [name, v] of [['key', key], ['width', width], ['height', height]])
      if (!Number.isInteger(v) || v < 0) throw new Error(`image: field "${name}" must be an integer ≥ 0, not ${v}`);
    if (typeof png !== 'string') throw new Error('image: field "png" must be a base64 string');
    this.sizes.set(key, { width, height });
    this.bitmaps.delete(key);
    Promise.resolve().then(() => this.decode(png)).then(
      (bitmap) => { if (this.sizes.has(key)) { this.bitmaps.set(key, bitmap); this.onReady(key); } },
      (error) => this.onError(new Error(`image ${key}: cannot decode its PNG: ${error.message ?? error}`)));
  }

  // A new connection's keys start anew.
  clear() { this.sizes.clear(); this.bitmaps.clear(); }
  // Forgets every picture but `key`'s.
  keepOnly(key) {
    for (const k of [...this.sizes.keys()]) if (k !== key) { this.sizes.delete(k); this.bitmaps.delete(k); }
  }

  size(key) { return this.sizes.get(key) ?? null; }
  bitmap(key) { return this.bitmaps.get(key) ?? null; }
}
