// Pieces that fall without physics bodies: a tempered pane dices into tens
// of thousands of pieces, far more than the physics can carry at an
// interactive rate (World.knockOut on 44 000 pieces takes ~10 s and each
// step ~7 s in wasm). They fall here as one merged mesh per batch, moved on
// the GPU: each piece flies from its place with the push plus a spread,
// tumbling about its own axis, and stops where its centre reaches the floor
// (clamped inside the room). No collisions between pieces; a heap of dice
// looks the same. One draw call per batch and material, no per-frame CPU
// work beyond a clock.

import * as THREE from 'three';
import type { Room, Vec3 } from '../engine';
import type { GlassMaterials } from './glassMaterials';
import { EDGE_GROUP, FACE_GROUP, LITE_ABOVE, shardParts, type SplitShard } from './shardGeometry';

const G = 9.81;
/** Random speed added to the push, m/s, and the largest tumble rate, rad/s. */
const SPREAD = 0.6;
const MAX_SPIN = 14;

interface Batch {
  mesh: THREE.Mesh;
  age: { value: number };
  /** Time each piece reaches the floor, s after the batch started. */
  land: Float32Array;
  resting: number;
}

/** A tiny deterministic hash → [0, 1). */
function hash01(n: number, salt: number): number {
  let h = Math.imul(n ^ 0x9e3779b9, 0x85ebca6b) ^ Math.imul(salt + 1, 0xc2b2ae35);
  h ^= h >>> 15;
  h = Math.imul(h, 0x2c1b3c6d);
  h ^= h >>> 12;
  return (h >>> 0) / 4294967296;
}

const VERTEX_HEAD = /* glsl */ `
uniform float uAge;
uniform float uFloor;
uniform vec4 uBounds;
attribute vec3 aCenter;
attribute vec3 aVel;
attribute vec4 aSpin;
vec3 debrisRot(vec3 v, vec3 k, float a) {
  float c = cos(a), s = sin(a);
  return v * c + cross(k, v) * s + k * dot(k, v) * (1.0 - c);
}
`;

const NORMAL_CHUNK = /* glsl */ `
#include <beginnormal_vertex>
float dropH = max(aCenter.y - uFloor, 0.0);
float landT = (aVel.y + sqrt(aVel.y * aVel.y + 2.0 * ${G.toFixed(2)} * dropH)) / ${G.toFixed(2)};
float dT = min(uAge, landT);
objectNormal = debrisRot(objectNormal, aSpin.xyz, aSpin.w * dT);
`;

const VERTEX_CHUNK = /* glsl */ `
#include <begin_vertex>
vec3 dC = aCenter + aVel * dT + vec3(0.0, -0.5 * ${G.toFixed(2)} * dT * dT, 0.0);
dC.xz = clamp(dC.xz, uBounds.xy, uBounds.zw);
transformed = dC + debrisRot(transformed - aCenter, aSpin.xyz, aSpin.w * dT);
transformed.y = max(transformed.y, uFloor - 0.004);
`;

function debrisMaterial(base: THREE.MeshPhysicalMaterial, age: { value: number }, floor: number, bounds: THREE.Vector4): THREE.MeshPhysicalMaterial {
  const m = base.clone();
  m.onBeforeCompile = (shader) => {
    shader.uniforms.uAge = age;
    shader.uniforms.uFloor = { value: floor };
    shader.uniforms.uBounds = { value: bounds };
    shader.vertexShader = VERTEX_HEAD + shader.vertexShader
      .replace('#include <beginnormal_vertex>', NORMAL_CHUNK)
      .replace('#include <begin_vertex>', VERTEX_CHUNK);
  };
  m.customProgramCacheKey = () => 'splitter-debris';
  return m;
}

export class DebrisView {
  readonly object = new THREE.Group();
  /** Seconds on this view's clock. */
  time = 0;
  private readonly batches: Batch[] = [];
  private readonly floor: number;
  private readonly bounds: THREE.Vector4;
  private pieces = 0;

  constructor(
    private readonly mats: GlassMaterials,
    room: Room,
  ) {
    this.object.name = 'debris';
    const o = room.paneOrigin;
    this.object.position.set(...o);
    // Pane frame: the floor (y = 0 in the world) and the room's inside, a
    // little in from the walls.
    this.floor = -o[1] + 0.003;
    const m = 0.02;
    this.bounds = new THREE.Vector4(room.innerMin[0] - o[0] + m, room.innerMin[2] - o[2] + m, room.innerMax[0] - o[0] - m, room.innerMax[2] - o[2] - m);
  }

  get count(): number {
    return this.pieces;
  }

