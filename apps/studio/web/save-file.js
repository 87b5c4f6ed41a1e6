// Saves bytes to the user's disk as a download: from a `file` message ({name, mime, base64}) or a
// text (the events file).

export function saveBlob(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export function saveFileMessage({ name, mime, base64 }) {
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  saveBlob(name, new Blob([bytes], { type: mime || 'application/octet-stream' }));
}

export function saveText(name, text, mime = 'application/json') {
  saveBlob(name, new Blob([text], { type: `${mime};charset=utf-8` }));
}
