// PointerEvent → the protocol's `pointer` message, in scene units. Pure (no DOM): takes the
// event's fields, the canvas-relative CSS position and the view transform. A mouse has no
// pressure (browsers report 0.5 while a button is down): it is sent as 1, a pen's or a touch's as
// reported. Tilt is in degrees (PointerEvent tiltX/tiltY, −90…90); t is ms since the stroke began.

export function pointerMessage(phase, event, canvasX, canvasY, transform, strokeStart) {
  const p = transform.screenToScene(canvasX, canvasY);  // (+ 0 below: no -0 on the wire)
  const down = phase !== 'up';
  const pressure = event.pointerType === 'mouse' || event.pointerType === undefined
    ? (down ? 1 : 0)
    : Number.isFinite(event.pressure) ? event.pressure : 1;
  return {
    // (+ 0: a -0 from the y flip becomes 0)
    type: 'pointer', phase, x: p.x + 0, y: p.y + 0, pressure,
    tiltX: event.tiltX || 0, tiltY: event.tiltY || 0, buttons: event.buttons | 0,
    shift: !!event.shiftKey, ctrl: !!event.ctrlKey, alt: !!event.altKey, meta: !!event.metaKey,
    t: Math.max(0, Math.round((event.timeStamp ?? 0) - strokeStart)),
  };
}
