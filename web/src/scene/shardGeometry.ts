// Shard solids as three.js geometry. Each solid is split into two groups:
// the faces (front and back, normal along ±z) and the side walls (the
// broken edges), which get a brighter, greenish material like real glass.

import * as THREE from 'three';
import type { FragmentMesh } from '../engine';

export const FACE_GROUP = 0;
export const EDGE_GROUP = 1;

/** A fragment's triangles sorted into faces and edges (vertex indices). */
export interface SplitShard {
  mesh: FragmentMesh;
  faces: Uint32Array;
  edges: Uint32Array;
}

export function splitShard(mesh: FragmentMesh): SplitShard {
  const { indices, normals } = mesh;
  const n = indices.length - (indices.length % 3);
  const faces = new Uint32Array(n);
  const edges = new Uint32Array(n);
  let f = 0;
  let e = 0;
  for (let t = 0; t < n; t += 3) {
    const a = indices[t];
    const b = indices[t + 1];
    const c = indices[t + 2];
    const nz = Math.abs(normals[3 * a + 2]) + Math.abs(normals[3 * b + 2]) + Math.abs(normals[3 * c + 2]);
    if (nz > 1.5) {
      faces[f++] = a;
      faces[f++] = b;
      faces[f++] = c;
    } else {
      edges[e++] = a;
      edges[e++] = b;
      edges[e++] = c;
    }
  }
  return { mesh, faces: faces.slice(0, f), edges: edges.slice(0, e) };
}

/** Merges shards into one geometry with a face group and an edge group. */
export function mergeShards(shards: readonly SplitShard[]): THREE.BufferGeometry {
  let vertices = 0;
  let faceCount = 0;
  let edgeCount = 0;
  for (const s of shards) {
    vertices += s.mesh.positions.length / 3;
    faceCount += s.faces.length;
    edgeCount += s.edges.length;
  }
  const positions = new Float32Array(3 * vertices);
  const normals = new Float32Array(3 * vertices);
  const uvs = new Float32Array(2 * vertices);
  const index = new Uint32Array(faceCount + edgeCount);
  let v = 0;
  let fi = 0;
  let ei = faceCount;
  for (const s of shards) {
    positions.set(s.mesh.positions, 3 * v);
    normals.set(s.mesh.normals, 3 * v);
    uvs.set(s.mesh.uvs.subarray(0, 2 * (s.mesh.positions.length / 3)), 2 * v);
    const { faces, edges } = s;
    for (let k = 0; k < faces.length; k++) index[fi++] = faces[k] + v;
    for (let k = 0; k < edges.length; k++) index[ei++] = edges[k] + v;
    v += s.mesh.positions.length / 3;
  }
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geo.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
  geo.setAttribute('uv', new THREE.BufferAttribute(uvs, 2));
  geo.setIndex(new THREE.BufferAttribute(index, 1));
  geo.addGroup(0, faceCount, FACE_GROUP);
  geo.addGroup(faceCount, edgeCount, EDGE_GROUP);
  geo.computeBoundingBox();
  geo.computeBoundingSphere();
  return geo;
}
