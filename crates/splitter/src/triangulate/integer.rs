//! Exact tests on the triangulator's integer grid.

use i_triangle::i_overlay::i_float::int::point::IntPoint;

use crate::geometry::Point;

type P = IntPoint<i32>;

/// `p` on the integer grid of `per_metre` steps a metre, rounded to
/// nearest (without calling `round`, which is slow on baseline x86-64).
pub(super) fn quantise(p: Point, per_metre: f64) -> P {
    let nearest = |v: f64| {
        let r = v * per_metre;
        (r + if r >= 0.0 { 0.5 } else { -0.5 }) as i32
    };
    IntPoint::new(nearest(p.x), nearest(p.y))
}

/// Rings up to this many points are tried as star-shaped fans.
const FAN_RING: usize = 16;

/// The fan from the first corner of `ring` whose fan triangles are all
/// strictly counter-clockwise, as indices; `None` when no corner works or
/// the ring is long. Such a fan covers the ring exactly: the ring is
/// star-shaped from that corner.
pub(super) fn star_fan(ring: &[P]) -> Option<Vec<u32>> {
    let n = ring.len();
    if !(3..=FAN_RING).contains(&n) {
        return None;
    }
    let apex = (0..n).find(|&k| {
        (1..n - 1).all(|i| cross(ring[k], ring[(k + i) % n], ring[(k + i + 1) % n]) > 0)
    })?;
    let mut indices = Vec::with_capacity(3 * (n - 2));
    for i in 1..n - 1 {
        indices.extend([apex, (apex + i) % n, (apex + i + 1) % n].map(|v| v as u32));
    }
    Some(indices)
}

/// Twice the signed area of the integer triangle `a b c`, exactly.
///
/// Quantised coordinates are below 2^27 in magnitude (the pane's diagonal is
/// 8·10^7 quanta), so differences fit 28 bits and products 56: `i64` is exact.
fn cross(a: P, b: P, c: P) -> i64 {
    let (abx, aby) = (b.x as i64 - a.x as i64, b.y as i64 - a.y as i64);
    let (acx, acy) = (c.x as i64 - a.x as i64, c.y as i64 - a.y as i64);
    abx * acy - aby * acx
}

/// True when `p` lies in the closed box spanned by `a` and `b`.
fn in_box(p: P, a: P, b: P) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// True when the closed segments `a b` and `c d` share a point.
fn touch(a: P, b: P, c: P, d: P) -> bool {
    let (d1, d2) = (cross(a, b, c), cross(a, b, d));
    let (d3, d4) = (cross(c, d, a), cross(c, d, b));
    if ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)) {
        return true;
    }
    (d1 == 0 && in_box(c, a, b))
        || (d2 == 0 && in_box(d, a, b))
        || (d3 == 0 && in_box(a, c, d))
        || (d4 == 0 && in_box(b, c, d))
}

/// True when the shape (outer ring first, then holes) is valid on the grid:
/// the outer ring counter-clockwise and every hole clockwise, no point
/// repeated, and no two edges touching except neighbours at their shared
/// corner (which must not fold back). Exact; a sweep over x, so
/// O(n log n + pairs that overlap in x).
pub(super) fn shape_is_valid(shape: &[Vec<P>]) -> bool {
    for (k, ring) in shape.iter().enumerate() {
        let n = ring.len();
        if n < 3 {
            return false;
        }
        let area2: i128 = (1..n - 1)
            .map(|i| cross(ring[0], ring[i], ring[i + 1]) as i128)
            .sum();
        if (k == 0) != (area2 > 0) || area2 == 0 {
            return false;
        }
    }
    // Every edge as (left x, right x, ring, index).
    let mut edges: Vec<(i32, i32, usize, usize)> = Vec::new();
    for (k, ring) in shape.iter().enumerate() {
        let n = ring.len();
        for i in 0..n {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            if a == b {
                return false;
            }
            edges.push((a.x.min(b.x), a.x.max(b.x), k, i));
        }
    }
    edges.sort_unstable();
    let end = |k: usize, i: usize| {
        let ring = &shape[k];
        (ring[i], ring[(i + 1) % ring.len()])
    };
    for (e, &(_, right, k, i)) in edges.iter().enumerate() {
        let (a, b) = end(k, i);
        let (low, high) = (a.y.min(b.y), a.y.max(b.y));
        for &(left, _, l, j) in &edges[e + 1..] {
            if left > right {
                break;
            }
            let (c, d) = end(l, j);
            if c.y.max(d.y) < low || c.y.min(d.y) > high {
                continue;
            }
            let n = shape[k].len();
            if k == l && (j + 1) % n == i {
                // c d is just before a b: they share c·d's end `a`.
                if cross(c, a, b) == 0 && !folds_forward(c, a, b) {
                    return false;
                }
            } else if k == l && (i + 1) % n == j {
                if cross(a, b, d) == 0 && !folds_forward(a, b, d) {
                    return false;
                }
            } else if touch(a, b, c, d) {
                return false;
            }
        }
    }
    true
}

