//! Validating an outline: a simple polygon with well-separated vertices.
//!
//! Every crossing and touching test is exact ([`orient`]); distances are
//! plain `f64`. Pairs of edges are found by a sort-and-sweep on their
//! boxes (grown by the tolerance) along x, so a round outline of 4096
//! vertices tests a few pairs per edge rather than all 8 million.

use super::error::OutlineError;
use crate::geometry::{closest_on_segment, orient, Point};

/// Checks that `points` (finite, at least 3, no two consecutive equal) form
/// a simple polygon with every vertex at least `tolerance` metres from
/// every edge it is not on (so also from every other vertex). `origin[i]`
/// is vertex `i`'s index in the caller's input, used in the errors.
pub(super) fn check_simple(
    points: &[Point],
    origin: &[usize],
    tolerance: f64,
) -> Result<(), OutlineError> {
    let n = points.len();
    let edge = |i: usize| (points[i], points[(i + 1) % n]);
    // Too short an edge: its two vertices are one point.
    for i in 0..n {
        let (a, b) = edge(i);
        let d = a.distance(b);
        if d < tolerance {
            return Err(OutlineError::TooClose {
                vertex: origin[(i + 1) % n],
                edge: origin[i],
                distance: d,
                tolerance,
            });
        }
    }
    let mut order: Vec<(f64, f64, f64, f64, usize)> = (0..n)
        .map(|i| {
            let (a, b) = edge(i);
            (
                a.x.min(b.x) - tolerance,
                a.x.max(b.x) + tolerance,
                a.y.min(b.y) - tolerance,
                a.y.max(b.y) + tolerance,
                i,
            )
        })
        .collect();
    order.sort_by(|p, q| p.0.total_cmp(&q.0).then(p.4.cmp(&q.4)));
    for (k, &(_, x1, y0, y1, i)) in order.iter().enumerate() {
        for &(u0, _, v0, v1, j) in &order[k + 1..] {
            if u0 > x1 {
                break;
            }
            if v0 > y1 || y0 > v1 {
                continue;
            }
            check_pair(points, origin, tolerance, i.min(j), i.max(j))?;
        }
    }
    Ok(())
}

/// Checks edges `i < j` against each other.
fn check_pair(
    points: &[Point],
    origin: &[usize],
    tolerance: f64,
    i: usize,
    j: usize,
) -> Result<(), OutlineError> {
    let n = points.len();
    let (a, b) = (points[i], points[(i + 1) % n]);
    let (c, d) = (points[j], points[(j + 1) % n]);
    let crossing = Err(OutlineError::SelfIntersecting {
        first: origin[i],
        second: origin[j],
    });
    let near = |vertex: usize, edge: usize, p: Point, (u, v): (Point, Point)| {
        let distance = closest_on_segment(u, v, p).1;
        if distance < tolerance {
            Err(OutlineError::TooClose {
                vertex: origin[vertex],
                edge: origin[edge],
                distance,
                tolerance,
            })
        } else {
            Ok(())
        }
    };
    if j == i + 1 || (i == 0 && j == n - 1) {
        // Adjacent: they share one vertex. They overlap when the other two
        // ends lie on one line with it, folding back; otherwise each far
        // end must keep the tolerance from the other edge.
        let (shared, before, after, first, second) = if j == i + 1 {
            (b, a, d, i, j)
        } else {
            (a, c, b, j, i)
        };
        if orient(before, shared, after) == 0.0 && (before - shared).dot(after - shared) > 0.0 {
            return crossing;
        }
        near(first, second, before, (shared, after))?;
        return near((second + 1) % n, first, after, (before, shared));
    }
    if closed_segments_meet(a, b, c, d) {
        return crossing;
    }
    near(i, j, a, (c, d))?;
    near((i + 1) % n, j, b, (c, d))?;
    near(j, i, c, (a, b))?;
    near((j + 1) % n, i, d, (a, b))
}

/// True when the closed segments `a b` and `c d` share any point (exact):
/// a crossing, a touch, or a collinear overlap.
fn closed_segments_meet(a: Point, b: Point, c: Point, d: Point) -> bool {
    let s = |v: f64| (v > 0.0) as i8 - (v < 0.0) as i8;
    let (o1, o2) = (s(orient(a, b, c)), s(orient(a, b, d)));
    let (o3, o4) = (s(orient(c, d, a)), s(orient(c, d, b)));
    if o1 == 0 && o2 == 0 {
        // Collinear: they meet when their extents along the line overlap.
        let key = |p: Point| if a.x != b.x { p.x } else { p.y };
        let (lo, hi) = (key(a).min(key(b)), key(a).max(key(b)));
        let (u, v) = (key(c).min(key(d)), key(c).max(key(d)));
        return u <= hi && lo <= v;
    }
    o1 * o2 <= 0 && o3 * o4 <= 0
}
