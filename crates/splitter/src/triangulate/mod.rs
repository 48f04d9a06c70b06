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
//! quantisation makes touch itself. When the repair loses area, the shape
//! is tried on a finer grid of its own, and when that cannot keep it simple
//! either (a large fragment: its own grid is no finer than the pane's), on
//! its exact vertices with `spade` (see `exact.rs`).

mod exact;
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

    /// True when the triangles' area is `fragment`'s, to within
    /// [`COVERAGE_TOLERANCE`] of it and the rounding of the two sums.
    pub(crate) fn covers(&self, fragment: &Fragment) -> bool {
        (self.area() - fragment.area).abs() <= coverage_slack(fragment, self.len())
    }
}

/// How far the triangles of a fragment may be from covering it, as a
/// fraction of its area (besides rounding). The triangles use the rings'
/// exact vertices, so their signed areas add up to the rings' exactly but
/// for floating-point rounding; a triangulation that drops a vertex misses
/// far more.
pub const COVERAGE_TOLERANCE: f64 = 1e-9;

/// The largest difference allowed between `fragment`'s area and the area
/// of its `triangles` triangles, square metres: [`COVERAGE_TOLERANCE`] of
/// the area, and the rounding of summing cross products of vectors as
/// long as its bounding box (a few units in the last place each).
pub(crate) fn coverage_slack(fragment: &Fragment, triangles: usize) -> f64 {
    let (mut lo, mut hi) = (fragment.outer[0], fragment.outer[0]);
    for p in &fragment.outer {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let extent = (hi - lo).length();
    let terms =
        triangles + fragment.outer.len() + fragment.holes.iter().map(Vec::len).sum::<usize>();
    // Triangle areas are taken at their corners (up to the pane's size
    // from the origin): rounding grows with those coordinates.
    let reach = hi.x.abs().max(hi.y.abs()).max(lo.x.abs()).max(lo.y.abs());
    COVERAGE_TOLERANCE * fragment.area
        + 8.0 * terms as f64 * f64::EPSILON * extent * reach.max(extent)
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
        self.quantise(fragment, Point::default(), 1.0 / self.quantum);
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
        // anything else is proven so first, or repaired by i_triangle.
        let pane_grid = (Point::default(), self.quantum);
        if (rings == 1 && separated) || shape_is_valid(&self.shape) {
            self.inner
                .uncheck_triangulate_shape_into(&self.shape, &mut self.output);
            self.map_back(fragment, pane_grid);
            return;
        }
        self.inner
            .triangulate_shape_into(&self.shape, &mut self.output);
        self.map_back(fragment, pane_grid);
        if fragment.triangles.covers(fragment) {
            return;
        }
        // The repair dropped what collapsed on the pane's grid (a vertex
        // closer to an edge than a grid step): put the shape on a grid of
        // its own, finer the smaller it is, and prove it simple there.
        let own = own_grid(&fragment.outer);
        self.quantise(fragment, own.0, 1.0 / own.1);
        if shape_is_valid(&self.shape) {
            self.inner
                .uncheck_triangulate_shape_into(&self.shape, &mut self.output);
        } else {
            self.inner
                .triangulate_shape_into(&self.shape, &mut self.output);
        }
        self.map_back(fragment, own);
        if fragment.triangles.covers(fragment) {
            return;
        }
        // No grid the integer triangulator can take keeps it simple (a
        // vertex nearer to a non-neighbouring edge than the finest step,
        // at a narrow corner of a large fragment): triangulate the exact
        // vertices.
        if let Some(triangles) = exact::constrained_triangles(fragment) {
            fragment.triangles = triangles;
        }
    }

    /// Sets `fragment.triangles` from the triangulator's output, on the
    /// grid `(origin, step)`: each output point is the exact vertex it came
    /// from (points the triangulator made itself are dequantised).
    fn map_back(&mut self, fragment: &mut Fragment, (origin, quantum): (Point, f64)) {
        let rings = 1 + fragment.holes.len();
        if rings == 1 && self.output.points == self.shape[0] {
            // Output points are the input ring, in order: use it exactly.
            fragment.triangles = Triangles {
                vertices: fragment.outer.clone(),
                indices: self.output.indices.clone(),
            };
            return;
        }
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
        let vertices = self
            .output
            .points
            .iter()
            .map(|&q| {
                let dequantised =
                    || origin + Point::new(q.x as f64 * quantum, q.y as f64 * quantum);
                self.lookup.get(q).unwrap_or_else(dequantised)
            })
            .collect();
        fragment.triangles = Triangles {
            vertices,
            indices: self.output.indices.clone(),
        };
    }

    /// Fills `self.shape` with the fragment's rings (outer first) on the
    /// grid of `per_metre` steps a metre from `origin`.
    fn quantise(&mut self, fragment: &Fragment, origin: Point, per_metre: f64) {
        let rings = 1 + fragment.holes.len();
        self.shape.resize_with(rings, Vec::new);
        self.shape.truncate(rings);
        let source = std::iter::once(&fragment.outer).chain(&fragment.holes);
        for (contour, ring) in self.shape.iter_mut().zip(source) {
            contour.clear();
            contour.extend(ring.iter().map(|&p| quantise(p - origin, per_metre)));
        }
    }
}

/// Steps across the larger side of a fragment's bounding box on its own
/// grid: as many as the pane's diagonal has on the pane's grid at most
/// (8·10^7 < 2^27), so the integer tests stay exact.
const OWN_GRID_STEPS: f64 = (1u32 << 26) as f64;

/// A grid for one fragment: its origin (the lower-left corner of the outer
/// ring's bounding box) and its step, metres.
fn own_grid(outer: &[Point]) -> (Point, f64) {
    let (mut lo, mut hi) = (outer[0], outer[0]);
    for p in outer {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let side = (hi.x - lo.x).max(hi.y - lo.y);
    (lo, side / OWN_GRID_STEPS)
}
