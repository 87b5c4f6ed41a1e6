// A log panel entry from a `log` message ({level, text, file, line, col}): its level (the
// server's "message" is shown as info) and its source location. Pure (no DOM). When the message
// carries no file fields, a "file:line:col" in the text is the location.

const LEVELS = new Set(['debug', 'info', 'warning', 'error']);
const LOCATION = /([^\s:()]+\.(?:js|jsx|svg|json)):(\d+)(?::(\d+))?/;

export function logEntry(message) {
  let level = String(message.level ?? 'info').toLowerCase();
  if (level === 'warn') level = 'warning';
  if (level === 'message') level = 'info';
  if (!LEVELS.has(level)) level = 'info';
  const text = String(message.text ?? message.message ?? '');
  let location = null;
  if (message.file && Number.isFinite(message.line) && message.line > 0) {
    location = { file: String(message.file), line: message.line, col: Number.isFinite(message.col) && message.col > 0 ? message.col : 0 };
  } else {
    const m = LOCATION.exec(text);
    if (m) location = { file: m[1], line: Number(m[2]), col: m[3] ? Number(m[3]) : 0 };
  }
  return { level, text, location };
}

export function formatLocation(location) {
  return location.col > 0 ? `${location.file}:${location.line}:${location.col}` : `${location.file}:${location.line}`;
}
