// The studio's WebSocket client (docs/studio-protocol.md): JSON text messages both ways, binary
// DSF1 scene updates from the server. Events (EventTarget): 'status' {detail: 'connecting' |
// 'open' | 'closed'}, 'message' {detail: the parsed JSON message}, 'scene' {detail: the decoded
// frame}, 'protocol-error' {detail: Error} for a message the page cannot read. The connection is
// re-made after a loss with a growing delay (0.5 s doubling to 8 s); a new connection is a new
// server session, so listeners of 'status' 'open' re-open what was open.

import { decodeFrame } from './dsf1.js';

export class StudioClient extends EventTarget {
  constructor(url) {
    super();
    this.url = url;
    this.socket = null;
    this.delay = 500;
    this.closedByUs = false;
    this.timer = null;
  }

  connect() {
    this.closedByUs = false;
    this.emit('status', 'connecting');
    const socket = new WebSocket(this.url);
    socket.binaryType = 'arraybuffer';
    this.socket = socket;
    socket.addEventListener('open', () => { this.delay = 500; this.emit('status', 'open'); });
    socket.addEventListener('message', (e) => this.receive(e.data));
    socket.addEventListener('close', () => {
      if (this.socket !== socket) return;
      this.socket = null;
      this.emit('status', 'closed');
      if (this.closedByUs) return;
      this.timer = setTimeout(() => this.connect(), this.delay);
      this.delay = Math.min(8000, this.delay * 2);
    });
  }

  close() {
    this.closedByUs = true;
    clearTimeout(this.timer);
    this.socket?.close();
  }

  get connected() { return this.socket?.readyState === WebSocket.OPEN; }

  // Sends {type, ...fields}; false when not connected (the message is dropped: input made while
  // disconnected belongs to a session that no longer exists).
  send(type, fields = {}) {
    if (!this.connected) return false;
    this.socket.send(JSON.stringify({ type, ...fields }));
    return true;
  }

  receive(data) {
    try {
      if (typeof data === 'string') {
        const message = JSON.parse(data);
        if (!message || typeof message.type !== 'string') throw new Error('a text message without a "type"');
        this.emit('message', message);
      } else {
        this.emit('scene', decodeFrame(data));
      }
    } catch (error) {
      this.emit('protocol-error', error);
    }
  }

  emit(name, detail) { this.dispatchEvent(new CustomEvent(name, { detail })); }
}
