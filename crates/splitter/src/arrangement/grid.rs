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
        }
    }

    /// Side of a cell, metres.
    pub fn cell_size(&self) -> f64 {
        1.0 / self.inv_cell
    }

    fn cell_range(&self, lo: Point, hi: Point) -> (usize, usize, usize, usize) {
        let clamp_x = |v: f64| ((v * self.inv_cell).floor().max(0.0) as usize).min(self.nx - 1);
        let clamp_y = |v: f64| ((v * self.inv_cell).floor().max(0.0) as usize).min(self.ny - 1);
        (clamp_x(lo.x), clamp_x(hi.x), clamp_y(lo.y), clamp_y(hi.y))
    }

    /// Lists edge `id` in every cell its box `[lo, hi]` touches.
    pub fn insert(&mut self, id: u32, lo: Point, hi: Point) {
        let (x0, x1, y0, y1) = self.cell_range(lo, hi);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let cell = y * self.nx + x;
                self.entries.push((id, self.heads[cell]));
                self.heads[cell] = (self.entries.len() - 1) as u32;
            }
        }
    }

    /// Calls `visit` with every edge listed in a cell the box `[lo, hi]`
    /// touches (an edge may come more than once).
    pub fn for_each(&self, lo: Point, hi: Point, mut visit: impl FnMut(u32)) {
        let (x0, x1, y0, y1) = self.cell_range(lo, hi);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let mut e = self.heads[y * self.nx + x];
                while e != NONE {
                    let (id, next) = self.entries[e as usize];
                    visit(id);
                    e = next;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_what_it_holds_and_only_nearby() {
        let mut g = Grid::new(1.0, 1.0, 0.1);
        g.insert(7, Point::new(0.05, 0.05), Point::new(0.06, 0.06));
        g.insert(8, Point::new(0.0, 0.9), Point::new(1.0, 0.9));
        let mut seen = Vec::new();
        g.for_each(Point::new(0.0, 0.0), Point::new(0.09, 0.09), |e| {
            seen.push(e)
        });
        assert_eq!(seen, vec![7]);
        seen.clear();
        g.for_each(Point::new(0.5, 0.85), Point::new(0.55, 0.95), |e| {
            seen.push(e)
        });
        assert_eq!(seen, vec![8]);
        seen.clear();
        // Boxes reaching outside the grid are clamped, not a panic.
        g.for_each(Point::new(-5.0, -5.0), Point::new(5.0, 5.0), |e| {
            seen.push(e)
        });
        seen.sort();
        seen.dedup();
        assert_eq!(seen, vec![7, 8]);
    }
}
