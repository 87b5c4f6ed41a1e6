// The view's mapping between scene units and CSS pixels of the canvas: screen = scene·scale +
// translation, with y flipped unless the scene is y-down. Pure (no DOM). zoomAbout keeps the scene
// point under the pointer fixed; fit frames a box with a margin. canvasMatrix gives the
// setTransform arguments for a backing store of devicePixelRatio × the CSS size.

export class ViewTransform {
  constructor() {
    this.scale = 1;     // CSS px per scene unit
    this.tx = 0;        // CSS px
    this.ty = 0;
    this.yDown = false;
  }

  get ySign() { return this.yDown ? 1 : -1; }

  sceneToScreen(x, y) { return { x: x * this.scale + this.tx, y: this.ySign * y * this.scale + this.ty }; }
  screenToScene(x, y) { return { x: (x - this.tx) / this.scale, y: this.ySign * (y - this.ty) / this.scale }; }

  panBy(dx, dy) { this.tx += dx; this.ty += dy; }

  // Multiplies the scale by `factor` (clamped to [1e-6, 1e9] px per unit) about the screen point.
  zoomAbout(screenX, screenY, factor) {
    const anchor = this.screenToScene(screenX, screenY);
    this.scale = Math.min(1e9, Math.max(1e-6, this.scale * factor));
    this.tx = screenX - anchor.x * this.scale;
    this.ty = screenY - this.ySign * anchor.y * this.scale;
  }

  // Frames `box` ({minX, minY, maxX, maxY}, scene units) centred in width × height CSS px.
  fit(box, width, height, margin = 16) {
    const w = Math.max(box.maxX - box.minX, 1e-9), h = Math.max(box.maxY - box.minY, 1e-9);
    this.scale = Math.max(1e-6, Math.min((width - 2 * margin) / w, (height - 2 * margin) / h));
    const cx = (box.minX + box.maxX) / 2, cy = (box.minY + box.maxY) / 2;
    this.tx = width / 2 - cx * this.scale;
    this.ty = height / 2 - this.ySign * cy * this.scale;
  }

  canvasMatrix(devicePixelRatio) {
    const d = devicePixelRatio;
    return [d * this.scale, 0, 0, d * this.ySign * this.scale, d * this.tx, d * this.ty];
  }
}
