//! A uniform grid over the pane that lists, per cell, the edges whose
//! bounding boxes touch it. It makes finding the edges near a new segment
//! O(1) on average.
//!
//! Entries are never removed: when an edge is split, the edge keeping the
//! old id may leave stale entries in cells it no longer reaches. Queries
//! test real geometry afterwards, so a stale entry costs a test, never a
//! wrong answer.

use crate::geometry::Point;

const NONE: u32 = u32::MAX;

/// Most cells along one side of the grid (memory: 4 bytes a cell).
pub const MAX_CELLS_PER_SIDE: usize = 512;

/// How the arrangement finds the edges a new segment may touch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BroadPhase {
    /// A uniform grid: O(1) candidates per insertion on average.
    #[default]
    Grid,
    /// Every edge is a candidate: O(n) per insertion. Kept only as the
    /// benchmark's baseline.
    AllPairs,
}

/// The grid: cell heads and a flat pool of singly linked entries.
#[derive(Clone, Debug)]
pub(crate) struct Grid {
    /// Cells along x and y.
    nx: usize,
    ny: usize,
    /// Inverse cell size, cells per metre.
    inv_cell: f64,
    /// First entry of each cell, or `NONE`.
    heads: Vec<u32>,
    /// (edge id, next entry) pairs.
    entries: Vec<(u32, u32)>,
    /// Cell list reused by `insert`.
    scratch: Vec<u32>,
}

impl Grid {
    /// A grid over `[0, width] × [0, height]` metres with cells of about
    /// `cell` metres, at most [`MAX_CELLS_PER_SIDE`] cells a side.
    pub fn new(width: f64, height: f64, cell: f64) -> Self {
        let side = width.max(height);
        let cell = cell.clamp(side / MAX_CELLS_PER_SIDE as f64, side);
        let nx = ((width / cell).ceil() as usize).clamp(1, MAX_CELLS_PER_SIDE);
        let ny = ((height / cell).ceil() as usize).clamp(1, MAX_CELLS_PER_SIDE);
        Grid {
            nx,
            ny,
            inv_cell: 1.0 / cell,
            heads: vec![NONE; nx * ny],
            entries: Vec::new(),
            scratch: Vec::new(),
        }
    }

    /// Side of a cell, metres.
    pub fn cell_size(&self) -> f64 {
        1.0 / self.inv_cell
    }

    fn cell_range(&self, lo: Point, hi: Point) -> (usize, usize, usize, usize) {
        // `as usize` truncates, which is floor for the non-negative values
        // left after `max(0.0)` (and much cheaper than `floor`).
        let clamp_x = |v: f64| ((v * self.inv_cell).max(0.0) as usize).min(self.nx - 1);
        let clamp_y = |v: f64| ((v * self.inv_cell).max(0.0) as usize).min(self.ny - 1);
        (clamp_x(lo.x), clamp_x(hi.x), clamp_y(lo.y), clamp_y(hi.y))
    }

    /// Calls `cell` with the index of every cell holding a point within
    /// `margin` (per axis) of the segment `a b`. Row by row, only the cells
    /// the segment actually passes near, not its whole bounding box.
    fn for_each_cell_near(&self, a: Point, b: Point, margin: f64, mut cell: impl FnMut(usize)) {
        let (y_lo, y_hi) = (a.y.min(b.y) - margin, a.y.max(b.y) + margin);
        let lo = Point::new(a.x.min(b.x) - margin, y_lo);
        let hi = Point::new(a.x.max(b.x) + margin, y_hi);
        let (c0, c1, r0, r1) = self.cell_range(lo, hi);
        if c0 == c1 || r0 == r1 {
            // One row or column: the box is what the segment passes.
            for r in r0..=r1 {
                for c in c0..=c1 {
                    cell(r * self.nx + c);
                }
            }
            return;
        }
        let size = self.cell_size();
        let dy = b.y - a.y;
        for r in r0..=r1 {
            // The part of the segment within `margin` of this row, in x.
            let band_lo = (r as f64 * size - margin).max(y_lo);
            let band_hi = ((r + 1) as f64 * size + margin).min(y_hi);
            let (x_lo, x_hi) = if dy == 0.0 {
                (a.x.min(b.x), a.x.max(b.x))
            } else {
                let t0 = ((band_lo - a.y) / dy).clamp(0.0, 1.0);
                let t1 = ((band_hi - a.y) / dy).clamp(0.0, 1.0);
                let (x0, x1) = (a.x + (b.x - a.x) * t0, a.x + (b.x - a.x) * t1);
                (x0.min(x1), x0.max(x1))
            };
            let (c0, c1, _, _) = self.cell_range(
                Point::new(x_lo - margin, 0.0),
                Point::new(x_hi + margin, 0.0),
            );
            for c in c0..=c1 {
                cell(r * self.nx + c);
            }
        }
    }

    /// Lists edge `id` (the segment `a b`) in every cell within `margin`
    /// of it.
    pub fn insert(&mut self, id: u32, a: Point, b: Point, margin: f64) {
        let mut cells = std::mem::take(&mut self.scratch);
        cells.clear();
        self.for_each_cell_near(a, b, margin, |c| cells.push(c as u32));
        for &c in &cells {
            self.entries.push((id, self.heads[c as usize]));
            self.heads[c as usize] = (self.entries.len() - 1) as u32;
        }
        self.scratch = cells;
    }

    /// Calls `visit` with every edge listed in a cell within `margin` of the
    /// segment `a b` (an edge may come more than once).
    pub fn for_each(&self, a: Point, b: Point, margin: f64, mut visit: impl FnMut(u32)) {
        self.for_each_cell_near(a, b, margin, |c| {
            let mut e = self.heads[c];
            while e != NONE {
                let (id, next) = self.entries[e as usize];
                visit(id);
                e = next;
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_what_it_holds_and_only_nearby() {
        let mut g = Grid::new(1.0, 1.0, 0.1);
        let m = 1e-7;
        g.insert(7, Point::new(0.05, 0.05), Point::new(0.06, 0.06), m);
        g.insert(8, Point::new(0.0, 0.9), Point::new(1.0, 0.9), m);
        // A long diagonal is listed only in the cells it passes.
        g.insert(9, Point::new(0.0, 0.0), Point::new(1.0, 1.0), m);
        let near = |a: Point, b: Point| {
            let mut seen = Vec::new();
            g.for_each(a, b, m, |e| seen.push(e));
            seen.sort();
            seen.dedup();
            seen
        };
        assert_eq!(
            near(Point::new(0.01, 0.08), Point::new(0.02, 0.09)),
            vec![7, 9]
        );
        assert_eq!(near(Point::new(0.5, 0.85), Point::new(0.55, 0.95)), vec![8]);
        assert!(near(Point::new(0.85, 0.05), Point::new(0.95, 0.05)).is_empty());
        // Segments reaching outside the grid are clamped, not a panic.
        assert_eq!(
            near(Point::new(-5.0, -5.0), Point::new(5.0, 5.0)),
            vec![7, 8, 9]
        );
    }
}
