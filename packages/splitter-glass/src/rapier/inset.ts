// Convex parts drawn in a little before they become colliders.

/**
 * The convex ring `corners` (x y per corner, counter-clockwise, metres)
 * with every edge moved `inset` metres inwards (each corner along its
 * bisector); where that would move a corner more than `reach` metres or
 * turn an edge around (a part thinner than twice the inset, a sharp
 * corner), the ring scaled about its centre instead, by as much as keeps
 * it at least half its size. Corners closer than 1e-9 m to the previous
 * one are dropped first. The result lies inside the ring.
 *
 * Why: the pieces of a broken pane start exactly touching each other and
 * the held glass; colliders drawn in by a fraction of a millimetre leave
 * them a gap, so the solver does not see contacts between pieces that
 * are only parting.
 */
export function insetRing(corners: ArrayLike<number>, inset: number, reach: number): Float64Array {
  const xs: number[] = [];
  const ys: number[] = [];
  for (let k = 0; k + 1 < corners.length; k += 2) {
    const [x, y] = [corners[k]!, corners[k + 1]!];
    const n = xs.length;
    if (n > 0 && Math.hypot(x - xs[n - 1]!, y - ys[n - 1]!) <= 1e-9) continue;
    xs.push(x);
    ys.push(y);
  }
  while (xs.length > 1 && Math.hypot(xs[0]! - xs[xs.length - 1]!, ys[0]! - ys[ys.length - 1]!) <= 1e-9) {
    xs.pop();
    ys.pop();
  }
  const n = xs.length;
  const out = new Float64Array(2 * n);
  let valid = inset > 0 && n >= 3;
  for (let i = 0; i < n && valid; i++) {
    const [px, py] = [xs[(i + n - 1) % n]!, ys[(i + n - 1) % n]!];
    const [x, y] = [xs[i]!, ys[i]!];
    const [qx, qy] = [xs[(i + 1) % n]!, ys[(i + 1) % n]!];
    const [l1, l2] = [Math.hypot(x - px, y - py), Math.hypot(qx - x, qy - y)];
    // Inward (left) normals of the two edges; the offset lines meet at
    // corner + inset (n1 + n2) / (1 + n1 · n2).
    const [n1x, n1y] = [-(y - py) / l1, (x - px) / l1];
    const [n2x, n2y] = [-(qy - y) / l2, (qx - x) / l2];
    const denominator = 1 + n1x * n2x + n1y * n2y;
    const [mx, my] = [(inset * (n1x + n2x)) / denominator, (inset * (n1y + n2y)) / denominator];
    valid = denominator > 0 && Math.hypot(mx, my) <= reach;
    out[2 * i] = x + mx;
    out[2 * i + 1] = y + my;
  }
  // No edge turned around (it would, on a part thinner than twice the inset).
  for (let i = 0; i < n && valid; i++) {
    const j = (i + 1) % n;
    const along = (out[2 * j]! - out[2 * i]!) * (xs[j]! - xs[i]!) + (out[2 * j + 1]! - out[2 * i + 1]!) * (ys[j]! - ys[i]!);
    valid = along > 0;
  }
  if (valid) return out;
  // Scaled about the mean of the corners (inside a convex ring), so that
  // its nearest edge line moves in by `inset`, at most to half size.
  const cx = xs.reduce((s, v) => s + v, 0) / n;
  const cy = ys.reduce((s, v) => s + v, 0) / n;
  let nearest = Infinity;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const length = Math.hypot(xs[j]! - xs[i]!, ys[j]! - ys[i]!);
    if (length > 0) nearest = Math.min(nearest, ((xs[j]! - xs[i]!) * (cy - ys[i]!) - (ys[j]! - ys[i]!) * (cx - xs[i]!)) / length);
  }
  const scale = nearest > 0 && Number.isFinite(nearest) ? Math.max(0.5, 1 - inset / nearest) : 1;
  for (let i = 0; i < n; i++) {
    out[2 * i] = cx + (xs[i]! - cx) * scale;
    out[2 * i + 1] = cy + (ys[i]! - cy) * scale;
  }
  return out;
}
