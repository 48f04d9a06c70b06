// Which fragment each crack segment belongs to. A segment between two
// fragments is an edge of both; a dead-end crack has the same fragment on
// both sides and must move with that fragment when it falls. We probe a
// point just left and just right of each segment's midpoint and locate it in
// the fragments' front-face triangles (a uniform grid keeps it fast).

import type { SplitShard } from './shardGeometry';

/** Side probe distance (m): far above float32 noise, below any real shard. */
const PROBE = 1e-5;

class TriangleGrid {
  private readonly cells: number[][];
  private readonly n: number;
  private readonly sx: number;
  private readonly sy: number;
  /** x0,y0,x1,y1,x2,y2 per triangle. */
  private readonly tri: Float64Array;
  private readonly owner: Int32Array;

  constructor(shards: readonly SplitShard[], width: number, height: number) {
    let count = 0;
    for (const s of shards) count += s.faces.length / 3;
    this.tri = new Float64Array(6 * count);
    this.owner = new Int32Array(count);
    let t = 0;
    shards.forEach((s, fragment) => {
      const p = s.mesh.positions;
      for (let k = 0; k + 2 < s.faces.length; k += 3) {
        const a = s.faces[k];
        if (p[3 * a + 2] < 0) continue; // back face: the front one covers it
        for (let j = 0; j < 3; j++) {
          const v = s.faces[k + j];
          this.tri[6 * t + 2 * j] = p[3 * v];
          this.tri[6 * t + 2 * j + 1] = p[3 * v + 1];
        }
        this.owner[t] = fragment;
        t++;
      }
    });
    this.n = Math.max(4, Math.min(256, Math.ceil(Math.sqrt(t / 2))));
    this.sx = this.n / width;
    this.sy = this.n / height;
    this.cells = Array.from({ length: this.n * this.n }, () => []);
    for (let i = 0; i < t; i++) {
      const o = 6 * i;
      const xs = [this.tri[o], this.tri[o + 2], this.tri[o + 4]];
      const ys = [this.tri[o + 1], this.tri[o + 3], this.tri[o + 5]];
      const c0 = this.cellX(Math.min(...xs));
      const c1 = this.cellX(Math.max(...xs));
      const r0 = this.cellY(Math.min(...ys));
      const r1 = this.cellY(Math.max(...ys));
      for (let r = r0; r <= r1; r++) for (let c = c0; c <= c1; c++) this.cells[r * this.n + c].push(i);
    }
  }

  private cellX(x: number): number {
    return Math.min(this.n - 1, Math.max(0, Math.floor(x * this.sx)));
  }

  private cellY(y: number): number {
    return Math.min(this.n - 1, Math.max(0, Math.floor(y * this.sy)));
  }

  /** Fragment index whose front face contains (x, y), or −1. */
  locate(x: number, y: number): number {
    const cell = this.cells[this.cellY(y) * this.n + this.cellX(x)];
    const tr = this.tri;
    for (const i of cell) {
      const o = 6 * i;
      const ax = tr[o], ay = tr[o + 1], bx = tr[o + 2], by = tr[o + 3], cx = tr[o + 4], cy = tr[o + 5];
      const d1 = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
      const d2 = (cx - bx) * (y - by) - (cy - by) * (x - bx);
      const d3 = (ax - cx) * (y - cy) - (ay - cy) * (x - cx);
      const neg = d1 < 0 || d2 < 0 || d3 < 0;
      const pos = d1 > 0 || d2 > 0 || d3 > 0;
      if (!(neg && pos)) return this.owner[i];
    }
    return -1;
  }
}

/**
 * The fragments on either side of every crack segment: 2 fragment indices
 * per segment (−1 when a probe falls off every fragment).
 */
export function crackOwners(
  cracks: Float32Array,
  shards: readonly SplitShard[],
  width: number,
  height: number,
): Int32Array {
  const segments = Math.floor(cracks.length / 4);
  const owners = new Int32Array(2 * segments);
  if (segments === 0) return owners;
  const grid = new TriangleGrid(shards, width, height);
  for (let s = 0; s < segments; s++) {
    const x0 = cracks[4 * s], y0 = cracks[4 * s + 1], x1 = cracks[4 * s + 2], y1 = cracks[4 * s + 3];
    const dx = x1 - x0;
    const dy = y1 - y0;
    const len = Math.hypot(dx, dy) || 1;
    const nx = (-dy / len) * PROBE;
    const ny = (dx / len) * PROBE;
    const mx = (x0 + x1) / 2;
    const my = (y0 + y1) / 2;
    owners[2 * s] = grid.locate(mx + nx, my + ny);
    owners[2 * s + 1] = grid.locate(mx - nx, my - ny);
  }
  return owners;
}

/**
 * Line positions (xyz pairs, pane frame at depth z) of the segments picked
 * by `keep(left, right)`.
 */
export function crackLines(
  cracks: Float32Array,
  owners: Int32Array,
  z: number,
  keep: (left: number, right: number) => boolean,
): Float32Array {
  const segments = owners.length / 2;
  const out: number[] = [];
  for (let s = 0; s < segments; s++) {
    if (!keep(owners[2 * s], owners[2 * s + 1])) continue;
    out.push(cracks[4 * s], cracks[4 * s + 1], z, cracks[4 * s + 2], cracks[4 * s + 3], z);
  }
  return Float32Array.from(out);
}
