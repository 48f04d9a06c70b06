// The crushed spot where a projectile hit: glass pulverised into a white,
// opaque star of tiny cracks, larger for harder hits. One instanced quad
// per impact on the pane's front face, shaded procedurally (no textures),
// drawn over the held glass only (the stencil), so it goes with the glass
// when that falls out. In a slow-motion replay the replayed strike's spot
// appears at its impact and grows in the first microseconds.
import * as THREE from 'three';
import type { CrackUniforms } from './crackMaterial.js';
import { onGlassOnly } from './stencil.js';

/** Radius of the crushed spot, metres, for a crack energy (m/s above the break limit). */
export function crushRadius(energy: number, laminated: boolean): number {
  const e = Number.isFinite(energy) ? Math.max(0, energy) : 0;
  const r = Math.min(0.025, 0.004 + 0.0006 * e);
  return laminated ? 1.6 * r : r;
}

/** Most impacts shown at once (older ones are dropped first). */
const MAX_MARKS = 64;
/** Seconds over which a replayed spot grows to its size. */
const GROW = 2e-5;

const VERTEX = /* glsl */ `
attribute vec4 aMark;    // x, y (pane frame, m), radius (m), seed
attribute float aStrike;
uniform float uZ;
uniform float uTime;
uniform float uReplayStrike;
varying vec2 vUv;
varying float vSeed;
void main() {
  float r = aMark.z;
  if (aStrike == uReplayStrike) r *= clamp(uTime / ${GROW.toExponential()}, 0.0, 1.0);
  vUv = position.xy;
  vSeed = aMark.w;
  vec3 p = vec3(aMark.xy + position.xy * r, uZ);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(p, 1.0);
  if (r <= 0.0) gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
}
`;

const FRAGMENT = /* glsl */ `
uniform vec3 uColor;
uniform float uMilk;
varying vec2 vUv;
varying float vSeed;
float hash(vec2 p) {
  return fract(sin(dot(p, vec2(127.1, 311.7)) + vSeed * 17.13) * 43758.5453);
}
float noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x), mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}
void main() {
  float rho = length(vUv);
  if (rho > 1.0) discard;
  float angle = atan(vUv.y, vUv.x);
  // The crater: glass pulverised white, its edge ragged.
  float coreR = 0.28 + 0.12 * noise(vec2(angle * 5.0, 3.0 + vSeed));
  float core = 1.0 - smoothstep(coreR - 0.1, coreR, rho);
  // The cone crack around it: a frosted ring where it meets the face.
  float rim = 0.8 + 0.12 * noise(vec2(angle * 3.0, vSeed)) + 0.06 * noise(vec2(angle * 11.0, 2.0 + vSeed));
  float cone = exp(-pow((rho - rim) / 0.07, 2.0));
  float between = (1.0 - smoothstep(rim - 0.04, rim + 0.02, rho)) * (1.0 - core);
  // Fine radial cracks between them.
  float rays = pow(noise(vec2(angle * 30.0, rho * 2.5 + vSeed)), 4.0) * between;
  float grain = 0.6 + 0.4 * noise(vUv * 9.0 + vSeed);
  float a = core * 0.92 * grain + cone * 0.5 * (0.6 + 0.4 * noise(vec2(angle * 17.0, vSeed))) + rays * 0.75 + between * 0.1
    + uMilk * (1.0 - rho) * 0.3;
  gl_FragColor = vec4(uColor * (0.85 + 0.3 * core), clamp(a, 0.0, 0.95));
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
`;

/** The crushed spots of a pane's impacts: one draw call. */
export class ImpactMarks {
  readonly object: THREE.Mesh<THREE.InstancedBufferGeometry, THREE.ShaderMaterial>;
  private readonly marks = new Float32Array(4 * MAX_MARKS);
  private readonly strikes = new Float32Array(MAX_MARKS);
  private count = 0;

  /** Spots drawn at pane-frame depth `z` (m); `laminated`: milky film around them. */
  constructor(z: number, laminated: boolean, uniforms: CrackUniforms) {
    const g = new THREE.InstancedBufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array([-1, -1, 1, -1, 1, 1, -1, 1]), 2));
    g.setIndex([0, 1, 2, 0, 2, 3]);
    g.setAttribute('aMark', new THREE.InstancedBufferAttribute(this.marks, 4));
    g.setAttribute('aStrike', new THREE.InstancedBufferAttribute(this.strikes, 1));
    g.instanceCount = 0;
    // The shader places the quads: bounds by hand (three's assume xyz positions).
    g.boundingSphere = new THREE.Sphere(new THREE.Vector3(), 1e3);
    const m = new THREE.ShaderMaterial({
      name: 'impact-marks',
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
      uniforms: {
        uZ: { value: z },
        uTime: uniforms.time,
        uReplayStrike: uniforms.replayStrike,
        uColor: { value: new THREE.Color(laminated ? 0xf2f2ea : 0xf4fbff) },
        uMilk: { value: laminated ? 1 : 0 },
      },
      transparent: true,
      depthWrite: false,
      depthTest: false,
    });
    this.object = new THREE.Mesh(g, onGlassOnly(m));
    this.object.name = 'impact-marks';
    this.object.renderOrder = 4;
    this.object.frustumCulled = false;
    this.object.visible = false;
  }

  /** A crushed spot at (x, y), pane frame, of `radius` metres, made by strike number `strike`. */
  add(x: number, y: number, radius: number, strike: number): void {
    if (this.count === MAX_MARKS) {
      this.marks.copyWithin(0, 4);
      this.strikes.copyWithin(0, 1);
      this.count--;
    }
    const k = this.count++;
    this.marks.set([x, y, radius, (k * 0.6180339) % 1], 4 * k);
    this.strikes[k] = strike;
    const g = this.object.geometry;
    g.getAttribute('aMark').needsUpdate = true;
    g.getAttribute('aStrike').needsUpdate = true;
    g.instanceCount = this.count;
    this.object.visible = true;
  }

  /** Spots shown. */
  get size(): number {
    return this.count;
  }

  /** Radius of each spot shown, metres, oldest first. */
  radii(): number[] {
    return Array.from({ length: this.count }, (_, k) => this.marks[4 * k + 2]);
  }

  /** Removes every spot. */
  clear(): void {
    this.count = 0;
    this.object.geometry.instanceCount = 0;
    this.object.visible = false;
  }

  /** Frees the geometry and the material. */
  dispose(): void {
    this.object.geometry.dispose();
    this.object.material.dispose();
  }
}
