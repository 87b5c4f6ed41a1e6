// Files from the user's disk, dropped on the page or chosen with Open (Ctrl+O): a .js file opens
// as a scriptal (open {source, name}); an .svg file asks (a <dialog>) whether its shapes are for
// clicking into (shapes {svg}) or replace one of the exposed symbols (symbols-panel.js); a .png
// file is a pattern for the pattern-fill mode (handlers.png(file)). Files over 1 MiB are refused
// here (the server's message limit).

const LIMIT = 1 << 20;

export function readText(file) {
  if (file.size > LIMIT) return Promise.reject(new Error(`${file.name}: ${file.size} bytes, more than the 1 MiB a message may carry`));
  return file.text();
}

export class FileDrop {
  // handlers: {scriptal(name, text), shapes(name, text), symbol(index, name, text), exposed() → [{index, name}], error(Error)}
  constructor(target, dialog, handlers) {
    this.dialog = dialog;
    this.handlers = handlers;
    this.picker = document.createElement('input');
    this.picker.type = 'file';
    this.picker.accept = '.js,.jsx,.svg,.png,text/javascript,image/svg+xml,image/png';
    this.picker.hidden = true;
    document.body.append(this.picker);
    this.picker.addEventListener('change', () => { if (this.picker.files[0]) this.take(this.picker.files[0]); this.picker.value = ''; });
    let depth = 0;
    target.addEventListener('dragenter', (e) => { if (hasFiles(e)) { depth++; document.body.classList.add('dropping'); e.preventDefault(); } });
    target.addEventListener('dragover', (e) => { if (hasFiles(e)) { e.preventDefault(); e.dataTransfer.dropEffect = 'copy'; } });
    target.addEventListener('dragleave', () => { if (--depth <= 0) { depth = 0; document.body.classList.remove('dropping'); } });
    target.addEventListener('drop', (e) => {
      depth = 0;
      document.body.classList.remove('dropping');
      if (!hasFiles(e)) return;
      e.preventDefault();
      const file = e.dataTransfer.files[0];
      if (file) this.take(file);
    });
  }

  choose() { this.picker.click(); }

  async take(file) {
    try {
      const lower = file.name.toLowerCase();
      if (lower.endsWith('.png')) { await this.handlers.png(file); return; }
      const text = await readText(file);
      if (lower.endsWith('.js') || lower.endsWith('.jsx')) this.handlers.scriptal(file.name, text);
      else if (lower.endsWith('.svg')) await this.svg(file.name, text);
      else throw new Error(`${file.name}: not a scriptal (.js), an SVG file (.svg) or a PNG pattern (.png)`);
    } catch (error) {
      this.handlers.error(error);
    }
  }

  // Asks what the SVG is for; shapes straight away when there is no symbol to replace.
  svg(name, text) {
    const exposed = this.handlers.exposed();
    if (exposed.length === 0) { this.handlers.shapes(name, text); return; }
    const d = this.dialog;
    d.querySelector('.svg-name').textContent = name;
    const select = d.querySelector('select');
    select.replaceChildren(new Option('Shapes to click into', 'shapes'),
                           ...exposed.map((e) => new Option(`Replace symbol “${e.name || e.index}”`, String(e.index))));
    return new Promise((resolve) => {
      d.addEventListener('close', () => {
        if (d.returnValue === 'ok') {
          if (select.value === 'shapes') this.handlers.shapes(name, text);
          else this.handlers.symbol(Number(select.value), name, text);
        }
        resolve();
      }, { once: true });
      d.returnValue = '';
      d.showModal();
    });
  }
}

function hasFiles(e) { return [...(e.dataTransfer?.types ?? [])].includes('Files'); }
