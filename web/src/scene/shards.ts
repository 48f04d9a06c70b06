// Falling shards: every physics body in one merged mesh (faces and broken
// edges, two draw calls, plus one for their cracks), moved on the GPU by
// the bodies' transforms (bodyTransforms.ts). Shard-local = pane frame →
// world. Dead-end cracks inside a fragment fall with it.

import * as THREE from 'three';
import type { Bodies } from '../engine';
import { BodyTransforms, movedByBodies } from './bodyTransforms';
import { crackLines, crackOwners } from './crackOwners';
import { CrackLines, crackMaterial, type CrackUniforms } from './crackLines';
import type { GlassMaterials } from './glassMaterials';
import { EDGE_GROUP, FACE_GROUP, type SplitShard } from './shardGeometry';

/** Where the new bodies' solids and the pane's cracks come from. */
export interface FallSource {
  /** The solid of a fragment by id (it was in the pane until now). */
  shard(id: number): SplitShard | undefined;
  /** The pane's crack segments (x0, y0, x1, y1, …) while they were in it. */
  cracks: Float32Array;
  width: number;
  height: number;
}

/** Cracks ride this far outside a piece's faces (m). */
const CRACK_LIFT = 0.0002;

export class ShardsView {
  readonly group = new THREE.Group();
  private readonly transforms = new BodyTransforms();
  private readonly mesh: THREE.Mesh;
  private readonly cracks: CrackLines;
  /** The solid of each body (undefined when its fragment was not found). */
  private readonly shards: (SplitShard | undefined)[] = [];
  /** Dead-end cracks of the bodies: x0, y0, x1, y1 per segment, and each one's body. */
  private crackSegments: number[] = [];
  private crackBodies: number[] = [];

  constructor(mats: GlassMaterials, thickness: number, uniforms: CrackUniforms) {
    this.group.name = 'shards';
    const face = movedByBodies(mats.derive('face'), this.transforms, 'shard');
    const edge = movedByBodies(mats.derive('edge'), this.transforms, 'shard');
    const materials: THREE.Material[] = [];
    materials[FACE_GROUP] = face;
    materials[EDGE_GROUP] = edge;
    this.mesh = new THREE.Mesh(new THREE.BufferGeometry(), materials);
    this.mesh.name = 'shards-glass';
    this.mesh.castShadow = true;
    this.mesh.frustumCulled = false; // moved in the vertex shader
    this.mesh.renderOrder = 1;
    this.mesh.customDepthMaterial = movedByBodies(
      new THREE.MeshDepthMaterial({ depthPacking: THREE.RGBADepthPacking }),
      this.transforms,
      'shard-depth',
    );
    this.mesh.visible = false;
    const z = thickness / 2 + CRACK_LIFT;
    const material = crackMaterial({ look: 'glass', faces: [z, -z], onGlassOnly: false, uniforms, bodies: this.transforms });
    this.cracks = new CrackLines(material, new THREE.Sphere(new THREE.Vector3(), 1e4));
    this.cracks.object.name = 'shards-cracks';
    this.group.add(this.mesh, this.cracks.object);
  }

  get count(): number {
    return this.shards.length;
  }

  /** Compiles the pieces' shaders now (they are hidden until the first fall). */
  compile(renderer: THREE.WebGLRenderer, camera: THREE.Camera, scene: THREE.Scene): void {
    const shown = [this.mesh.visible, this.cracks.object.visible];
    this.mesh.visible = true;
    this.cracks.object.visible = true;
    renderer.compile(this.group, camera, scene);
    [this.mesh.visible, this.cracks.object.visible] = shown;
  }

  /**
   * Takes in the bodies added since the last call (bodies only grow), and
   * rebuilds the merged mesh. Cracks that end inside a piece (both sides
   * the same piece) fall with it.
   */
  addNew(bodies: Bodies, source: FallSource): void {
    const first = this.shards.length;
    const ids = bodies.fragmentIds;
    if (ids.length <= first) return;
    const fresh: SplitShard[] = [];
    const slot: number[] = [];
    for (let b = first; b < ids.length; b++) {
      const shard = source.shard(ids[b]);
      this.shards.push(shard);
      slot.push(shard ? fresh.length : -1);
      if (shard) fresh.push(shard);
    }
    const owners = crackOwners(source.cracks, fresh, source.width, source.height);
    for (let b = first; b < ids.length; b++) {
      const f = slot[b - first];
      if (f < 0) continue;
      const lines = crackLines(source.cracks, owners, 0, (l, r) => l === f && r === f);
      for (let k = 0; k + 5 < lines.length; k += 6) {
        this.crackSegments.push(lines[k], lines[k + 1], lines[k + 3], lines[k + 4]);
        this.crackBodies.push(b);
      }
    }
    this.rebuild();
    this.sync(bodies);
  }

