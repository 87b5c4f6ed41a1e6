// A log panel entry from a `log` message ({level, text, file, line, col, stack}): its level (the
// server's "message" is shown as info), its source location and the scriptal's stack frames,
// taken from the message's fields (docs/studio-protocol.md); a text that merely looks like a
// position is not one. Pure (no DOM).

const LEVELS = new Set(['debug', 'info', 'warning', 'error']);

// {file, line, col} of a message or a frame with a file and a line ≥ 1, else null.
function locationOf(fields) {
  if (!fields || typeof fields.file !== 'string' || !fields.file || !Number.isInteger(fields.line) || fields.line < 1) return null;
  return { file: fields.file, line: fields.line, col: Number.isInteger(fields.col) && fields.col > 0 ? fields.col : 0 };
}

export function logEntry(message) {
  let level = String(message.level ?? 'info').toLowerCase();
  if (level === 'warn') level = 'warning';
  if (level === 'message') level = 'info';
  if (!LEVELS.has(level)) level = 'info';
  const text = String(message.text ?? message.message ?? '');
  const location = locationOf(message);
  const stack = [];
  for (const frame of Array.isArray(message.stack) && location ? message.stack : []) {
    const at = locationOf(frame);
    if (at) stack.push({ ...at, function: typeof frame.function === 'string' ? frame.function : '' });
  }
  return { level, text, location, stack };
}

export function formatLocation(location) {
  return location.col > 0 ? `${location.file}:${location.line}:${location.col}` : `${location.file}:${location.line}`;
}

// A stack frame's button label: "f (file:line:col)", or the location alone for top-level code.
export function formatFrame(frame) {
  return frame.function ? `${frame.function} (${formatLocation(frame)})` : formatLocation(frame);
}
