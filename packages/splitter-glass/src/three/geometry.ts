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
 * along ±z) first, then the side walls.
 */
export function mergedGeometry(shards: Shards, keep: (index: number) => boolean): THREE.BufferGeometry {
  const { vertexOffsets: vo, indexOffsets: io } = shards;
  let vertices = 0;
  let indices = 0;
  for (let i = 0; i < shards.count; i++) {
    if (!keep(i)) continue;
    vertices += vo[i + 1]! - vo[i]!;
    indices += io[i + 1]! - io[i]!;
  }
  const positions = new Float32Array(3 * vertices);
  const normals = new Float32Array(3 * vertices);
  const uvs = new Float32Array(2 * vertices);
  const index = new Uint32Array(indices);
  const n = shards.normals;
  let v = 0;
  let faces = 0;
  let walls = indices; // walls fill the index from the end, then get flipped into order
  for (let i = 0; i < shards.count; i++) {
    if (!keep(i)) continue;
    const [v0, v1] = [vo[i]!, vo[i + 1]!];
    positions.set(shards.positions.subarray(3 * v0, 3 * v1), 3 * v);
    normals.set(n.subarray(3 * v0, 3 * v1), 3 * v);
    uvs.set(shards.uvs.subarray(2 * v0, 2 * v1), 2 * v);
    for (let k = io[i]!; k < io[i + 1]!; k += 3) {
      const [a, b, c] = [shards.indices[k]!, shards.indices[k + 1]!, shards.indices[k + 2]!];
      if (n[3 * (v0 + a) + 2] !== 0) {
        index[faces++] = v + a;
        index[faces++] = v + b;
        index[faces++] = v + c;
      } else {
        index[--walls] = v + c;
        index[--walls] = v + b;
        index[--walls] = v + a;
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
  geometry.computeBoundingBox();
  geometry.computeBoundingSphere();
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
