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
//! that fan. Other lone rings of a well-separated arrangement (see
//! [`crate::Arrangement::is_well_separated`]), and shapes with holes that an
//! exact sweep proves valid on the grid, skip `i_triangle`'s validation
//! pass; the rest go through it, which also repairs the rare ring that
//! quantisation makes touch itself.

mod integer;
mod lookup;

use crate::fragments::Fragment;
use crate::geometry::Point;
use i_triangle::i_overlay::i_float::int::point::IntPoint;
use i_triangle::int::triangulation::IntTriangulation;
use i_triangle::int::triangulator::IntTriangulator;
use integer::{quantise, shape_is_valid, star_fan};
use lookup::PointTable;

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
    lookup: PointTable,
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
            lookup: PointTable::default(),
            shape: Vec::new(),
        }
    }

    /// Fills `fragment.triangles`. `separated`: the arrangement the
    /// fragment comes from is [well separated], so its rings stay simple on
    /// the integer grid (which is finer than a sixth of the tolerance).
    ///
    /// [well separated]: crate::Arrangement::is_well_separated
    pub fn triangulate(&mut self, fragment: &mut Fragment, separated: bool) {
        let rings = 1 + fragment.holes.len();
        self.shape.resize_with(rings, Vec::new);
        self.shape.truncate(rings);
        for (contour, ring) in self
            .shape
            .iter_mut()
            .zip(std::iter::once(&fragment.outer).chain(&fragment.holes))
        {
            contour.clear();
            let per_metre = 1.0 / self.quantum;
            contour.extend(ring.iter().map(|&p| quantise(p, per_metre)));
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
        // A lone ring of a well-separated arrangement is simple on the grid;
        // anything else is proven so first (or repaired by i_triangle).
        if (rings == 1 && separated) || shape_is_valid(&self.shape) {
            self.inner
                .uncheck_triangulate_shape_into(&self.shape, &mut self.output);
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
        let total = self.shape.iter().map(Vec::len).sum();
        self.lookup.reset(total);
        for (contour, ring) in self
            .shape
            .iter()
            .zip(std::iter::once(&fragment.outer).chain(&fragment.holes))
        {
            for (&q, &p) in contour.iter().zip(ring) {
                self.lookup.insert(q, p);
            }
        }
        let quantum = self.quantum;
        let vertices = self
            .output
            .points
            .iter()
            .map(|&q| {
                let dequantised = || Point::new(q.x as f64 * quantum, q.y as f64 * quantum);
                self.lookup.get(q).unwrap_or_else(dequantised)
            })
            .collect();
        fragment.triangles = Triangles {
            vertices,
            indices: self.output.indices.clone(),
        };
    }
}
