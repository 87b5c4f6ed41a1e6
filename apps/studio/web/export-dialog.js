// The PNG export's size (the toolbar's PNG button): a <dialog> offering the view's default size
// — the scene's window with its longer side 800 pixels, as `deco run` writes it — at 1×, 2× or
// 4×, or a width × height of one's own (the scene fitted and centred in it). Export calls
// onExport({width?, height?}): the `export` message's size fields (docs/studio-protocol.md).

export const DEFAULT_SIDE = 800;
export const MAX_SIDE = 8192;

// The pixel size of `scale` × the default for a window `box` ({minX, minY, maxX, maxY} or null):
// {width, height}, the longer side DEFAULT_SIDE × scale, the other in proportion.
export function scaledSize(box, scale) {
  const side = Math.min(MAX_SIDE, Math.round(DEFAULT_SIDE * scale));
  const w = box ? box.maxX - box.minX : 1, h = box ? box.maxY - box.minY : 1;
  if (!(w > 0 && h > 0)) return { width: side, height: side };
  return w >= h ? { width: side, height: Math.max(1, Math.round(side * h / w)) }
                : { width: Math.max(1, Math.round(side * w / h)), height: side };
}

export class ExportDialog {
  constructor(dialog, windowOf, onExport) {
    this.dialog = dialog;
    this.windowOf = windowOf;   // () → the scene's window or null
    this.form = dialog.querySelector('form');
    dialog.addEventListener('close', () => {
      if (dialog.returnValue === 'ok') onExport(this.request());
    });
    for (const input of this.form.querySelectorAll('input[type=number]'))
      input.addEventListener('focus', () => { this.form.elements['export-size'].value = 'custom'; });
  }

  open() {
    const box = this.windowOf();
    for (const label of this.dialog.querySelectorAll('[data-scale]')) {
      const { width, height } = scaledSize(box, Number(label.dataset.scale));
      label.querySelector('.export-pixels').textContent = `${width} × ${height} px`;
    }
    this.dialog.showModal();
  }

  // The size fields of the `export` message for the choice in the form.
  request() {
    const f = this.form.elements;
    if (f['export-size'].value !== 'custom') {
      const scale = Number(f['export-size'].value);
      const box = this.windowOf();
      const { width, height } = scaledSize(box, scale);
      // One side given: the server derives the other from the window, exactly as deco run does.
      const w = box ? box.maxX - box.minX : 1, h = box ? box.maxY - box.minY : 1;
      return w >= h ? { width } : { height };
    }
    const side = (name) => Math.min(MAX_SIDE, Math.max(1, Math.round(Number(f[name].value) || DEFAULT_SIDE)));
    return { width: side('export-width'), height: side('export-height') };
  }
}