  private rebuild(): void {
    let vertices = 0;
    let faceCount = 0;
    let edgeCount = 0;
    for (const s of this.shards) {
      if (!s) continue;
      vertices += s.mesh.positions.length / 3;
      faceCount += s.faces.length;
      edgeCount += s.edges.length;
    }
    const positions = new Float32Array(3 * vertices);
    const normals = new Float32Array(3 * vertices);
    const uvs = new Float32Array(2 * vertices);
    const body = new Float32Array(vertices);
    const index = new Uint32Array(faceCount + edgeCount);
    let v = 0;
    let fi = 0;
    let ei = faceCount;
    this.shards.forEach((s, b) => {
      if (!s) return;
      const count = s.mesh.positions.length / 3;
      positions.set(s.mesh.positions, 3 * v);
      normals.set(s.mesh.normals, 3 * v);
      uvs.set(s.mesh.uvs.subarray(0, 2 * count), 2 * v);
      body.fill(b, v, v + count);
      for (let k = 0; k < s.faces.length; k++) index[fi++] = s.faces[k] + v;
      for (let k = 0; k < s.edges.length; k++) index[ei++] = s.edges[k] + v;
      v += count;
    });
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geo.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
    geo.setAttribute('uv', new THREE.BufferAttribute(uvs, 2));
    geo.setAttribute('aBody', new THREE.BufferAttribute(body, 1));
    geo.setIndex(new THREE.BufferAttribute(index, 1));
    geo.addGroup(0, faceCount, FACE_GROUP);
    geo.addGroup(faceCount, edgeCount, EDGE_GROUP);
    this.mesh.geometry.dispose();
    this.mesh.geometry = geo;
    this.mesh.visible = vertices > 0;
    this.cracks.set(Float32Array.from(this.crackSegments), undefined, undefined, Float32Array.from(this.crackBodies));
  }

  /** Moves every piece to its body's transform; true when any of them moved. */
  sync(bodies: { transforms: Float32Array }): boolean {
    const n = Math.min(this.shards.length, Math.floor(bodies.transforms.length / 7));
    return this.transforms.update(bodies.transforms, n);
  }

  /** World y of each body's centre of mass (as last synced). */
  heights(): number[] {
    return this.centers().map((c) => c[1]);
  }

  /** World position of each body's centre of mass (as last synced). */
  centers(): [number, number, number][] {
    const p = new THREE.Vector3();
    const q = new THREE.Quaternion();
    return this.shards.map((s, b) => {
      this.transforms.read(b, p, q);
      const c = s?.mesh.center ?? [0, 0, 0];
      const w = new THREE.Vector3(c[0], c[1], c[2]).applyQuaternion(q).add(p);
      return [w.x, w.y, w.z];
    });
  }

  /** Lowest world y of each body's solid (as last synced). */
  bottoms(): number[] {
    const p = new THREE.Vector3();
    const q = new THREE.Quaternion();
    const v = new THREE.Vector3();
    return this.shards.map((s, b) => {
      this.transforms.read(b, p, q);
      const pos = s?.mesh.positions;
      let low = Infinity;
      for (let i = 0; pos && i + 2 < pos.length; i += 3) low = Math.min(low, v.set(pos[i], pos[i + 1], pos[i + 2]).applyQuaternion(q).add(p).y);
      return low;
    });
  }

  /** Triangles drawn for the pieces (both groups). */
  get triangles(): number {
    const index = this.mesh.geometry.getIndex();
    return index ? index.count / 3 : 0;
  }

  clear(): void {
    this.shards.length = 0;
    this.crackSegments = [];
    this.crackBodies = [];
    this.transforms.clear();
    this.rebuild();
  }

  dispose(): void {
    this.clear();
    this.mesh.geometry.dispose();
    this.cracks.dispose();
    this.transforms.dispose();
  }
}
