// One shard of a `Shards` set as a three.js geometry of its own.
import * as THREE from 'three';
import type { Shards } from '../shards.js';
import { EDGE_GROUP, FACE_GROUP } from '../three/geometry.js';

/** Shard `index` of `shards` as an indexed geometry in the pane frame
 * (metres), copied out: `position`, `normal`, `uv`, and the groups of
 * `mergedGeometry` (faces, then the side walls). */
export function shardGeometry(shards: Shards, index: number): THREE.BufferGeometry {
  const { positions, normals, uvs, indices } = shards.mesh(index);
  const order = new Uint32Array(indices.length);
  let faces = 0;
  let walls = indices.length;
  for (let k = 0; k < indices.length; k += 3) {
    const [a, b, c] = [indices[k]!, indices[k + 1]!, indices[k + 2]!];
    if (normals[3 * a + 2] !== 0) order.set([a, b, c], (faces += 3) - 3);
    else order.set([a, b, c], (walls -= 3));
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions.slice(), 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(normals.slice(), 3));
  geometry.setAttribute('uv', new THREE.BufferAttribute(uvs.slice(), 2));
  geometry.setIndex(new THREE.BufferAttribute(order, 1));
  geometry.addGroup(0, faces, FACE_GROUP);
  geometry.addGroup(faces, indices.length - faces, EDGE_GROUP);
  geometry.computeBoundingSphere();
  return geometry;
}
