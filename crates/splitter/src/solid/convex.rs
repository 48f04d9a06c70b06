//! A fragment's triangles merged into convex parts (Hertel–Mehlhorn).
//!
//! Start with every triangle as its own part. For each diagonal (an edge
//! shared by two triangles, found by its two vertex indices), in triangle
//! order: if the two parts on either side are still different and their
//! union is convex, merge them. The union of two convex polygons across a
//! shared edge is simple, and only the two ends of that edge change their
//! angle, so the union is convex exactly when both ends still turn left
//! (or go straight on), which [`orient`] decides exactly. The result has at
//! most four times as many parts as the fewest possible, and each part is
//! a union of whole triangles, so the parts tile the triangles.

use crate::geometry::{orient, Point};
use crate::triangulate::Triangles;

/// The triangles' convex parts: counter-clockwise rings of corner
/// positions (not closed), every corner turning left or going straight on.
/// Together the parts cover exactly the triangles with positive area;
/// their interiors are disjoint. Degenerate triangles (zero or negative
/// area) are left out.
pub fn convex_parts(triangles: &Triangles) -> Vec<Vec<Point>> {
    let vertex = |i: u32| triangles.vertices[i as usize];
    // Each part as a cycle of vertex indices; `owner[t]` = part of triangle t.
    let mut parts: Vec<Option<Vec<u32>>> = Vec::with_capacity(triangles.len());
    for t in triangles.indices.chunks_exact(3) {
        let positive = orient(vertex(t[0]), vertex(t[1]), vertex(t[2])) > 0.0;
        parts.push(positive.then(|| t.to_vec()));
    }
    let mut owner: Vec<usize> = (0..parts.len()).collect();
    for (a, b) in diagonals(triangles, &parts) {
        let (pa, pb) = (find(&mut owner, a), find(&mut owner, b));
        if pa == pb {
            continue;
        }
        let (Some(p), Some(q)) = (&parts[pa], &parts[pb]) else {
            continue;
        };
        if let Some(merged) = merge(p, q, &vertex) {
            parts[pa] = Some(merged);
            parts[pb] = None;
            owner[pb] = pa;
        }
    }
    parts
        .into_iter()
        .flatten()
        .map(|cycle| cycle.into_iter().map(vertex).collect())
        .collect()
}

/// The pairs of positive triangles that share an edge (the same two vertex
/// indices, in opposite directions), in the order of the first triangle.
///
/// Sorted by stable counting sorts (radix, least significant key first),
/// not by `sort_unstable`: the keys are small indices, and each comparison
/// sort's monomorphic code costs the wasm module kilobytes. The order is
/// the same: the keys are distinct.
fn diagonals(triangles: &Triangles, parts: &[Option<Vec<u32>>]) -> Vec<(usize, usize)> {
    // (lower index, higher index, triangle), pushed in triangle order and
    // sorted by (lower, higher), triangle order kept: twins are neighbours.
    let mut edges: Vec<(u32, u32, usize)> = Vec::with_capacity(triangles.indices.len());
    for (t, tri) in triangles.indices.chunks_exact(3).enumerate() {
        if parts[t].is_none() {
            continue;
        }
        for k in 0..3 {
            let (u, v) = (tri[k], tri[(k + 1) % 3]);
            edges.push((u.min(v), u.max(v), t));
        }
    }
    let vertices = triangles.vertices.len();
    let edges = counting_sort(&edges, vertices, |e| e.1 as usize);
    let edges = counting_sort(&edges, vertices, |e| e.0 as usize);
    let pairs: Vec<(usize, usize)> = edges
        .windows(2)
        .filter(|w| (w[0].0, w[0].1) == (w[1].0, w[1].1) && w[0].2 != w[1].2)
        .map(|w| (w[0].2.min(w[1].2), w[0].2.max(w[1].2)))
        .collect();
    let count = parts.len();
    let pairs = counting_sort(&pairs, count, |p| p.1);
    let mut pairs = counting_sort(&pairs, count, |p| p.0);
    pairs.dedup();
    pairs
}

/// `items` in the order of `key` (each below `buckets`), items of equal
/// keys in their order in `items`.
fn counting_sort<T: Copy>(items: &[T], buckets: usize, key: impl Fn(&T) -> usize) -> Vec<T> {
    let mut start = vec![0usize; buckets + 1];
    for item in items {
        start[key(item) + 1] += 1;
    }
    for b in 0..buckets {
        start[b + 1] += start[b];
    }
    let mut sorted = items.to_vec();
    for item in items {
        let at = &mut start[key(item)];
        sorted[*at] = *item;
        *at += 1;
    }
    sorted
}

/// The root of `i`'s set, halving the path on the way.
fn find(owner: &mut [usize], mut i: usize) -> usize {
    while owner[i] != i {
        owner[i] = owner[owner[i]];
        i = owner[i];
    }
    i
}

/// The union of the convex counter-clockwise cycles `p` and `q` across the
/// edge they share (`u → v` in `p`, `v → u` in `q`), when it is convex;
/// `None` when it is not, or when they share no such edge.
fn merge(p: &[u32], q: &[u32], vertex: &impl Fn(u32) -> Point) -> Option<Vec<u32>> {
    let (n, m) = (p.len(), q.len());
    // i: position of u in p with p[i + 1] = v; j: position of v in q with q[j + 1] = u.
    let (i, j) = (0..n).find_map(|i| {
        let (u, v) = (p[i], p[(i + 1) % n]);
        (0..m)
            .find(|&j| q[j] == v && q[(j + 1) % m] == u)
            .map(|j| (i, j))
    })?;
    let at = |c: &[u32], k: usize| vertex(c[k % c.len()]);
    // At u: from p's vertex before u to q's vertex after u.
    let u_turns = turns_left_or_straight(at(p, i + n - 1), at(p, i), at(q, j + 2));
    // At v: from q's vertex before v to p's vertex after v.
    let v_turns = turns_left_or_straight(at(q, j + m - 1), at(p, i + 1), at(p, i + 2));
    if !(u_turns && v_turns) {
        return None;
    }
    // v, then p onwards back to u, then q from after u to before v.
    let mut merged = Vec::with_capacity(n + m - 2);
    merged.extend((1..=n).map(|k| p[(i + k) % n]));
    merged.extend((2..m).map(|k| q[(j + k) % m]));
    Some(merged)
}

