// The projectile's push on the pieces a strike frees: the model of the
// simulator's physics (crates/splitter-sim/src/push.rs), for any rapier
// world.
import type { Shards } from '../shards.js';

/** How the projectile pushes the pieces it frees (`RapierGlassOptions`). */
export interface PushModel {
  /** Mass of the projectile, kg (a thrown stone: 0.1). */
  readonly projectileMass: number;
  /** Fraction of its momentum handed to the freed pieces, 0–1 (0.5). */
  readonly pushFraction: number;
  /** Distance from the impact at which a piece's share falls to 1/e of one
   * at the impact, metres (0.1). */
  readonly pushRadius: number;
}

/** One piece's push: an impulse into the pane, N·s, acting at (x, y),
 * pane frame, metres (the piece's point nearest the impact). */
export interface PiecePush {
  readonly impulse: number;
  readonly x: number;
  readonly y: number;
}

/**
 * The push on pieces `pieces` of `shards` from a projectile that hit the
 * pane at (`x`, `y`) (pane frame, metres) at `velocity` m/s (into the
 * pane). Piece i of area Aᵢ at distance dᵢ from the impact gets the share
 * wᵢ / Σw of `pushFraction × projectileMass × velocity`, with wᵢ = Aᵢ
 * exp(−dᵢ / pushRadius), applied at its point nearest the impact; no
 * piece is pushed faster than `velocity`.
 */
export function pushes(shards: Shards, pieces: readonly number[], x: number, y: number, velocity: number, model: PushModel): PiecePush[] {
  const nearest = pieces.map((i) => nearestPoint(shards, i, x, y));
  const weights = pieces.map((i, k) => Math.max(0, shards.area[i]!) * Math.exp(-nearest[k]!.distance / model.pushRadius));
  const total = weights.reduce((sum, w) => sum + w, 0);
  const momentum = model.pushFraction * model.projectileMass * velocity;
  return pieces.map((i, k) => {
    const share = total > 0 ? weights[k]! / total : 0;
    const { x: px, y: py } = nearest[k]!;
    return { impulse: Math.min(momentum * share, shards.mass[i]! * velocity), x: px, y: py };
  });
}

/** Shard `i`'s point nearest (x, y) and its distance, metres: (x, y)
 * itself, at distance 0, inside one of its convex parts. */
export function nearestPoint(shards: Shards, i: number, x: number, y: number): { x: number; y: number; distance: number } {
  let best = { x, y, distance: Infinity };
  for (const { corners } of shards.convexParts(i)) {
    const n = corners.length / 2;
    let inside = n >= 3;
    for (let k = 0; k < n; k++) {
      const [ax, ay] = [corners[2 * k]!, corners[2 * k + 1]!];
      const [bx, by] = [corners[(2 * k + 2) % (2 * n)]!, corners[(2 * k + 3) % (2 * n)]!];
      const [ex, ey] = [bx - ax, by - ay];
      if (ex * (y - ay) - ey * (x - ax) < 0) inside = false; // right of a counter-clockwise edge
      const length2 = ex * ex + ey * ey;
      const t = length2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / length2)) : 0;
      const [cx, cy] = [ax + t * ex, ay + t * ey];
      const distance = Math.hypot(x - cx, y - cy);
      if (distance < best.distance) best = { x: cx, y: cy, distance };
    }
    if (inside) return { x, y, distance: 0 };
  }
  return best;
}
