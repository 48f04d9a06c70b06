// Keeps the walker out of the room's boxes: the body is a vertical cylinder
// (a circle in the floor plane, from the feet to the head), the boxes are
// axis-aligned. Boxes below the knees (the floor) or above the head (the
// ceiling) do not block.

export interface Aabb {
  min: [number, number, number];
  max: [number, number, number];
}

export interface Body {
  radius: number;
  /** Height above the feet that a box must reach to block (a step). */
  step: number;
  height: number;
}

/** Pushes (x, z) out of every blocking box; returns the corrected position. */
export function resolve(
  boxes: readonly Aabb[],
  body: Body,
  feetY: number,
  x: number,
  z: number,
): [number, number] {
  for (let pass = 0; pass < 4; pass++) {
    let moved = false;
    for (const b of boxes) {
      if (b.max[1] <= feetY + body.step || b.min[1] >= feetY + body.height) continue;
      const cx = Math.min(Math.max(x, b.min[0]), b.max[0]);
      const cz = Math.min(Math.max(z, b.min[2]), b.max[2]);
      const dx = x - cx;
      const dz = z - cz;
      const d2 = dx * dx + dz * dz;
      if (d2 >= body.radius * body.radius) continue;
      if (d2 > 1e-12) {
        const d = Math.sqrt(d2);
        x = cx + (dx / d) * body.radius;
        z = cz + (dz / d) * body.radius;
      } else {
        // Centre inside the box: leave by the nearest side.
        const exits = [
          [x - b.min[0] + body.radius, -1, 0],
          [b.max[0] - x + body.radius, 1, 0],
          [z - b.min[2] + body.radius, 0, -1],
          [b.max[2] - z + body.radius, 0, 1],
        ].sort((p, q) => p[0] - q[0]);
        const [dist, sx, sz] = exits[0];
        x += sx * dist;
        z += sz * dist;
      }
      moved = true;
    }
    if (!moved) break;
  }
  return [x, z];
}

/**
 * Distance along a ray (origin o, unit direction d) to the first box it
 * enters, or Infinity.
 */
export function rayDistance(
  boxes: readonly Aabb[],
  o: [number, number, number],
  d: [number, number, number],
): number {
  let best = Infinity;
  for (const b of boxes) {
    let t0 = 0;
    let t1 = Infinity;
    for (let a = 0; a < 3; a++) {
      if (Math.abs(d[a]) < 1e-12) {
        if (o[a] < b.min[a] || o[a] > b.max[a]) {
          t0 = Infinity;
          break;
        }
        continue;
      }
      let ta = (b.min[a] - o[a]) / d[a];
      let tb = (b.max[a] - o[a]) / d[a];
      if (ta > tb) [ta, tb] = [tb, ta];
      t0 = Math.max(t0, ta);
      t1 = Math.min(t1, tb);
    }
    if (t0 <= t1 && t0 < best) best = t0;
  }
  return best;
}
