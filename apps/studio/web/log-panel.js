// The log panel: messages, warnings and errors from the session (and the page's own), newest at
// the bottom, at most 500 kept. An entry's source location (file:line:col) is a button, and so is
// each frame of a script error's stack when it has more than one: it shows that line of the
// scriptal (onLocate). Errors also make the panel announce themselves (aria-live).

import { logEntry, formatLocation, formatFrame } from './log-entry.js';

const MAX_ENTRIES = 500;

export class LogPanel {
  constructor(list, onLocate) {
    this.list = list;
    this.onLocate = onLocate;
  }

  add(message) {
    const entry = logEntry(message);
    const li = document.createElement('li');
    li.className = `log-${entry.level}`;
    const level = document.createElement('span');
    level.className = 'log-level';
    level.textContent = entry.level;
    li.append(level);
    if (entry.location) {
      const where = document.createElement('button');
      where.type = 'button';
      where.className = 'log-location';
      where.textContent = formatLocation(entry.location);
      where.title = 'Show this line of the scriptal';
      where.addEventListener('click', () => this.onLocate(entry.location));
      li.append(where);
    }
    const text = document.createElement('span');
    text.className = 'log-text';
    text.textContent = entry.text;
    li.append(text);
    if (entry.stack.length > 1) {  // one frame is the location itself
      const stack = document.createElement('span');
      stack.className = 'log-stack';
      for (const frame of entry.stack) {
        const at = document.createElement('button');
        at.type = 'button';
        at.className = 'log-frame';
        at.textContent = formatFrame(frame);
        at.title = 'Show this frame of the stack';
        at.addEventListener('click', () => this.onLocate(frame));
        stack.append(at);
      }
      li.append(stack);
    }
    this.list.append(li);
    while (this.list.childElementCount > MAX_ENTRIES) this.list.firstElementChild.remove();
    li.scrollIntoView({ block: 'nearest' });
    return entry;
  }

  clear() { this.list.replaceChildren(); }
}
