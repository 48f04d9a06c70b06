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

/// Most cells in the grid (memory: 4 bytes a cell): as many as a square
/// grid of 512 × 512. The cap is on the total, not on each side, so that a
/// long narrow pane (up to 100:1) gets cells as small as a square pane of
/// the same area rather than cells 100 times longer than wide would need.
pub const MAX_CELLS: usize = 512 * 512;

/// How the arrangement finds the edges a new segment may touch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BroadPhase {
    /// A uniform grid: O(1) candidates per insertion on average.
    #[default]
    Grid,
    /// No broad phase: every edge gets the exact tests, O(n) per insertion,
    /// as in the 2004 report. Kept only as the benchmark's baseline.
    AllPairs,
}

/// The grid: cell heads and a flat pool of singly linked entries.
#[derive(Clone, Debug)]
pub(crate) struct Grid {
    shape: Shape,
    /// First entry of each cell, or `NONE`.
    heads: Vec<u32>,
    /// (edge id, next entry) pairs.
    entries: Vec<(u32, u32)>,
}

impl Grid {
    /// A grid over `[0, width] × [0, height]` metres with cells of about
    /// `cell` metres, about [`MAX_CELLS`] cells at most.
    ///
    /// Cells of at least the longer side over 512 give the grid the cap
    /// of 512 cells a side gave before (the same cells, so the same
    /// candidate order); only finer cells on a pane that is not square
    /// are new, down to the size that makes [`MAX_CELLS`] cells.
    pub fn new(width: f64, height: f64, cell: f64) -> Self {
        let side = width.max(height);
        let per_side = side / 512.0;
        let (nx, ny, cell) = if cell >= per_side {
            let cell = cell.min(side);
            let nx = ((width / cell).ceil() as usize).clamp(1, 512);
            let ny = ((height / cell).ceil() as usize).clamp(1, 512);
            (nx, ny, cell)
        } else {
            // A square pane stops at `per_side` (512 × 512 cells); a
            // narrower one goes finer, to √(w·h / MAX_CELLS), so that
            // nx·ny ≤ MAX_CELLS + nx + ny + 1. The cells must cover the
            // pane (`spans` reads a row as one cell high), so neither
            // count is cut below its ceiling.
            let cell = cell.max(per_side.min((width * height / MAX_CELLS as f64).sqrt()));
            let nx = ((width / cell).ceil() as usize).max(1);
            let ny = ((height / cell).ceil() as usize).max(1);
            (nx, ny, cell)
        };
        Grid {
            shape: Shape {
                nx,
                ny,
                inv_cell: 1.0 / cell,
            },
            heads: vec![NONE; nx * ny],
            entries: Vec::new(),
        }
    }

    /// Makes room for `entries` more cell entries.
    pub fn reserve(&mut self, entries: usize) {
        self.entries.reserve(entries);
    }

    /// Side of a cell, metres.
    pub fn cell_size(&self) -> f64 {
        self.shape.cell_size()
    }

    /// Lists edge `id` (the segment `a b`) in every cell within `margin`
    /// of it.
    pub fn insert(&mut self, id: u32, a: Point, b: Point, margin: f64) {
        let (heads, entries) = (&mut self.heads, &mut self.entries);
        let nx = self.shape.nx;
        self.shape.spans(a, b, margin, |r, c0, c1| {
            let row = &mut heads[r * nx + c0..=r * nx + c1];
            entries.reserve(row.len());
            for head in row {
                let next = std::mem::replace(head, entries.len() as u32);
                entries.push((id, next));
            }
        });
    }

    /// The cells within `margin` of the segment `a b`, into `cells`
    /// (cleared first): one range of cell indices per row, first and last
    /// included. Walk them with [`Grid::for_each_in`].
    pub fn cells_near(&self, a: Point, b: Point, margin: f64, cells: &mut Vec<(u32, u32)>) {
        let nx = self.shape.nx;
        cells.clear();
        self.shape.spans(a, b, margin, |r, c0, c1| {
            cells.push(((r * nx + c0) as u32, (r * nx + c1) as u32));
        });
    }

    /// Calls `visit` with every edge listed in `cells` (ranges from
    /// [`Grid::cells_near`]; an edge may come more than once). Inlined,
    /// so that the caller's loop state stays in registers.
    #[inline(always)]
    pub fn for_each_in(&self, cells: &[(u32, u32)], mut visit: impl FnMut(u32)) {
        let (heads, entries) = (self.heads.as_slice(), self.entries.as_slice());
        for &(first, last) in cells {
            for &head in &heads[first as usize..=last as usize] {
                let mut e = head;
                while e != NONE {
                    let (id, next) = entries[e as usize];
                    visit(id);
                    e = next;
                }
            }
        }
    }
}

/// The grid's geometry without its contents: cells along x and y, and the
/// inverse cell size (cells per metre).
#[derive(Clone, Copy, Debug)]
struct Shape {
    nx: usize,
    ny: usize,
    inv_cell: f64,
}

