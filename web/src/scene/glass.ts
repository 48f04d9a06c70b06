// The pane in its frame: one merged mesh of every fragment still in place
// (held ones and loose ones not yet knocked out; the engine's pane holds
// exactly those), and the cracks on them. A strike shows its cracks at once
// (CrackLines, one attribute from the engine's array); the merged mesh
// follows a frame or more later, when a PaneBuild has read the new
// fragments. Until then the old mesh stands in for the glass: the same
// glass, only not yet cut, which cannot be seen from the front.

import * as THREE from 'three';
import type { Vec3 } from '../engine';
import { CrackLines } from './cracks';
import { CRACK_OFFSET, type GlassMaterials } from './glassMaterials';
import { LITE_ABOVE, mergeShards, type SplitShard } from './shardGeometry';

export class PaneView {
  /** Positioned at the pane frame's origin; children are in the pane frame. */
  readonly group = new THREE.Group();
  readonly mesh: THREE.Mesh;
  private readonly cracks: CrackLines;
  private readonly plane: THREE.Plane;
  private meshFragments = 0;

  constructor(
    origin: Vec3,
    private readonly width: number,
    private readonly height: number,
    thickness: number,
    mats: GlassMaterials,
  ) {
    this.group.name = 'pane';
    this.group.position.set(...origin);
    this.mesh = new THREE.Mesh(new THREE.BufferGeometry(), mats.panePair);
    this.mesh.name = 'pane-glass';
    this.mesh.renderOrder = 1;
    this.cracks = new CrackLines(mats.paneCrack, width, height, thickness / 2 + CRACK_OFFSET);
    this.group.add(this.mesh, this.cracks.object);
    // The front face's plane, world frame.
    this.plane = new THREE.Plane(new THREE.Vector3(0, 0, 1), -(origin[2] + thickness / 2));
  }

  /** The merged solid of these fragments becomes the pane's glass. */
  setShards(shards: readonly SplitShard[]): void {
    this.mesh.geometry.dispose();
    this.mesh.geometry = mergeShards(shards, shards.length > LITE_ABOVE);
    this.meshFragments = shards.length;
  }

  /** The crack segments to show (x0, y0, x1, y1, …, pane frame). */
  setCracks(segments: Float32Array): void {
    this.cracks.set(segments);
  }

  /**
   * Where a ray meets the pane's front face, pane frame; null off the pane
   * (holes included: what is there is the engine's to say).
   */
  pick(ray: THREE.Ray): { x: number; y: number } | null {
    const p = ray.intersectPlane(this.plane, new THREE.Vector3());
    if (!p) return null;
    const x = p.x - this.group.position.x;
    const y = p.y - this.group.position.y;
    if (x < 0 || y < 0 || x > this.width || y > this.height) return null;
    return { x, y };
  }

  /** The crack lines (for drawing them alone over the last frame). */
  get crackObject(): THREE.Object3D {
    return this.cracks.object;
  }

  /** Fragments in the merged mesh (lags the engine until a build lands). */
  get fragmentsShown(): number {
    return this.meshFragments;
  }

  /** Number of crack segments given to the pane (the stencil hides some). */
  crackSegmentCount(): number {
    return this.cracks.count;
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.cracks.dispose();
  }
}
