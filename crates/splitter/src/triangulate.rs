//! Triangles for each fragment, by `i_triangle`.
//!
//! Coordinates are quantised to a fixed integer grid (an eighth of the
//! arrangement's tolerance, so distinct vertices stay distinct), handed to
//! `i_triangle`'s integer triangulator, and mapped back to the exact original
//! vertices.
//!
//! Most fragments are small cells of the crack web. A hole-free ring that is
//! star-shaped from one of its corners (every triangle of the fan from it
//! strictly counter-clockwise, tested exactly on the integer grid) is simply
//! that fan. Other small hole-free rings that an exact test proves simple
//! skip `i_triangle`'s validation pass; the rest go through it, which also
//! repairs the rare ring that quantisation makes touch itself.

use crate::fragments::Fragment;
use crate::geometry::Point;
use i_triangle::i_overlay::i_float::int::point::IntPoint;
use i_triangle::int::triangulation::IntTriangulation;
use i_triangle::int::triangulator::IntTriangulator;

/// A triangle mesh in the pane's plane.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Triangles {
    /// Vertex positions, metres.
    pub vertices: Vec<Point>,
    /// Three indices into `vertices` per triangle, counter-clockwise.
    pub indices: Vec<u32>,
}

impl Triangles {
    /// Number of triangles.
    pub fn len(&self) -> usize {
        self.indices.len() / 3
    }

    /// True when there are no triangles.
    pub fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }

    /// The triangles' corner positions.
    pub fn iter(&self) -> impl Iterator<Item = [Point; 3]> + '_ {
        self.indices.chunks_exact(3).map(|t| {
            [
                self.vertices[t[0] as usize],
                self.vertices[t[1] as usize],
                self.vertices[t[2] as usize],
            ]
        })
    }

    /// Sum of the triangles' signed areas, square metres.
    pub fn area(&self) -> f64 {
        self.iter()
            .map(|[a, b, c]| 0.5 * (b - a).cross(c - a))
            .sum()
    }
}

/// Rings up to this many points may be proven simple and skip validation.
const SMALL_RING: usize = 32;

/// A reusable triangulator for the fragments of one pane.
pub(crate) struct Triangulator {
    quantum: f64,
    inner: IntTriangulator<i32, u32>,
    output: IntTriangulation<i32, u32>,
    lookup: Vec<(i32, i32, Point)>,
    shape: Vec<Vec<IntPoint<i32>>>,
}

impl Triangulator {
    /// A triangulator whose integer grid step is `quantum` metres.
    pub fn new(quantum: f64) -> Self {
        let mut inner = IntTriangulator::default();
        inner.earcut = true;
        Triangulator {
            quantum,
            inner,
            output: IntTriangulation::default(),
            lookup: Vec::new(),
            shape: Vec::new(),
        }
    }

    /// Fills `fragment.triangles`.
    pub fn triangulate(&mut self, fragment: &mut Fragment) {
        let rings = 1 + fragment.holes.len();
        self.shape.resize_with(rings, Vec::new);
        self.shape.truncate(rings);
        for (contour, ring) in self
            .shape
            .iter_mut()
            .zip(std::iter::once(&fragment.outer).chain(&fragment.holes))
        {
            contour.clear();
            contour.extend(ring.iter().map(|&p| quantise(p, self.quantum)));
        }
        let contour = &self.shape[0];
        if rings == 1 {
            if let Some(indices) = star_fan(contour) {
                fragment.triangles = Triangles {
                    vertices: fragment.outer.clone(),
                    indices,
                };
                return;
            }
        }
        if rings == 1 && contour.len() <= SMALL_RING && is_simple_ccw(contour) {
            self.inner
                .uncheck_triangulate_contour_into(contour, &mut self.output);
        } else {
            self.inner
                .triangulate_shape_into(&self.shape, &mut self.output);
        }
        if rings == 1 && self.output.points == self.shape[0] {
            // Output points are the input ring, in order: use it exactly.
            fragment.triangles = Triangles {
                vertices: fragment.outer.clone(),
                indices: self.output.indices.clone(),
            };
            return;
        }
        // Otherwise map each output point back to the exact vertex it came
        // from (points the triangulator made itself are dequantised).
        self.lookup.clear();
        for (contour, ring) in self
            .shape
            .iter()
            .zip(std::iter::once(&fragment.outer).chain(&fragment.holes))
        {
            let pairs = contour.iter().zip(ring);
            self.lookup.extend(pairs.map(|(q, &p)| (q.x, q.y, p)));
        }
        self.lookup
            .sort_unstable_by(|a, b| (a.0, a.1).cmp(&(b.0, b.1)));
        let vertices = self
            .output
            .points
            .iter()
            .map(|q| {
                match self
                    .lookup
                    .binary_search_by(|e| (e.0, e.1).cmp(&(q.x, q.y)))
                {
                    Ok(i) => self.lookup[i].2,
                    Err(_) => Point::new(q.x as f64 * self.quantum, q.y as f64 * self.quantum),
                }
            })
            .collect();
        fragment.triangles = Triangles {
            vertices,
            indices: self.output.indices.clone(),
        };
    }
}

