//! The broad phase of [`Arrangement::validate`]: which edges may cross,
//! and which vertices may lie on or near which edges.
//!
//! A box is cut into a uniform grid of cells; each edge is listed in every
//! cell it passes near (a conservative walk), each vertex in the cell
//! holding it, and each crowded cell is cut again in the same way, so
//! that the dense web around an impact costs no more than the rest. Built
//! from scratch and independent of the insertion grid ([`super::grid`]),
//! so that a checker bug and an insertion bug do not hide each other.
//!
//! [`Arrangement::validate`]: super::Arrangement::validate

use crate::geometry::Point;

/// Cells with at most this many edges and vertices are tested pair by pair.
const SMALL: usize = 24;

/// Most cells along either side of one level.
const MAX_SIDE: usize = 1024;

/// Deepest level of cutting.
const MAX_DEPTH: u32 = 12;

/// Calls `edge_pair(i, j)` for every two edges that may cross, and
/// `edge_vertex(i, v)` for every vertex `v` that may lie within `margin`
/// metres (per axis) of edge `i`, for the `segments` and `points` in the
/// box from `lo` to `hi` (the pane). Pairs may come more than once, and
/// some that are far apart come too; none that matter are missed.
pub(super) fn for_each_candidate(
    lo: Point,
    hi: Point,
    segments: &[[Point; 2]],
    points: &[Point],
    margin: f64,
    edge_pair: &mut impl FnMut(u32, u32),
    edge_vertex: &mut impl FnMut(u32, u32),
) {
    let edges: Vec<u32> = (0..segments.len() as u32).collect();
    let vertices: Vec<u32> = (0..points.len() as u32).collect();
    // Coordinates, and so their rounding, are bounded by the box.
    let scale = [lo.x, lo.y, hi.x, hi.y]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let world = World {
        segments,
        points,
        margin,
        rounding: 64.0 * f64::EPSILON * scale,
    };
    world.cut(
        Cell { lo, hi },
        &edges,
        &vertices,
        0,
        edge_pair,
        edge_vertex,
    );
}

/// What is being sorted into cells.
struct World<'a> {
    segments: &'a [[Point; 2]],
    points: &'a [Point],
    margin: f64,
    /// Far more than the rounding of any coordinate, metres.
    rounding: f64,
}

/// A box, metres.
#[derive(Clone, Copy)]
struct Cell {
    lo: Point,
    hi: Point,
}

impl World<'_> {
    /// Sorts `edges` and `vertices` (all near `cell`) into a grid over it,
    /// and goes on in each grid cell; small or hopeless sets are tested
    /// pair by pair.
    fn cut(
        &self,
        cell: Cell,
        edges: &[u32],
        vertices: &[u32],
        depth: u32,
        edge_pair: &mut impl FnMut(u32, u32),
        edge_vertex: &mut impl FnMut(u32, u32),
    ) {
        let count = edges.len() + vertices.len();
        // Cells much smaller than the margin (or than rounding) would each
        // list the same edges again.
        let size = (cell.hi.x - cell.lo.x).max(cell.hi.y - cell.lo.y);
        let tiny = size < 8.0 * self.margin || size < 1e6 * self.rounding;
        if count <= SMALL || depth == MAX_DEPTH || edges.is_empty() || tiny {
            for (k, &i) in edges.iter().enumerate() {
                edges[k + 1..].iter().for_each(|&j| edge_pair(i, j));
                vertices.iter().for_each(|&v| edge_vertex(i, v));
            }
            return;
        }
        let grid = Grid::over(cell, count / 2);
        let cells = grid.shape[0] * grid.shape[1];
        let mut entries = Vec::with_capacity(2 * edges.len());
        for &i in edges {
            let [p, q] = self.segments[i as usize];
            grid.for_each_cell(p, q, self.margin, self.rounding, |c| entries.push((c, i)));
        }
        let edge_lists = Lists::sorted(cells, &entries);
        // Every edge in every cell: cutting further would not help.
        if (0..cells).all(|c| edge_lists.get(c).len() == edges.len()) {
            self.cut(cell, edges, vertices, MAX_DEPTH, edge_pair, edge_vertex);
            return;
        }
        entries.clear();
        entries.extend(
            vertices
                .iter()
                .map(|&v| (grid.cell_of(self.points[v as usize]), v)),
        );
        let vertex_lists = Lists::sorted(cells, &entries);
        for c in 0..cells {
            let e = edge_lists.get(c);
            if !e.is_empty() {
                let v = vertex_lists.get(c);
                self.cut(grid.cell(c), e, v, depth + 1, edge_pair, edge_vertex);
            }
        }
    }
}

