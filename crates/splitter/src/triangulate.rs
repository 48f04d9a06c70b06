//! Triangles for each fragment, by `i_triangle`.
//!
//! Coordinates are quantised to a fixed integer grid (an eighth of the
//! arrangement's tolerance, so distinct vertices stay distinct), handed to
//! `i_triangle`'s integer triangulator (which repairs the rare ring that
//! quantisation makes touch itself), and mapped back to the exact original
//! vertices.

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

/// A reusable triangulator for the fragments of one pane.
pub(crate) struct Triangulator {
    quantum: f64,
    inner: IntTriangulator<i32, u32>,
    output: IntTriangulation<i32, u32>,
    lookup: Vec<(i32, i32, Point)>,
}

impl Triangulator {
    /// A triangulator whose integer grid step is `quantum` metres.
    pub fn new(quantum: f64) -> Self {
        Triangulator {
            quantum,
            inner: IntTriangulator::default(),
            output: IntTriangulation::default(),
            lookup: Vec::new(),
        }
    }

    fn quantise(&self, p: Point) -> IntPoint<i32> {
        IntPoint::new(
            (p.x / self.quantum).round() as i32,
            (p.y / self.quantum).round() as i32,
        )
    }

    /// Fills `fragment.triangles`.
    pub fn triangulate(&mut self, fragment: &mut Fragment) {
        self.lookup.clear();
        let mut shape = Vec::with_capacity(1 + fragment.holes.len());
        for ring in std::iter::once(&fragment.outer).chain(&fragment.holes) {
            let mut contour = Vec::with_capacity(ring.len());
            for &p in ring {
                let q = self.quantise(p);
                contour.push(q);
                self.lookup.push((q.x, q.y, p));
            }
            shape.push(contour);
        }
        self.lookup.sort_by(|a, b| (a.0, a.1).cmp(&(b.0, b.1)));
        self.inner.triangulate_shape_into(&shape, &mut self.output);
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
