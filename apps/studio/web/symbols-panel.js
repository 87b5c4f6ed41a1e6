// The exposed geometry of the open scriptal (Engine.exposeGeometry; `opened.exposed`
// [{index, name, kind}]): per symbol an enable checkbox (enableSymbol), a colour, "Replace…" (an
// SVG file of the user's: symbol {index, svg, color}) and "Default" (symbol {index, svg: null});
// replaced(index, svg or null) hears of each.

import { hexToRgb } from './menu-model.js';

export class SymbolsPanel {
  constructor(container, send, readSvgFile, replaced = () => {}) {
    this.container = container;
    this.send = send;
    this.replaced = replaced;
    this.readSvgFile = readSvgFile;   // (File) → Promise<string>
    this.exposed = [];
  }

  colorOf(index) {
    const input = this.container.querySelector(`input[type=color][data-index="${index}"]`);
    return input ? hexToRgb(input.value) : [0, 0, 0];
  }

  replace(index, svgText) {
    this.send('symbol', { index, svg: svgText, color: this.colorOf(index) });
    this.replaced(index, svgText);
  }

  show(exposed) {
    this.exposed = exposed ?? [];
    this.container.replaceChildren();
    this.container.closest('section').hidden = this.exposed.length === 0;
    for (const e of this.exposed) {
      const row = document.createElement('div');
      row.className = 'symbol-row';
      const enable = document.createElement('input');
      enable.type = 'checkbox';
      enable.checked = true;
      enable.id = `symbol-enable-${e.index}`;
      enable.addEventListener('change', () => this.send('enableSymbol', { index: e.index, enabled: enable.checked }));
      const label = document.createElement('label');
      label.htmlFor = enable.id;
      label.textContent = e.name || `Symbol ${e.index}`;
      label.title = e.kind ? `${e.name} (${e.kind})` : e.name;
      const color = document.createElement('input');
      color.type = 'color';
      color.value = '#2e7d32';
      color.dataset.index = String(e.index);
      color.setAttribute('aria-label', `Colour of ${label.textContent}`);
      const file = document.createElement('input');
      file.type = 'file';
      file.accept = '.svg,image/svg+xml';
      file.hidden = true;
      file.addEventListener('change', async () => {
        if (file.files[0]) this.replace(e.index, await this.readSvgFile(file.files[0]));
        file.value = '';
      });
      const replace = document.createElement('button');
      replace.type = 'button';
      replace.textContent = 'Replace…';
      replace.setAttribute('aria-label', `Replace ${label.textContent} with an SVG file`);
      replace.addEventListener('click', () => file.click());
      const reset = document.createElement('button');
      reset.type = 'button';
      reset.textContent = 'Default';
      reset.setAttribute('aria-label', `${label.textContent}: back to the default`);
      reset.addEventListener('click', () => {
        this.send('symbol', { index: e.index, svg: null, color: hexToRgb(color.value) });
        this.replaced(e.index, null);
      });
      row.append(enable, label, color, replace, reset, file);
      this.container.append(row);
    }
  }
}