  /** Pieces lying on the floor. */
  get resting(): number {
    let n = 0;
    for (const b of this.batches) n += b.resting;
    return n;
  }

  /** These pieces start to fall now, with `push` (m/s) plus a spread. */
  add(shards: readonly SplitShard[], push: Vec3): void {
    if (shards.length === 0) return;
    const lite = shards.length > LITE_ABOVE;
    const parts = shards.map((s) => shardParts(s, lite));
    let vertices = 0;
    let faceCount = 0;
    let edgeCount = 0;
    for (const s of parts) {
      vertices += s.positions.length / 3;
      faceCount += s.faces.length;
      edgeCount += s.edges.length;
    }
    const positions = new Float32Array(3 * vertices);
    const normals = new Float32Array(3 * vertices);
    const centers = new Float32Array(3 * vertices);
    const vels = new Float32Array(3 * vertices);
    const spins = new Float32Array(4 * vertices);
    const index = new Uint32Array(faceCount + edgeCount);
    const land = new Float32Array(shards.length);
    const floor = this.floor;
    let v = 0;
    let fi = 0;
    let ei = faceCount;
    shards.forEach((s, k) => {
      const { center, id } = s.mesh;
      const { positions: p, normals: n, faces, edges } = parts[k];
      const count = p.length / 3;
      positions.set(p, 3 * v);
      normals.set(n, 3 * v);
      const vx = push[0] + SPREAD * (hash01(id, 1) - 0.5);
      const vy = push[1] + SPREAD * (hash01(id, 2) - 0.3);
      const vz = push[2] + SPREAD * (hash01(id, 3) - 0.5);
      const ax = hash01(id, 4) - 0.5;
      const ay = hash01(id, 5) - 0.5;
      const az = hash01(id, 6) - 0.5;
      const al = Math.hypot(ax, ay, az) || 1;
      const rate = MAX_SPIN * hash01(id, 7);
      for (let j = v; j < v + count; j++) {
        centers[3 * j] = center[0];
        centers[3 * j + 1] = center[1];
        centers[3 * j + 2] = center[2];
        vels[3 * j] = vx;
        vels[3 * j + 1] = vy;
        vels[3 * j + 2] = vz;
        spins[4 * j] = ax / al;
        spins[4 * j + 1] = ay / al;
        spins[4 * j + 2] = az / al;
        spins[4 * j + 3] = rate;
      }
      const h = Math.max(center[1] - floor, 0);
      land[k] = (vy + Math.sqrt(vy * vy + 2 * G * h)) / G;
      for (let i = 0; i < faces.length; i++) index[fi++] = faces[i] + v;
      for (let i = 0; i < edges.length; i++) index[ei++] = edges[i] + v;
      v += count;
    });
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geo.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
    geo.setAttribute('aCenter', new THREE.BufferAttribute(centers, 3));
    geo.setAttribute('aVel', new THREE.BufferAttribute(vels, 3));
    geo.setAttribute('aSpin', new THREE.BufferAttribute(spins, 4));
    geo.setIndex(new THREE.BufferAttribute(index, 1));
    geo.addGroup(0, faceCount, FACE_GROUP);
    geo.addGroup(faceCount, edgeCount, EDGE_GROUP);
    const age = { value: 0 };
    const mats: THREE.Material[] = [];
    mats[FACE_GROUP] = debrisMaterial(this.mats.face, age, floor, this.bounds);
    mats[EDGE_GROUP] = debrisMaterial(this.mats.edge, age, floor, this.bounds);
    const mesh = new THREE.Mesh(geo, mats);
    mesh.name = `debris-${this.batches.length}`;
    mesh.frustumCulled = false; // the shader moves it
    mesh.renderOrder = 1;
    this.object.add(mesh);
    this.batches.push({ mesh, age, land, resting: 0 });
    this.pieces += shards.length;
  }

  /** Advances the clock; true while something is still falling. */
  advance(dt: number): boolean {
    this.time += dt;
    let moving = false;
    for (const b of this.batches) {
      if (b.resting === b.land.length) continue;
      b.age.value += dt;
      let n = 0;
      for (let i = 0; i < b.land.length; i++) if (b.land[i] <= b.age.value) n++;
      b.resting = n;
      moving = true;
    }
    return moving;
  }

  clear(): void {
    for (const b of this.batches) {
      b.mesh.geometry.dispose();
      for (const m of b.mesh.material as THREE.Material[]) m.dispose();
      this.object.remove(b.mesh);
    }
    this.batches.length = 0;
    this.pieces = 0;
  }

  dispose(): void {
    this.clear();
  }
}
