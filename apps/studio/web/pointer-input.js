// PointerEvent → the protocol's `pointer` message, in scene units. Pure (no DOM): takes the
// event's fields, the canvas-relative CSS position and the view transform. A pen is sent as
// pointerType "pen" with its pressure (0…1); anything else (a mouse, a finger) as "mouse",
// without one — the Brush reports a mouse's pressure as 0 and a pen's × 100, the shipped tools'
// scale (docs/studio-protocol.md "pointer"). Tilt is in degrees (PointerEvent tiltX/tiltY,
// −90…90); t is ms since the stroke began. In the 3D view the transform's point has a z (the
// brushing plane, view3d.js), sent as the optional field z; null (off the plane) sends nothing.

export function pointerMessage(phase, event, canvasX, canvasY, transform, strokeStart) {
  const p = transform.screenToScene(canvasX, canvasY);  // (+ 0 below: no -0 on the wire)
  if (!p) return null;
  const pen = event.pointerType === 'pen';
  return {
    // (+ 0: a -0 from the y flip becomes 0)
    type: 'pointer', phase, x: p.x + 0, y: p.y + 0, ...(p.z !== undefined ? { z: p.z + 0 } : {}), pointerType: pen ? 'pen' : 'mouse',
    ...(pen ? { pressure: Number.isFinite(event.pressure) ? event.pressure : 1 } : {}),
    tiltX: event.tiltX || 0, tiltY: event.tiltY || 0, buttons: event.buttons | 0,
    shift: !!event.shiftKey, ctrl: !!event.ctrlKey, alt: !!event.altKey, meta: !!event.metaKey,
    t: Math.max(0, Math.round((event.timeStamp ?? 0) - strokeStart)),
  };
}