/// `p` on the integer grid of step `quantum` metres, rounded to nearest
/// (without calling `round`, which is slow on baseline x86-64).
fn quantise(p: Point, quantum: f64) -> IntPoint<i32> {
    let nearest = |v: f64| {
        let r = v / quantum;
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
fn star_fan(ring: &[IntPoint<i32>]) -> Option<Vec<u32>> {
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
fn cross(a: IntPoint<i32>, b: IntPoint<i32>, c: IntPoint<i32>) -> i64 {
    let (abx, aby) = (b.x as i64 - a.x as i64, b.y as i64 - a.y as i64);
    let (acx, acy) = (c.x as i64 - a.x as i64, c.y as i64 - a.y as i64);
    abx * acy - aby * acx
}

/// True when the integer ring is simple (no repeated point, no two edges
/// touching except neighbours at their shared corner, no spike) and
/// counter-clockwise. Exact; O(n²), for small rings.
fn is_simple_ccw(ring: &[IntPoint<i32>]) -> bool {
    let n = ring.len();
    if n < 3 {
        return false;
    }
    let mut area2: i128 = 0;
    for i in 0..n {
        area2 += cross(ring[0], ring[i], ring[(i + 1) % n]) as i128;
    }
    if area2 <= 0 {
        return false;
    }
    let on_box = |p: IntPoint<i32>, a: IntPoint<i32>, b: IntPoint<i32>| {
        p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
    };
    let touch = |a, b, c, d| {
        let (d1, d2) = (cross(a, b, c), cross(a, b, d));
        let (d3, d4) = (cross(c, d, a), cross(c, d, b));
        if ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))
        {
            return true;
        }
        (d1 == 0 && on_box(c, a, b))
            || (d2 == 0 && on_box(d, a, b))
            || (d3 == 0 && on_box(a, c, d))
            || (d4 == 0 && on_box(b, c, d))
    };
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if a == b {
            return false;
        }
        // Neighbours share a corner; they must not fold back onto each other.
        let c = ring[(i + 2) % n];
        if cross(a, b, c) == 0
            && (c.x - b.x) as i64 * (a.x - b.x) as i64 + (c.y - b.y) as i64 * (a.y - b.y) as i64 > 0
        {
            return false;
        }
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            if touch(a, b, ring[j], ring[(j + 1) % n]) {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(points: &[(i32, i32)]) -> Vec<IntPoint<i32>> {
        points.iter().map(|&(x, y)| IntPoint::new(x, y)).collect()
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
    fn simple_rings_are_recognised() {
        assert!(is_simple_ccw(&ring(&[(0, 0), (4, 0), (4, 4), (0, 4)])));
        // Collinear points on a side are fine.
        assert!(is_simple_ccw(&ring(&[
            (0, 0),
            (2, 0),
            (4, 0),
            (4, 4),
            (0, 4)
        ])));
        // Clockwise is not accepted.
        assert!(!is_simple_ccw(&ring(&[(0, 0), (0, 4), (4, 4), (4, 0)])));
        // A bow tie crosses itself.
        assert!(!is_simple_ccw(&ring(&[
            (0, 0),
            (4, 4),
            (4, 0),
            (0, 4),
            (-1, 2)
        ])));
        // A ring touching itself at a vertex is not simple.
        assert!(!is_simple_ccw(&ring(&[
            (0, 0),
            (4, 0),
            (2, 2),
            (4, 4),
            (0, 4),
            (2, 2)
        ])));
        // A spike folding back on its own edge.
        assert!(!is_simple_ccw(&ring(&[(0, 0), (4, 0), (2, 0), (2, 3)])));
    }
}