/// For collinear `p q r` meeting at `q`: true when `r` goes on past `q`
/// (a straight corner), false when it turns back along `p q` (a spike).
fn folds_forward(p: P, q: P, r: P) -> bool {
    let (ux, uy) = (q.x as i64 - p.x as i64, q.y as i64 - p.y as i64);
    let (vx, vy) = (r.x as i64 - q.x as i64, r.y as i64 - q.y as i64);
    ux * vx + uy * vy > 0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(points: &[(i32, i32)]) -> Vec<IntPoint<i32>> {
        points.iter().map(|&(x, y)| IntPoint::new(x, y)).collect()
    }

    fn simple(ring: &[IntPoint<i32>]) -> bool {
        shape_is_valid(&[ring.to_vec()])
    }

    #[test]
    fn star_shaped_rings_become_fans() {
        // A square with a point on one side: the fan must start at a corner
        // that sees every edge, not at the side point or its neighbours.
        let r = ring(&[(0, 0), (2, 0), (4, 0), (4, 4), (0, 4)]);
        let fan = star_fan(&r).expect("star-shaped");
        assert_eq!(fan.len(), 9);
        let area: i64 = fan
            .chunks(3)
            .map(|t| cross(r[t[0] as usize], r[t[1] as usize], r[t[2] as usize]))
            .sum();
        assert_eq!(area, 32);
        // A clockwise ring, and a non-star ring (a comb), are refused.
        assert!(star_fan(&ring(&[(0, 0), (0, 4), (4, 4), (4, 0)])).is_none());
        let comb = ring(&[
            (0, 0),
            (6, 0),
            (6, 3),
            (5, 3),
            (5, 1),
            (4, 1),
            (4, 3),
            (3, 3),
            (3, 1),
            (2, 1),
            (2, 3),
            (1, 3),
            (1, 1),
            (0, 1),
        ]);
        assert!(star_fan(&comb).is_none());
    }

    #[test]
    fn shapes_with_holes_are_checked_across_rings() {
        let outer = ring(&[(0, 0), (10, 0), (10, 10), (0, 10)]);
        let hole = ring(&[(2, 2), (2, 8), (8, 8), (8, 2)]);
        assert!(shape_is_valid(&[outer.clone(), hole.clone()]));
        // A counter-clockwise hole is refused.
        let mut ccw = hole.clone();
        ccw.reverse();
        assert!(!shape_is_valid(&[outer.clone(), ccw]));
        // A hole touching the outer ring at a point is refused.
        let touching = ring(&[(0, 5), (2, 8), (8, 8), (8, 2)]);
        assert!(!shape_is_valid(&[outer.clone(), touching]));
        // A hole poking out of the outer ring is refused.
        let poking = ring(&[(2, 2), (2, 12), (8, 8), (8, 2)]);
        assert!(!shape_is_valid(&[outer, poking]));
    }

    #[test]
    fn simple_rings_are_recognised() {
        assert!(simple(&ring(&[(0, 0), (4, 0), (4, 4), (0, 4)])));
        // Collinear points on a side are fine.
        assert!(simple(&ring(&[(0, 0), (2, 0), (4, 0), (4, 4), (0, 4)])));
        // Clockwise is not accepted.
        assert!(!simple(&ring(&[(0, 0), (0, 4), (4, 4), (4, 0)])));
        // A bow tie crosses itself.
        assert!(!simple(&ring(&[(0, 0), (4, 4), (4, 0), (0, 4), (-1, 2)])));
        // A ring touching itself at a vertex is not simple.
        assert!(!simple(&ring(&[
            (0, 0),
            (4, 0),
            (2, 2),
            (4, 4),
            (0, 4),
            (2, 2)
        ])));
        // A spike folding back on its own edge.
        assert!(!simple(&ring(&[(0, 0), (4, 0), (2, 0), (2, 3)])));
    }
}
