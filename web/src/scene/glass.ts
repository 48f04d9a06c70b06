// The pane in its frame: one merged mesh of every fragment still in place
// (held ones and loose ones not yet knocked out), and the cracks on them.
// Fragments that fell are left out, so the pane shows its holes.

import * as THREE from 'three';
import type { Vec3 } from '../engine';
import { crackLines } from './crackOwners';
import type { Fracture } from './fracture';
import { CRACK_OFFSET, type GlassMaterials } from './glassMaterials';
import { mergeShards } from './shardGeometry';

export class PaneView {
  /** Positioned at the pane frame's origin; children are in the pane frame. */
  readonly group = new THREE.Group();
  readonly mesh: THREE.Mesh;
  private readonly lines: THREE.LineSegments;
  private readonly thickness: number;

  constructor(origin: Vec3, thickness: number, mats: GlassMaterials) {
    this.thickness = thickness;
    this.group.name = 'pane';
    this.group.position.set(...origin);
    this.mesh = new THREE.Mesh(new THREE.BufferGeometry(), mats.pair);
    this.mesh.name = 'pane-glass';
    this.mesh.renderOrder = 1;
    this.lines = new THREE.LineSegments(new THREE.BufferGeometry(), mats.crack);
    this.lines.name = 'pane-cracks';
    this.lines.renderOrder = 2;
    this.group.add(this.mesh, this.lines);
  }

  /** Redraws from a fracture, leaving out the fragments whose ids fell. */
  update(fracture: Fracture, fallen: ReadonlySet<number>): void {
    const inPlace = fracture.shards.map((s) => !fallen.has(s.mesh.id));
    this.mesh.geometry.dispose();
    this.mesh.geometry = mergeShards(fracture.shards.filter((_, i) => inPlace[i]));
    const onPane = (f: number): boolean => f >= 0 && inPlace[f];
    const positions = crackLines(
      fracture.cracks,
      fracture.owners,
      this.thickness / 2 + CRACK_OFFSET,
      (a, b) => onPane(a) || onPane(b),
    );
    this.lines.geometry.dispose();
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    this.lines.geometry = geo;
  }

  /** Number of crack segments drawn on the pane. */
  crackSegmentCount(): number {
    return this.lines.geometry.getAttribute('position')?.count / 2 || 0;
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.lines.geometry.dispose();
  }
}
