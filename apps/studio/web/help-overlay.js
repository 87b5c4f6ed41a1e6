// The help overlay (?): every keyboard shortcut and view gesture, from shortcuts.js, in a modal
// <dialog> (Escape or the close button closes it).

import { SHORTCUTS, GESTURES, describeKeys } from './shortcuts.js';

export class HelpOverlay {
  constructor(dialog, mac) {
    this.dialog = dialog;
    const table = dialog.querySelector('tbody');
    for (const s of [...SHORTCUTS, ...GESTURES]) {
      const tr = document.createElement('tr');
      const keys = document.createElement('td');
      if (GESTURES.includes(s)) {
        keys.className = 'gesture';
        keys.textContent = s.keys;
      } else {
        for (const [i, part] of describeKeys(s.keys, mac).split('+').entries()) {
          if (i) keys.append('+');
          const kbd = document.createElement('kbd');
          kbd.textContent = part;
          keys.append(kbd);
        }
      }
      const what = document.createElement('td');
      what.textContent = s.description;
      tr.append(keys, what);
      table.append(tr);
    }
  }

  get open() { return this.dialog.open; }
  toggle() { if (this.dialog.open) this.dialog.close(); else this.dialog.showModal(); }
}
