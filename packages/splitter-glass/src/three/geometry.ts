// Shards of a `Shards` set merged into one three.js geometry: one draw per
// material group, whatever the number of pieces.
import * as THREE from 'three';
import type { Shards } from '../shards.js';

/** Geometry group of the front and back faces (material index 0). */
export const FACE_GROUP = 0;
/** Geometry group of the broken side walls (material index 1). */
export const EDGE_GROUP = 1;

/**
 * The shards of `shards` for which `keep(i)` is true, merged into one
 * indexed geometry in the pane frame (metres): attributes `position`,
 * `normal` and `uv` as `Shards` has them, and two groups, the faces (normal
 * along ±z) first, then the side walls. `bounds`: a box known to hold
 * them (the pane's), taken as the bounds instead of measuring them.
 */
export function mergedGeometry(
  shards: Shards,
  keep: (index: number) => boolean,
  bounds?: THREE.Box3,
): THREE.BufferGeometry {
  const { vertexOffsets: vo, indexOffsets: io } = shards;
  // Runs of consecutive kept shards: each run's vertices are copied at once.
  const runs: number[] = [];
  let vertices = 0;
  let indices = 0;
  for (let i = 0; i < shards.count; i++) {
    if (!keep(i)) continue;
    vertices += vo[i + 1]! - vo[i]!;
    indices += io[i + 1]! - io[i]!;
    if (runs.length > 0 && runs[runs.length - 1] === i) runs[runs.length - 1] = i + 1;
    else runs.push(i, i + 1);
  }
  const positions = new Float32Array(3 * vertices);
  const normals = new Float32Array(3 * vertices);
  const uvs = new Float32Array(2 * vertices);
  const index = new Uint32Array(indices);
  const n = shards.normals;
  const source = shards.indices;
  let v = 0;
  let faces = 0;
  let walls = indices; // walls fill the index from the end, in reverse
  for (let r = 0; r < runs.length; r += 2) {
    const [first, end] = [runs[r]!, runs[r + 1]!];
    const [v0, v1] = [vo[first]!, vo[end]!];
    positions.set(shards.positions.subarray(3 * v0, 3 * v1), 3 * v);
    normals.set(n.subarray(3 * v0, 3 * v1), 3 * v);
    uvs.set(shards.uvs.subarray(2 * v0, 2 * v1), 2 * v);
    for (let i = first; i < end; i++) {
      const base = vo[i]!; // the shard's first vertex, in the set
      const at = v + base - v0; // and in the merged geometry
      for (let k = io[i]!; k < io[i + 1]!; k += 3) {
        const [a, b, c] = [source[k]!, source[k + 1]!, source[k + 2]!];
        if (n[3 * (base + a) + 2] !== 0) {
          index[faces++] = at + a;
          index[faces++] = at + b;
          index[faces++] = at + c;
        } else {
          index[--walls] = at + c;
          index[--walls] = at + b;
          index[--walls] = at + a;
        }
      }
    }
    v += v1 - v0;
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
  geometry.setAttribute('uv', new THREE.BufferAttribute(uvs, 2));
  geometry.setIndex(new THREE.BufferAttribute(index, 1));
  geometry.addGroup(0, faces, FACE_GROUP);
  geometry.addGroup(faces, indices - faces, EDGE_GROUP);
  if (bounds) {
    geometry.boundingBox = bounds.clone();
    geometry.boundingSphere = bounds.getBoundingSphere(new THREE.Sphere());
  } else {
    geometry.computeBoundingBox();
    geometry.computeBoundingSphere();
  }
  return geometry;
}

/**
 * Crack segments (`x0 y0 x1 y1` each, pane frame) as line pairs drawn on
 * both faces, `z` metres from the pane's middle plane.
 */
export function crackGeometry(segments: Float32Array, z: number): THREE.BufferGeometry {
  const count = segments.length / 4;
  const positions = new Float32Array(12 * count);
  for (let s = 0; s < count; s++) {
    const [x0, y0, x1, y1] = [segments[4 * s]!, segments[4 * s + 1]!, segments[4 * s + 2]!, segments[4 * s + 3]!];
    positions.set([x0, y0, z, x1, y1, z, x0, y0, -z, x1, y1, -z], 12 * s);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.computeBoundingSphere();
  return geometry;
}