/// Items per cell, flat: cell `c`'s are `items[starts[c]..starts[c + 1]]`.
struct Lists {
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl Lists {
    /// Sorts `(cell, item)` entries by cell (a counting sort: items keep
    /// their order within a cell).
    fn sorted(cells: usize, entries: &[(usize, u32)]) -> Self {
        let mut starts = vec![0u32; cells + 1];
        for &(c, _) in entries {
            starts[c + 1] += 1;
        }
        for c in 0..cells {
            starts[c + 1] += starts[c];
        }
        let mut next = starts.clone();
        let mut items = vec![0u32; entries.len()];
        for &(c, i) in entries {
            items[next[c] as usize] = i;
            next[c] += 1;
        }
        Lists { starts, items }
    }

    fn get(&self, c: usize) -> &[u32] {
        &self.items[self.starts[c] as usize..self.starts[c + 1] as usize]
    }
}

/// A grid of about square cells over a cell.
struct Grid {
    origin: Point,
    /// Cells along x and along y.
    shape: [usize; 2],
    size: Point,
    inv: Point,
}

impl Grid {
    /// About `cells` cells (at least two, at most [`MAX_SIDE`] a side)
    /// over `cell`, as square as its shape allows.
    fn over(cell: Cell, cells: usize) -> Self {
        let extent = cell.hi - cell.lo;
        let (w, h) = (
            extent.x.max(f64::MIN_POSITIVE),
            extent.y.max(f64::MIN_POSITIVE),
        );
        let along =
            |a: f64, b: f64| ((cells as f64 * a / b).sqrt().ceil() as usize).clamp(1, MAX_SIDE);
        let mut shape = [along(w, h), along(h, w)];
        if shape == [1, 1] {
            shape[if w >= h { 0 } else { 1 }] = 2;
        }
        let size = Point::new(extent.x / shape[0] as f64, extent.y / shape[1] as f64);
        let inv = |s: f64| if s > 0.0 { 1.0 / s } else { 0.0 };
        Grid {
            origin: cell.lo,
            shape,
            size,
            inv: Point::new(inv(size.x), inv(size.y)),
        }
    }

    /// Cell `c`'s box.
    fn cell(&self, c: usize) -> Cell {
        let (column, row) = ((c % self.shape[0]) as f64, (c / self.shape[0]) as f64);
        let lo = self.origin + Point::new(column * self.size.x, row * self.size.y);
        Cell {
            lo,
            hi: lo + self.size,
        }
    }

    /// The index along x (`axis` 0) or y (1) of the cells holding `v`,
    /// clamped to the grid.
    fn index(&self, v: f64, axis: usize) -> usize {
        let (o, inv) = if axis == 0 {
            (self.origin.x, self.inv.x)
        } else {
            (self.origin.y, self.inv.y)
        };
        (((v - o) * inv).max(0.0) as usize).min(self.shape[axis] - 1)
    }

    /// The cell holding `p` (clamped to the grid).
    fn cell_of(&self, p: Point) -> usize {
        self.index(p.y, 1) * self.shape[0] + self.index(p.x, 0)
    }

