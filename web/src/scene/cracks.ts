// The pane's cracks as one LineSegments straight from the engine's
// `crackSegments()` (x0, y0, x1, y1, … in the pane frame): the Float32Array
// becomes the position attribute as it is, two components per vertex (the
// GPU fills z = 0), and the object sits at the crack depth. No copy, no
// per-segment work: this is the part of a strike that must reach the screen
// within the click handler. Segments around pieces that fell are masked by
// the stencil (see glassMaterials.ts).

import * as THREE from 'three';

export class CrackLines {
  readonly object: THREE.LineSegments;
  private readonly bounds: THREE.Sphere;
  private segments = 0;

  constructor(material: THREE.Material, width: number, height: number, z: number) {
    this.object = new THREE.LineSegments(new THREE.BufferGeometry(), material);
    this.object.name = 'pane-cracks';
    this.object.renderOrder = 2;
    this.object.position.z = z;
    // three's bounds code assumes xyz positions: give it the pane's instead.
    this.object.frustumCulled = false;
    this.bounds = new THREE.Sphere(new THREE.Vector3(width / 2, height / 2, 0), Math.hypot(width, height) / 2);
  }

  /** Shows these segments (x0, y0, x1, y1 per segment, pane frame). */
  set(segments: Float32Array): void {
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(segments, 2));
    geo.boundingSphere = this.bounds.clone();
    this.object.geometry.dispose();
    this.object.geometry = geo;
    this.segments = Math.floor(segments.length / 4);
  }

  get count(): number {
    return this.segments;
  }

  dispose(): void {
    this.object.geometry.dispose();
  }
}
