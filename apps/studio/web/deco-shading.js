// The 3D view's shading: OpenGL's fixed-function lighting equation as the CLI's shaded PNG has it
// (src/render/shading.h; its GLSL, generated into lighting-glsl.js, is the shaded PNG's), as a three.js
// ShaderMaterial per front/back material pair, and the lights: the scriptal's (setLight, the Light
// ops) or, when it sets none, the CLI's default key and fill lights placed relative to the eye.

import * as THREE from './vendor/three/three.module.js';
import { LIGHTING_GLSL } from './lighting-glsl.js';

export const MAX_LIGHTS = 8;  // kMaxLights, the arrays of LIGHTING_GLSL
const SCENE_AMBIENT = [0.2, 0.2, 0.2];  // kSceneAmbient

const VERTEX = `
varying vec3 scenePosition;
varying vec3 sceneNormal;
void main() {
  scenePosition = position;  // the ops are in scene coordinates: no model matrix
  sceneNormal = normal;
  gl_Position = projectionMatrix * viewMatrix * vec4(position, 1.0);
}`;

// The shaded PNG's equation (LIGHTING_GLSL: its lights' uniforms and lit()), per pixel.
const FRAGMENT = `
uniform vec3 ambient[2], diffuse[2], specular[2], emission[2];
uniform float shininess[2];
varying vec3 scenePosition;
varying vec3 sceneNormal;
${LIGHTING_GLSL}
void main() {
  int face = gl_FrontFacing ? 0 : 1;
  vec3 n = normalize(sceneNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 toEye = normalize(cameraPosition - scenePosition);
  gl_FragColor = vec4(lit(scenePosition, n, toEye, ambient[face], diffuse[face], specular[face], emission[face], shininess[face]), 1.0);
}`;

// The lights' uniforms, shared by every material of a view.
export function lightUniforms() {
  const vec3s = () => Array.from({ length: MAX_LIGHTS }, () => new THREE.Vector3());
  return {
    lightCount: { value: 0 },
    lightPosition: { value: Array.from({ length: MAX_LIGHTS }, () => new THREE.Vector4()) },
    lightAmbient: { value: vec3s() }, lightDiffuse: { value: vec3s() },
    lightSpecular: { value: vec3s() }, lightAttenuation: { value: vec3s() },
    sceneAmbient: { value: new THREE.Vector3(...SCENE_AMBIENT) },
  };
}

// A Material op's 34 operands (front, then back: ambient, diffuse, specular, emission as r g b a,
// shininess) → a ShaderMaterial drawing both faces, lit by `lights` (lightUniforms()).
export function surfaceMaterial(operands, lights) {
  const face = (k) => ({
    ambient: new THREE.Vector3(operands[k], operands[k + 1], operands[k + 2]),
    diffuse: new THREE.Vector3(operands[k + 4], operands[k + 5], operands[k + 6]),
    specular: new THREE.Vector3(operands[k + 8], operands[k + 9], operands[k + 10]),
    emission: new THREE.Vector3(operands[k + 12], operands[k + 13], operands[k + 14]),
    shininess: operands[k + 16],
  });
  const front = face(0), back = face(17);
  const pair = (name) => ({ value: [front[name], back[name]] });
  return new THREE.ShaderMaterial({
    vertexShader: VERTEX, fragmentShader: FRAGMENT, side: THREE.DoubleSide,
    uniforms: { ...lights, ambient: pair('ambient'), diffuse: pair('diffuse'), specular: pair('specular'),
                emission: pair('emission'), shininess: { value: [front.shininess, back.shininess] } },
  });
}

// A light as the Light op has it: {index, where: [x, y, z], w, ambient, diffuse, specular, attenuation}.
// The default lights (src/render/shading.cpp lightsSeen): directions in the eye's frame (x right,
// y up, z towards the viewer), turned into scene directions with `camera`'s axes.
const DEFAULT_LIGHTS = [
  { towards: [-0.45, 0.6, 1], diffuse: [0.85, 0.85, 0.82], specular: [0.6, 0.6, 0.6] },
  { towards: [0.8, -0.2, 0.5], diffuse: [0.25, 0.26, 0.3], specular: [0, 0, 0] },
];

export function defaultLights(camera) {
  const right = new THREE.Vector3(), up = new THREE.Vector3(), back = new THREE.Vector3();
  camera.matrixWorld.extractBasis(right, up, back);  // three's camera looks along -z: back = -forward
  return DEFAULT_LIGHTS.map((l, index) => {
    const where = right.clone().multiplyScalar(l.towards[0]).addScaledVector(up, l.towards[1])
      .addScaledVector(back, l.towards[2]).normalize();
    return { index, where: where.toArray(), w: 0, ambient: [0, 0, 0], diffuse: l.diffuse, specular: l.specular, attenuation: [1, 0, 0] };
  });
}

// Loads `lights` into the shared uniforms.
export function setLights(uniforms, lights) {
  const n = Math.min(lights.length, MAX_LIGHTS);
  uniforms.lightCount.value = n;
  for (let i = 0; i < n; i++) {
    const l = lights[i];
    uniforms.lightPosition.value[i].set(...l.where, l.w);
    uniforms.lightAmbient.value[i].set(...l.ambient);
    uniforms.lightDiffuse.value[i].set(...l.diffuse);
    uniforms.lightSpecular.value[i].set(...l.specular);
    uniforms.lightAttenuation.value[i].set(...l.attenuation);
  }
}

// The Light ops of `ops` (the LIGHTS_ID module), in index order.
export function lightsOf(ops) {
  const lights = [];
  for (let at = 0; at + 18 <= ops.length; at += 18) {
    const v = (k, n) => Array.from(ops.subarray(at + k, at + k + n));
    lights.push({ index: ops[at + 1], where: v(2, 3), w: ops[at + 5], ambient: v(6, 3), diffuse: v(9, 3),
                  specular: v(12, 3), attenuation: v(15, 3) });
  }
  return lights;
}