/// True when the path `a → b → c` turns left, or goes straight on through
/// `b` (collinear with `b` between `a` and `c`, by exact comparisons).
fn turns_left_or_straight(a: Point, b: Point, c: Point) -> bool {
    let o = orient(a, b, c);
    if o != 0.0 {
        return o > 0.0;
    }
    let between = |a: f64, b: f64, c: f64| (a <= b && b <= c) || (a >= b && b >= c);
    a != b && b != c && between(a.x, b.x, c.x) && between(a.y, b.y, c.y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(vertices: &[(f64, f64)], indices: &[u32]) -> Triangles {
        Triangles {
            vertices: vertices.iter().map(|&(x, y)| Point::new(x, y)).collect(),
            indices: indices.to_vec(),
        }
    }

    /// `diagonals` as it was, by `sort_unstable`: what the counting sorts
    /// must reproduce.
    fn diagonals_by_comparison(
        triangles: &Triangles,
        parts: &[Option<Vec<u32>>],
    ) -> Vec<(usize, usize)> {
        let mut edges = Vec::new();
        for (t, tri) in triangles.indices.chunks_exact(3).enumerate() {
            if parts[t].is_some() {
                for k in 0..3 {
                    let (u, v) = (tri[k], tri[(k + 1) % 3]);
                    edges.push((u.min(v), u.max(v), t));
                }
            }
        }
        edges.sort_unstable();
        let mut pairs: Vec<(usize, usize)> = edges
            .windows(2)
            .filter(|w| (w[0].0, w[0].1) == (w[1].0, w[1].1) && w[0].2 != w[1].2)
            .map(|w| (w[0].2.min(w[1].2), w[0].2.max(w[1].2)))
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        pairs
    }

    #[test]
    fn diagonals_by_counting_sort_equal_those_by_comparison() {
        use crate::solid::reference_fractures::reference_fractures;
        let (mut shared, mut holes) = (0, false);
        for (_, fracture) in reference_fractures() {
            for fragment in fracture.fragments() {
                holes |= !fragment.holes.is_empty();
                let t = &fragment.triangles;
                let vertex = |i: u32| t.vertices[i as usize];
                let parts: Vec<Option<Vec<u32>>> = t
                    .indices
                    .chunks_exact(3)
                    .map(|c| {
                        (orient(vertex(c[0]), vertex(c[1]), vertex(c[2])) > 0.0).then(|| c.to_vec())
                    })
                    .collect();
                let expected = diagonals_by_comparison(t, &parts);
                shared += expected.len();
                assert_eq!(diagonals(t, &parts), expected);
            }
        }
        assert!(shared > 1000 && holes, "too few diagonals or no holes");
        // A degenerate triangle is no part, and an edge of three triangles
        // pairs neighbours only, as before.
        let fan = mesh(
            &[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (2.0, 0.0)],
            &[0, 1, 2, 0, 2, 3, 1, 0, 2, 0, 1, 4],
        );
        let parts: Vec<Option<Vec<u32>>> = fan
            .indices
            .chunks_exact(3)
            .map(|c| {
                let p = |i: u32| fan.vertices[i as usize];
                (orient(p(c[0]), p(c[1]), p(c[2])) > 0.0).then(|| c.to_vec())
            })
            .collect();
        assert_eq!(
            diagonals(&fan, &parts),
            diagonals_by_comparison(&fan, &parts)
        );
    }

    #[test]
    fn a_square_of_two_triangles_is_one_part() {
        let t = mesh(
            &[(0., 0.), (1., 0.), (1., 1.), (0., 1.)],
            &[0, 1, 2, 0, 2, 3],
        );
        let parts = convex_parts(&t);
        assert_eq!(parts.len(), 1);
        assert_eq!(parts[0].len(), 4);
    }

    #[test]
    fn an_l_shape_stays_in_two_parts() {
        // An L: the reflex corner at (1, 1) keeps it from being one part.
        let t = mesh(
            &[(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)],
            &[0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5],
        );
        let parts = convex_parts(&t);
        assert_eq!(parts.len(), 2);
        let area: f64 = parts.iter().map(|r| crate::geometry::ring_area(r)).sum();
        assert_eq!(area, 3.0);
    }

    #[test]
    fn a_collinear_corner_counts_as_straight_not_a_spike() {
        let p = Point::new;
        assert!(turns_left_or_straight(p(0., 0.), p(1., 0.), p(2., 0.)));
        assert!(!turns_left_or_straight(p(0., 0.), p(2., 0.), p(1., 0.)));
        assert!(!turns_left_or_straight(p(0., 0.), p(1., 0.), p(1., -1.)));
    }

    #[test]
    fn degenerate_triangles_are_left_out() {
        let t = mesh(
            &[(0., 0.), (1., 0.), (2., 0.), (0., 1.)],
            &[0, 1, 2, 0, 1, 3],
        );
        assert_eq!(convex_parts(&t).len(), 1);
    }
}
