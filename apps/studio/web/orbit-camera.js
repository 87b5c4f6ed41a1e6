// The 3D view's camera: an eye on a sphere about a target, by azimuth (degrees about y from +z
// towards +x), elevation (degrees above the xz plane) and distance, y up — the CLI's camera
// (src/render/camera.h). fit(box) is the CLI's default view: 35, 30 (a three-quarter view from the
// front right, above), the eye just far enough for the sphere about the box with a 30° field of
// view, zoomed so that the box's corners fill the view. orbit, pan and dolly move it;
// brushPoint maps a pointer onto the plane through the box's centre facing the camera.

import * as THREE from './vendor/three/three.module.js';

export const DEFAULT_AZIMUTH = 35, DEFAULT_ELEVATION = 30, FIELD_OF_VIEW = 30;
const rad = (d) => d * Math.PI / 180;

export class OrbitCamera {
  constructor() {
    this.camera = new THREE.PerspectiveCamera(FIELD_OF_VIEW, 1, 0.1, 100);
    this.target = new THREE.Vector3();
    this.azimuth = DEFAULT_AZIMUTH;
    this.elevation = DEFAULT_ELEVATION;
    this.distance = 1;
    this.radius = 1;
    this.box = new THREE.Box3(new THREE.Vector3(-0.5, -0.5, -0.5), new THREE.Vector3(0.5, 0.5, 0.5));
  }

  setAspect(aspect) { this.camera.aspect = aspect; this.update(); }

  // The CLI's default view of `box` (a THREE.Box3; an empty one is the unit cube about the origin).
  fit(box) {
    if (box && !box.isEmpty() && [box.min, box.max].every((v) => Number.isFinite(v.x + v.y + v.z))) this.box = box.clone();
    this.box.getCenter(this.target);
    this.radius = this.box.getSize(new THREE.Vector3()).length() / 2 || 0.5;
    this.azimuth = DEFAULT_AZIMUTH;
    this.elevation = DEFAULT_ELEVATION;
    this.distance = this.radius / Math.sin(rad(FIELD_OF_VIEW / 2));
    this.camera.zoom = 1;
    this.update();
    // Zoom so the corners' projection fills the view (the CLI fits its window to them).
    let extent = 0;
    const p = new THREE.Vector3();
    for (let i = 0; i < 8; i++) {
      p.set(i & 1 ? this.box.max.x : this.box.min.x, i & 2 ? this.box.max.y : this.box.min.y, i & 4 ? this.box.max.z : this.box.min.z);
      p.project(this.camera);
      extent = Math.max(extent, Math.abs(p.x), Math.abs(p.y));
    }
    if (extent > 0 && Number.isFinite(extent)) this.camera.zoom = 0.95 / extent;
    this.update();
  }

  update() {
    const az = rad(this.azimuth), el = rad(this.elevation);
    const toEye = new THREE.Vector3(Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az));
    const c = this.camera;
    c.position.copy(this.target).addScaledVector(toEye, this.distance);
    // y up; at ±90° elevation the picture's right stays the azimuth's right (as the CLI's).
    const right = new THREE.Vector3(Math.cos(az), 0, -Math.sin(az));
    c.up.copy(new THREE.Vector3().crossVectors(right, toEye.clone().negate()));
    c.lookAt(this.target);
    c.near = Math.max((this.distance - this.radius) * 0.5, this.distance * 1e-3);
    c.far = (this.distance + this.radius) * 2;
    c.updateProjectionMatrix();
    c.updateMatrixWorld();
  }

  // A drag of (dx, dy) CSS pixels turns the eye about the target.
  orbit(dx, dy) {
    this.azimuth = (this.azimuth - dx * 0.4) % 360;
    this.elevation = Math.max(-90, Math.min(90, this.elevation + dy * 0.4));
    this.update();
  }

  // Moves the target (and the eye) by (dx, dy) CSS pixels of a view `height` pixels high.
  pan(dx, dy, height) {
    const perPixel = 2 * this.distance * Math.tan(rad(FIELD_OF_VIEW / 2)) / this.camera.zoom / height;
    const right = new THREE.Vector3(), up = new THREE.Vector3(), back = new THREE.Vector3();
    this.camera.matrixWorld.extractBasis(right, up, back);
    this.target.addScaledVector(right, -dx * perPixel).addScaledVector(up, dy * perPixel);
    this.update();
  }

  // Wheel: a factor > 1 moves the eye away.
  dolly(factor) {
    this.distance = Math.max(this.radius * 1e-3, this.distance * factor);
    this.update();
  }

  // The point of the plane through the scene box's centre facing the camera under the view's
  // normalized coordinates (ndcX, ndcY in -1…1, y up), or null when the ray misses it.
  brushPoint(ndcX, ndcY) {
    const ray = new THREE.Raycaster();
    ray.setFromCamera(new THREE.Vector2(ndcX, ndcY), this.camera);
    const normal = new THREE.Vector3();
    this.camera.getWorldDirection(normal);
    const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, this.box.getCenter(new THREE.Vector3()));
    return ray.ray.intersectPlane(plane, new THREE.Vector3());
  }
}
