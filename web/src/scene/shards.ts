// Falling shards: one mesh per physics body, its matrix from the body's
// transform (shard-local = pane frame → world). Dead-end cracks inside a
// fragment fall with it.

import * as THREE from 'three';
import type { Bodies } from '../engine';
import { crackLines, crackOwners } from './crackOwners';
import { CRACK_OFFSET, type GlassMaterials } from './glassMaterials';
import { mergeShards, type SplitShard } from './shardGeometry';

/** Where the new bodies' solids and the pane's cracks come from. */
export interface FallSource {
  /** The solid of a fragment by id (it was in the pane until now). */
  shard(id: number): SplitShard | undefined;
  /** The pane's crack segments (x0, y0, x1, y1, …) while they were in it. */
  cracks: Float32Array;
  width: number;
  height: number;
}

export class ShardsView {
  readonly group = new THREE.Group();
  private readonly meshes: THREE.Mesh[] = [];
  /** Centre of mass of each body's shard, shard-local (pane frame). */
  private readonly centers: THREE.Vector3[] = [];

  constructor(
    private readonly mats: GlassMaterials,
    private readonly thickness: number,
  ) {
    this.group.name = 'shards';
  }

  get count(): number {
    return this.meshes.length;
  }

  /**
   * Creates meshes for bodies added since the last call (bodies only grow).
   * Cracks that end inside a piece (both sides the same piece) fall with it.
   */
  addNew(bodies: Bodies, source: FallSource): void {
    const first = this.meshes.length;
    const shards: SplitShard[] = [];
    const slot: number[] = [];
    for (let b = first; b < bodies.fragmentIds.length; b++) {
      const shard = source.shard(bodies.fragmentIds[b]);
      slot.push(shard ? shards.length : -1);
      if (shard) shards.push(shard);
    }
    const owners = crackOwners(source.cracks, shards, source.width, source.height);
    for (let b = first; b < bodies.fragmentIds.length; b++) {
      const f = slot[b - first];
      const shard = f >= 0 ? shards[f] : undefined;
      const geo = shard ? mergeShards([shard]) : new THREE.BufferGeometry();
      const mesh = new THREE.Mesh(geo, this.mats.pair);
      mesh.name = `shard-${bodies.fragmentIds[b]}`;
      mesh.castShadow = true;
      mesh.matrixAutoUpdate = false;
      mesh.renderOrder = 1;
      if (shard) {
        const lines = crackLines(source.cracks, owners, this.thickness / 2 + CRACK_OFFSET, (l, r) => l === f && r === f);
        if (lines.length > 0) {
          const lg = new THREE.BufferGeometry();
          lg.setAttribute('position', new THREE.BufferAttribute(lines, 3));
          const seg = new THREE.LineSegments(lg, this.mats.crack);
          seg.renderOrder = 2;
          mesh.add(seg);
        }
      }
      const c = shard?.mesh.center ?? [0, 0, 0];
      this.centers.push(new THREE.Vector3(c[0], c[1], c[2]));
      this.meshes.push(mesh);
      this.group.add(mesh);
    }
  }

  /** Moves every mesh to its body's transform. */
  sync(bodies: Bodies): void {
    const t = bodies.transforms;
    const n = Math.min(this.meshes.length, t.length / 7);
    for (let b = 0; b < n; b++) {
      const m = this.meshes[b];
      const o = 7 * b;
      m.position.set(t[o], t[o + 1], t[o + 2]);
      m.quaternion.set(t[o + 3], t[o + 4], t[o + 5], t[o + 6]);
      m.updateMatrix();
    }
  }

  /** World y of each body's centre of mass (as last synced). */
  heights(): number[] {
    const p = new THREE.Vector3();
    return this.meshes.map((m, i) => p.copy(this.centers[i]).applyMatrix4(m.matrix).y);
  }

  /** Lowest world y of each body's solid (as last synced). */
  bottoms(): number[] {
    const p = new THREE.Vector3();
    return this.meshes.map((m) => {
      const pos = m.geometry.getAttribute('position');
      let low = Infinity;
      for (let i = 0; i < (pos?.count ?? 0); i++) low = Math.min(low, p.fromBufferAttribute(pos, i).applyMatrix4(m.matrix).y);
      return low;
    });
  }

  clear(): void {
    for (const m of this.meshes) {
      m.geometry.dispose();
      for (const c of m.children) if (c instanceof THREE.LineSegments) c.geometry.dispose();
      this.group.remove(m);
    }
    this.meshes.length = 0;
    this.centers.length = 0;
  }
}