impl Shape {
    /// Side of a cell, metres.
    fn cell_size(&self) -> f64 {
        1.0 / self.inv_cell
    }

    #[inline]
    fn cell_range(&self, lo: Point, hi: Point) -> (usize, usize, usize, usize) {
        // `as i32` truncates towards zero (saturating), which is floor for
        // the cells that matter, and much cheaper than `floor`; the clamp
        // puts everything off the grid into its border cells.
        let cell = |v: f64, n: usize| ((v * self.inv_cell) as i32).clamp(0, n as i32 - 1) as usize;
        let clamp_x = |v: f64| cell(v, self.nx);
        let clamp_y = |v: f64| cell(v, self.ny);
        (clamp_x(lo.x), clamp_x(hi.x), clamp_y(lo.y), clamp_y(hi.y))
    }

    /// The cells, per row, holding a point within `margin` (per axis) of
    /// the segment `a b`: only those the segment passes near, not its whole
    /// bounding box. Calls `row(r, c0, c1)` for each row `r` it touches.
    #[inline]
    fn spans(&self, a: Point, b: Point, margin: f64, mut row: impl FnMut(usize, usize, usize)) {
        let (y_lo, y_hi) = (a.y.min(b.y) - margin, a.y.max(b.y) + margin);
        let lo = Point::new(a.x.min(b.x) - margin, y_lo);
        let hi = Point::new(a.x.max(b.x) + margin, y_hi);
        let (c0, c1, r0, r1) = self.cell_range(lo, hi);
        if c0 == c1 || r0 == r1 {
            // One row or one column: the box is what the segment passes.
            (r0..=r1).for_each(|r| row(r, c0, c1));
            return;
        }
        let size = self.cell_size();
        // x along the segment as a function of y. A horizontal segment can
        // reach this far only by lying within the margin of a row boundary:
        // then all of it is in each row.
        let (y_min, y_max) = (a.y.min(b.y), a.y.max(b.y));
        let horizontal = y_max == y_min;
        let slope = if horizontal {
            0.0
        } else {
            (b.x - a.x) / (b.y - a.y)
        };
        let x_at = |y: f64| a.x + (y.clamp(y_min, y_max) - a.y) * slope;
        for r in r0..=r1 {
            // The part of the segment within `margin` of this row, in x.
            let band_lo = (r as f64 * size - margin).max(y_lo);
            let band_hi = ((r + 1) as f64 * size + margin).min(y_hi);
            let (x0, x1) = if horizontal {
                (a.x, b.x)
            } else {
                (x_at(band_lo), x_at(band_hi))
            };
            let (s0, s1, _, _) = self.cell_range(
                Point::new(x0.min(x1) - margin, 0.0),
                Point::new(x0.max(x1) + margin, 0.0),
            );
            row(r, s0, s1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cap_is_on_the_total_number_of_cells() {
        let cells = |g: &Grid| (g.shape.nx, g.shape.ny);
        // A square pane: 512 cells a side at most.
        assert_eq!(cells(&Grid::new(1.0, 1.0, 1e-6)), (512, 512));
        // 100:1 (the seed-19 campaign pane): as fine as the total allows,
        // not 5 × 512 cells of 1 cm for a pane 5 cm wide.
        for (w, h) in [(0.052, 5.24), (5.24, 0.052), (0.07, 0.5), (1.0, 0.3)] {
            let g = Grid::new(w, h, 1e-6);
            let (nx, ny) = cells(&g);
            assert!(nx * ny <= MAX_CELLS + nx + ny + 1, "{nx} × {ny}");
            assert!(nx * ny > MAX_CELLS / 2, "{nx} × {ny}");
            // The cells cover the pane: the last row and column reach its
            // far sides (a row cut short would hide what lies beyond it).
            let size = g.cell_size();
            assert!(
                nx as f64 * size >= w && ny as f64 * size >= h,
                "{nx} × {ny}"
            );
        }
        let (nx, _) = cells(&Grid::new(0.052, 5.24, 1e-6));
        assert!(nx >= 50, "{nx}");
        // Cells no finer than the longer side over 512: as they were.
        assert_eq!(cells(&Grid::new(2.0, 1.0, 0.01)), (200, 100));
        assert_eq!(cells(&Grid::new(0.052, 5.24, 0.02)), (3, 262));
    }

    #[test]
    fn finds_what_it_holds_and_only_nearby() {
        let mut g = Grid::new(1.0, 1.0, 0.1);
        let m = 1e-7;
        g.insert(7, Point::new(0.05, 0.05), Point::new(0.06, 0.06), m);
        g.insert(8, Point::new(0.0, 0.9), Point::new(1.0, 0.9), m);
        // A long diagonal is listed only in the cells it passes.
        g.insert(9, Point::new(0.0, 0.0), Point::new(1.0, 1.0), m);
        let near = |a: Point, b: Point| {
            let (mut seen, mut cells) = (Vec::new(), Vec::new());
            g.cells_near(a, b, m, &mut cells);
            g.for_each_in(&cells, |e| seen.push(e));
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
