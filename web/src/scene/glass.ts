// The pane in its frame: one merged mesh of every fragment still in place
// (held ones and loose ones not yet knocked out; the engine's pane holds
// exactly those), the cracks on them and the crushed spots of the impacts.
// A strike shows its cracks at once (CrackLines: the engine's arrays as
// they are); the merged mesh follows a frame or more later, when a
// PaneBuild has read the new fragments. Until then the old mesh stands in
// for the glass: the same glass, only not yet cut.

import * as THREE from 'three';
import type { Vec3 } from '../engine';
import { CrackLines, crackMaterial, type CrackLook, type CrackUniforms } from './crackLines';
import type { GlassMaterials } from './glassMaterials';
import { ImpactMarks } from './impactMarks';
import { LITE_ABOVE, mergeShards, type SplitShard } from './shardGeometry';

/** Cracks are drawn this far outside the pane's faces (m). */
export const CRACK_OFFSET = 0.0003;

export class PaneView {
  /** Positioned at the pane frame's origin; children are in the pane frame. */
  readonly group = new THREE.Group();
  readonly mesh: THREE.Mesh;
  private readonly cracks: CrackLines;
  private readonly marks: ImpactMarks;
  /** The cracks and the crushed spots, drawn over the last frame at a strike. */
  private readonly overlay = new THREE.Group();
  private readonly plane: THREE.Plane;
  private meshFragments = 0;

  /**
   * `outline`: a shaped pane's outline, x0, y0, x1, y1, … (pane frame, m),
   * empty for a rectangle; picks off it miss (its frame is there).
   */
  constructor(
    origin: Vec3,
    private readonly width: number,
    private readonly height: number,
    thickness: number,
    private readonly outline: Float64Array,
    mats: GlassMaterials,
    look: CrackLook,
    uniforms: CrackUniforms,
  ) {
    this.group.name = 'pane';
    this.group.position.set(...origin);
    this.mesh = new THREE.Mesh(new THREE.BufferGeometry(), mats.panePair);
    this.mesh.name = 'pane-glass';
    this.mesh.renderOrder = 1;
    const z = thickness / 2 + CRACK_OFFSET;
    const bounds = new THREE.Sphere(new THREE.Vector3(width / 2, height / 2, 0), Math.hypot(width, height) / 2);
    this.cracks = new CrackLines(crackMaterial({ look, faces: [z, -z], onGlassOnly: true, uniforms }), bounds);
    this.cracks.object.name = 'pane-cracks';
    this.marks = new ImpactMarks(z, look === 'laminated', uniforms);
    this.overlay.add(this.cracks.object, this.marks.object);
    this.group.add(this.mesh, this.overlay);
    // The front face's plane, world frame.
    this.plane = new THREE.Plane(new THREE.Vector3(0, 0, 1), -(origin[2] + thickness / 2));
  }

  /** The merged solid of these fragments becomes the pane's glass. */
  setShards(shards: readonly SplitShard[]): void {
    this.mesh.geometry.dispose();
    this.mesh.geometry = mergeShards(shards, shards.length > LITE_ABOVE, true);
    this.meshFragments = shards.length;
    // No glass left in the frame: nothing for the cracks to be drawn on.
    this.overlay.visible = shards.length > 0;
  }

  /**
   * The crack segments to show (x0, y0, x1, y1, …, pane frame), when the
   * break's front reached their ends (t0, t1, … s) and each one's strike.
   */
  setCracks(segments: Float32Array, times?: Float32Array, strikes?: Float32Array): void {
    this.cracks.set(segments, times, strikes);
  }

  /** A crushed spot of `radius` m at (x, y), made by strike number `strike`. */
  addImpact(x: number, y: number, radius: number, strike: number): void {
    this.marks.add(x, y, radius, strike);
  }

  clearImpacts(): void {
    this.marks.clear();
  }

  /** Aims the cracks' glints at the lights (world directions towards them). */
  setLights(key: THREE.Vector3, fill: THREE.Vector3): void {
    this.cracks.setLights(key, fill);
  }

  /**
   * Where a ray meets the pane's front face, pane frame; null off the
   * pane's outline (holes included: what is there is the engine's to say).
   */
  pick(ray: THREE.Ray): { x: number; y: number } | null {
    const p = ray.intersectPlane(this.plane, new THREE.Vector3());
    if (!p) return null;
    const x = p.x - this.group.position.x;
    const y = p.y - this.group.position.y;
    if (x < 0 || y < 0 || x > this.width || y > this.height) return null;
    if (this.outline.length > 0 && !insideOutline(this.outline, x, y)) return null;
    return { x, y };
  }

  /** The cracks and crushed spots (for drawing them alone over the last frame). */
  get crackObject(): THREE.Object3D {
    return this.overlay;
  }

  /** Fragments in the merged mesh (lags the engine until a build lands). */
  get fragmentsShown(): number {
    return this.meshFragments;
  }

  /** Number of crack segments given to the pane (the stencil hides some). */
  crackSegmentCount(): number {
    return this.cracks.count;
  }

  /** Crushed spots shown. */
  get impactCount(): number {
    return this.marks.size;
  }

  /** Radius of each crushed spot, metres, oldest first. */
  impactRadii(): number[] {
    return this.marks.radii();
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.cracks.dispose();
    this.cracks.object.material.dispose();
    this.marks.dispose();
  }
}

/** True when (x, y) is inside the closed outline x0, y0, x1, y1, … (winding number). */
export function insideOutline(outline: Float64Array, x: number, y: number): boolean {
  const n = outline.length >> 1;
  let w = 0;
  for (let i = 0; i < n; i++) {
    const ax = outline[2 * i];
    const ay = outline[2 * i + 1];
    const j = (i + 1) % n;
    const bx = outline[2 * j];
    const by = outline[2 * j + 1];
    const side = (bx - ax) * (y - ay) - (x - ax) * (by - ay);
    if (ay <= y && by > y && side > 0) w++;
    else if (ay > y && by <= y && side < 0) w--;
  }
  return w !== 0;
}
