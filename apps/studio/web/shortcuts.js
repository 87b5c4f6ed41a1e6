// The page's keyboard shortcuts: one table (what the help overlay lists) and the matcher the app
// calls on keydown. Pure (no DOM). "Mod" is Ctrl, or ⌘ on a Mac. Space is special: a tap toggles
// play/pause, holding it while dragging pans (view.js), so it is matched on keyup by the app.

export const SHORTCUTS = [
  { action: 'undo', keys: 'Mod+Z', description: 'Undo the last stroke, click or menu change' },
  { action: 'redo', keys: 'Mod+Shift+Z', description: 'Redo' },
  { action: 'redo', keys: 'Mod+Y', description: 'Redo (alternative)' },
  { action: 'playPause', keys: 'Space', description: 'Play / pause the simulation (tap)' },
  { action: 'step', keys: '.', description: 'One simulation step' },
  { action: 'reset', keys: 'Shift+R', description: 'Reset: reload the scriptal and clear the model' },
  { action: 'fit', keys: 'F', description: 'Fit the scene in the view' },
  { action: 'exportSvg', keys: 'Mod+E', description: 'Export SVG' },
  { action: 'saveEvents', keys: 'Mod+S', description: 'Save the recorded events file' },
  { action: 'open', keys: 'Mod+O', description: 'Open a scriptal or SVG file from disk' },
  { action: 'help', keys: '?', description: 'Show / hide this help' },
  { action: 'close', keys: 'Escape', description: 'Close the help or a dialog' },
];

// View gestures the help overlay lists too (handled by view.js, not by the matcher).
export const GESTURES = [
  { keys: 'Drag', description: 'Brush: the pointer (pressure and tilt of a pen) goes to the scriptal' },
  { keys: 'Space+Drag / Middle-drag', description: 'Pan the view' },
  { keys: 'Wheel / pinch', description: 'Zoom about the pointer' },
  { keys: '3D: Right-drag / Alt+Drag', description: 'Orbit the camera about the scene (Drag still brushes, on the plane through the scene\'s centre facing you)' },
  { keys: '3D: Middle-drag / Shift+Right-drag', description: 'Pan the 3D view; the wheel moves the camera nearer or farther, F goes back to the default view' },
  { keys: 'Drag a handle', description: 'Handles (drawn in blue) move with the pointer' },
  { keys: 'Drop a file', description: '.js opens a scriptal; .svg loads shapes to click into or replaces a symbol' },
];

// The action a keydown asks for, or null. `event`: {key, ctrlKey, metaKey, shiftKey, altKey};
// `mac` makes ⌘ the Mod key. Space is never matched here (see above).
export function matchShortcut(event, mac = false) {
  const mod = mac ? event.metaKey : event.ctrlKey;
  const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
  if (event.altKey) return null;
  if (mod) {
    if (key === 'z') return event.shiftKey ? 'redo' : 'undo';
    if (key === 'y' && !event.shiftKey) return 'redo';
    if (key === 'e' && !event.shiftKey) return 'exportSvg';
    if (key === 's' && !event.shiftKey) return 'saveEvents';
    if (key === 'o' && !event.shiftKey) return 'open';
    return null;
  }
  if (event.ctrlKey || event.metaKey) return null;
  if (event.key === '?') return 'help';
  if (event.key === 'Escape') return 'close';
  if (event.key === '.') return 'step';
  if (key === 'r' && event.shiftKey) return 'reset';
  if (key === 'f' && !event.shiftKey) return 'fit';
  return null;
}

export function describeKeys(keys, mac = false) {
  return keys.replaceAll('Mod', mac ? '⌘' : 'Ctrl');
}
