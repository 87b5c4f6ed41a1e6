// The studio's per-run secret (docs/studio-protocol.md, "Access"): `deco studio` prints the page's
// URL with ?token=…, and the WebSocket, /files and /api/library answer only requests that carry
// it. The page keeps it in its own URL (a reload keeps working) and adds it to each such request.

export const token = new URLSearchParams(globalThis.location?.search ?? '').get('token') ?? '';

// path with ?token=… (or &token=… after a query of its own).
export function withToken(path) {
  return `${path}${path.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}`;
}