    /// Calls `visit` once with every cell holding a point within `margin`
    /// metres (per axis) of the segment `p q` (parts off the grid count
    /// in its border cells), and perhaps a few more.
    ///
    /// Walks the bands of cells across the segment's longer axis; in each,
    /// the segment's extent along the other axis is found from the band's
    /// ends, widened by `margin` and `rounding` (far more than the
    /// rounding of any coordinate: along its longer axis the segment moves
    /// at least as fast as along the band, so errors in the band's ends do
    /// not grow across it).
    fn for_each_cell(
        &self,
        p: Point,
        q: Point,
        margin: f64,
        rounding: f64,
        mut visit: impl FnMut(usize),
    ) {
        let steep = (q.y - p.y).abs() > (q.x - p.x).abs();
        let (along, across) = if steep { (1, 0) } else { (0, 1) };
        let coord = |v: Point, axis: usize| if axis == 0 { v.x } else { v.y };
        let (pa, pc, qa, qc) = (
            coord(p, along),
            coord(p, across),
            coord(q, along),
            coord(q, across),
        );
        let (origin, size) = (coord(self.origin, along), coord(self.size, along));
        let slack = margin + rounding;
        let (a_min, a_max) = (pa.min(qa), pa.max(qa));
        let at = |a: f64| {
            if qa == pa {
                return (pc.min(qc), pc.max(qc));
            }
            let t = ((a - pa) / (qa - pa)).clamp(0.0, 1.0);
            let c = pc + (qc - pc) * t;
            (c, c)
        };
        let first = self.index(a_min - margin, along);
        let last = self.index(a_max + margin, along);
        for band in first..=last {
            // The band's extent; the border bands reach out to infinity.
            let lo = if band == 0 {
                a_min
            } else {
                (origin + band as f64 * size - slack).max(a_min)
            };
            let hi = if band == self.shape[along] - 1 {
                a_max
            } else {
                (origin + (band + 1) as f64 * size + slack).min(a_max)
            };
            let ((c0, c1), (c2, c3)) = (at(lo), at(hi));
            let from = self.index(c0.min(c2) - slack, across);
            let to = self.index(c1.max(c3) + slack, across);
            for k in from..=to {
                visit(if steep {
                    band * self.shape[0] + k
                } else {
                    k * self.shape[0] + band
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{closest_on_segment, segments_cross};

    #[test]
    fn every_crossing_and_every_near_vertex_is_a_candidate() {
        let p = Point::new;
        // A star of short spokes (a crowded cell), long lines across it,
        // a near-horizontal one, and a grid of vertices.
        let mut segments = Vec::new();
        for k in 0..60 {
            let a = k as f64 * 0.1047;
            let d = p(a.cos(), a.sin());
            segments.push([p(2.0, 2.0) + d * 0.01, p(2.0, 2.0) + d * 0.05]);
        }
        segments.push([p(0.0, 0.0), p(4.0, 4.0)]);
        segments.push([p(0.0, 2.0 + 1e-3), p(4.0, 2.0 + 1e-3 + 1e-12)]);
        segments.push([p(2.03, 0.0), p(2.03, 4.0)]);
        let points: Vec<Point> = (0..=80)
            .flat_map(|i| (0..=80).map(move |j| p(i as f64 * 0.05, j as f64 * 0.05)))
            .collect();
        let margin = 0.01;
        let (mut pairs, mut near) = (Vec::new(), Vec::new());
        for_each_candidate(
            p(0.0, 0.0),
            p(4.0, 4.0),
            &segments,
            &points,
            margin,
            &mut |i, j| pairs.push((i.min(j), i.max(j))),
            &mut |i, v| near.push((i, v)),
        );
        pairs.sort();
        near.sort();
        for (i, &[a, b]) in segments.iter().enumerate() {
            for (j, &[c, d]) in segments.iter().enumerate().skip(i + 1) {
                if segments_cross(a, b, c, d) {
                    assert!(
                        pairs.binary_search(&(i as u32, j as u32)).is_ok(),
                        "{i} {j}"
                    );
                }
            }
            for (v, &r) in points.iter().enumerate() {
                if closest_on_segment(a, b, r).1 <= margin {
                    assert!(
                        near.binary_search(&(i as u32, v as u32)).is_ok(),
                        "{i} {r:?}"
                    );
                }
            }
        }
        // Far fewer than all pairs.
        assert!(
            near.len() < points.len() * segments.len() / 10,
            "{}",
            near.len()
        );
    }
}
