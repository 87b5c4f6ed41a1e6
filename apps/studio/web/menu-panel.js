// The menu panel: the panels of a `menus` message (Flash-style makeMenu panels and Photoshop-style
// decoMenu panels alike, each {title, owner, items}) as labelled form controls (menu-model.js
// decides which). A change calls onChange(owner, name, value, continues) — sliders while
// dragging, at most once per animation frame (a live preview), and once more on release; every
// value after a gesture's first has `continues` true, so that the whole drag is one undo step on
// the server (`menu` message, docs/studio-protocol.md). A new `menus` message with the same
// structure only refreshes the values (a slider being dragged keeps its drag); a different
// structure rebuilds the panel.

import { controlFor, valueFromInput, formatNumber, rgbToHex } from './menu-model.js';

let uid = 0;

export class MenuPanel {
  constructor(container, onChange, onError) {
    this.container = container;
    this.onChange = onChange;
    this.onError = onError;
    this.structure = '';
    this.bindings = new Map();   // "owner\u0000name" → {control, update(value)}
  }

  show(panels) {
    const built = panels.map((p) => ({ title: p.title, owner: p.owner, controls: p.items.flatMap((item) => {
      try { return [controlFor(item)]; } catch (e) { this.onError(e); return []; }
    }) }));
    const structure = JSON.stringify(built.map((p) => [p.title, p.owner, p.controls.map((c) => [c.kind, c.name, c.label, c.choices, c.min, c.max])]));
    if (structure === this.structure) {
      for (const p of built) for (const c of p.controls) this.bindings.get(`${p.owner}\u0000${c.name}`)?.update(c.value);
      return;
    }
    this.structure = structure;
    this.bindings.clear();
    this.container.replaceChildren();
    if (built.length === 0) {
      const empty = document.createElement('p');
      empty.className = 'empty';
      empty.textContent = 'This scriptal has no menu.';
      this.container.append(empty);
    }
    for (const p of built) {
      const section = document.createElement('section');
      section.className = 'menu';
      section.setAttribute('aria-label', `${p.title || p.owner} settings`);
      const h = document.createElement('h3');
      h.textContent = p.title || p.owner;
      section.append(h);
      for (const c of p.controls) section.append(this.row(p.owner, c));
      this.container.append(section);
    }
  }

  row(owner, control) {
    if (control.kind === 'divider') {
      const hr = document.createElement('hr');
      if (control.label.trim()) hr.title = control.label;
      return hr;
    }
    const row = document.createElement('div');
    row.className = `menu-row kind-${control.kind}`;
    row.dataset.owner = owner;
    row.dataset.name = control.name;
    const id = `menu-${++uid}`;
    const label = document.createElement('label');
    label.htmlFor = id;
    label.textContent = control.label;
    const commit = (raw, continues = false) => {
      try { this.onChange(owner, control.name, valueFromInput(control, raw), continues); } catch (e) { this.onError(e); }
    };
    let input, update;
    switch (control.kind) {
      case 'slider': case 'number': {
        input = document.createElement('input');
        input.type = control.kind === 'slider' ? 'range' : 'number';
        input.step = String(control.step);
        if (control.min !== undefined) { input.min = String(control.min); input.max = String(control.max); }
        const number = control.kind === 'slider' ? document.createElement('input') : null;
        if (number) {
          number.type = 'number';
          number.className = 'menu-number';
          number.step = input.step; number.min = input.min; number.max = input.max;
          number.setAttribute('aria-label', `${control.label} value`);
          number.addEventListener('change', () => { input.value = number.value; commit(number.value); });
        }
        // While dragging: one commit per animation frame; the release (change) commits at once
        // and cancels a commit still waiting for its frame. `dragging`: a value of this gesture
        // went out already, so the next ones continue it.
        let frame = 0, dragging = false;
        input.addEventListener('input', () => {
          if (number) number.value = formatNumber(control, input.value);
          if (frame) return;
          frame = requestAnimationFrame(() => { frame = 0; commit(input.value, dragging); dragging = true; });
        });
        input.addEventListener('change', () => {
          if (frame) { cancelAnimationFrame(frame); frame = 0; }
          commit(input.value, dragging);
          dragging = false;
        });
        update = (v) => {
          if (document.activeElement === input && input.matches(':active')) return;
          input.value = String(v);
          if (number && document.activeElement !== number) number.value = formatNumber(control, v);
        };
        row.append(label, input);
        if (number) row.append(number);
        break;
      }
      case 'checkbox': {
        input = document.createElement('input');
        input.type = 'checkbox';
        input.addEventListener('change', () => commit(input.checked));
        update = (v) => { input.checked = v; };
        row.append(input, label);
        break;
      }
      case 'dropdown': {
        input = document.createElement('select');
        control.choices.forEach((text, i) => input.append(new Option(text, String(i + 1))));
        input.addEventListener('change', () => commit(input.value));
        update = (v) => { input.value = String(v); };
        row.append(label, input);
        break;
      }
      case 'color': {
        input = document.createElement('input');
        input.type = 'color';
        input.addEventListener('input', () => commit(input.value));
        update = (v) => { input.value = rgbToHex(v); };
        row.append(label, input);
        break;
      }
      default: {   // text
        input = document.createElement('input');
        input.type = 'text';
        input.addEventListener('change', () => commit(input.value));
        update = (v) => { if (document.activeElement !== input) input.value = v; };
        row.append(label, input);
      }
    }
    input.id = id;
    input.name = control.name;
    if (control.unit) {
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.textContent = control.unit;
      row.append(unit);
      input.setAttribute('aria-description', `in ${control.unit}`);
    }
    update(control.value);
    this.bindings.set(`${owner}\u0000${control.name}`, { control, update });
    return row;
  }
}
