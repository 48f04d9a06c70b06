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
  /** The front face alone (made on demand, see `shardParts`). */
  front?: ShardParts;
}

/** Vertex data and triangles of a shard, or of its front face alone. */
export interface ShardParts {
  positions: Float32Array;
  normals: Float32Array;
  uvs: Float32Array;
  faces: Uint32Array;
  edges: Uint32Array;
}

/**
 * Above this many pieces the pane and the falling dice are drawn from each
 * piece's front face only (the materials are double-sided): a diced
 * tempered pane has ~44 000 pieces and 1.6 M vertices as solids, ~0.8 s a
 * frame in software GL; its front faces are a sixth of that.
 */
export const LITE_ABOVE = 5000;

/** The shard's parts: the whole solid, or (lite) its front face alone. */
export function shardParts(s: SplitShard, lite: boolean): ShardParts {
  if (!lite) return { positions: s.mesh.positions, normals: s.mesh.normals, uvs: s.mesh.uvs, faces: s.faces, edges: s.edges };
  s.front ??= frontFace(s);
  return s.front;
}

function frontFace(s: SplitShard): ShardParts {
  const { positions: p, normals: n, uvs: uv } = s.mesh;
  const map = new Int32Array(p.length / 3).fill(-1);
  const tri: number[] = [];
  let used = 0;
  for (let k = 0; k + 2 < s.faces.length; k += 3) {
    if (p[3 * s.faces[k] + 2] <= 0) continue; // back face
    for (let j = 0; j < 3; j++) {
      const v = s.faces[k + j];
      if (map[v] < 0) map[v] = used++;
      tri.push(map[v]);
    }
  }
  const positions = new Float32Array(3 * used);
  const normals = new Float32Array(3 * used);
  const uvs = new Float32Array(2 * used);
  for (let v = 0; v < map.length; v++) {
    const m = map[v];
    if (m < 0) continue;
    positions.set(p.subarray(3 * v, 3 * v + 3), 3 * m);
    normals.set(n.subarray(3 * v, 3 * v + 3), 3 * m);
    uvs.set(uv.subarray(2 * v, 2 * v + 2), 2 * m);
  }
  return { positions, normals, uvs, faces: Uint32Array.from(tri), edges: new Uint32Array(0) };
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

/** The outline side a wall triangle stands on: its two distinct (x, y) points, as a key. */
function wallKey(p: Float32Array, a: number, b: number, c: number): string {
  const pts: [number, number][] = [];
  for (const v of [a, b, c]) {
    const x = p[3 * v];
    const y = p[3 * v + 1];
    if (!pts.some(([u, w]) => u === x && w === y)) pts.push([x, y]);
  }
  pts.sort((u, w) => u[0] - w[0] || u[1] - w[1]);
  return pts.flat().join(',');
}

/**
 * The wall triangles of each shard that stand on a side shared with another
 * of `shards` (a crack between two pieces in place: hidden inside the
 * glass, its look is the crack's), as a set of triangle starts per shard.
 */
function sharedWalls(parts: readonly ShardParts[]): Set<number>[] {
  const owners = new Map<string, number>();
  const shared = new Set<string>();
  const keys = parts.map((s, i) => {
    const k: string[] = [];
    for (let t = 0; t + 2 < s.edges.length; t += 3) {
      const key = wallKey(s.positions, s.edges[t], s.edges[t + 1], s.edges[t + 2]);
      k.push(key);
      const o = owners.get(key);
      if (o === undefined) owners.set(key, i);
      else if (o !== i) shared.add(key);
    }
    return k;
  });
  return keys.map((k) => {
    const hidden = new Set<number>();
    k.forEach((key, t) => {
      if (shared.has(key)) hidden.add(3 * t);
    });
    return hidden;
  });
}

/**
 * Merges shards into one geometry with a face group and an edge group
 * (lite: front faces only, no edges). `hideShared`: leave out the walls
 * between two of these shards (the pane in place: only the walls on holes
 * and the frame show).
 */
export function mergeShards(shards: readonly SplitShard[], lite = false, hideShared = false): THREE.BufferGeometry {
  const parts = shards.map((s) => shardParts(s, lite));
  const hidden = hideShared && !lite ? sharedWalls(parts) : null;
  let vertices = 0;
  let faceCount = 0;
  let edgeCount = 0;
  parts.forEach((s, i) => {
    vertices += s.positions.length / 3;
    faceCount += s.faces.length;
    edgeCount += s.edges.length - 3 * (hidden?.[i].size ?? 0);
  });
  const positions = new Float32Array(3 * vertices);
  const normals = new Float32Array(3 * vertices);
  const uvs = new Float32Array(2 * vertices);
  const index = new Uint32Array(faceCount + edgeCount);
  let v = 0;
  let fi = 0;
  let ei = faceCount;
  parts.forEach((s, i) => {
    const count = s.positions.length / 3;
    positions.set(s.positions, 3 * v);
    normals.set(s.normals, 3 * v);
    uvs.set(s.uvs.subarray(0, 2 * count), 2 * v);
    const { faces, edges } = s;
    const skip = hidden?.[i];
    for (let k = 0; k < faces.length; k++) index[fi++] = faces[k] + v;
    for (let t = 0; t + 2 < edges.length; t += 3) {
      if (skip?.has(t)) continue;
      index[ei++] = edges[t] + v;
      index[ei++] = edges[t + 1] + v;
      index[ei++] = edges[t + 2] + v;
    }
    v += count;
  });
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
