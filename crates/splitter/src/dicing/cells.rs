//! The Voronoi cells as rings of the arrangement-to-be, and the fragments
//! made from them.
//!
//! Each crack is a side of the two cells of the seeds it parts: one runs
//! along it forwards (its even half-edge), the other backwards (its odd
//! one). [`Sides`] gathers them per seed in one flat buffer (counted, then
//! placed), so no cell has to walk the Delaunay triangulation again. A
//! cell's ring is its sides chained end to start, going along the frame
//! between an exit and the next entry; it is then checked (strictly convex
//! and counter-clockwise by exact `orient`, each half-edge once) and
//! started at its lowest half-edge, as the face walk of
//! [`crate::fragments::build`] would give it.

use crate::fragments::{FaceKey, Faces, Fragment};
use crate::geometry::{orient, ring_area, Point};
use crate::triangulate::Triangles;

const NONE: u32 = u32::MAX;

/// Most frame pieces a cell's ring follows between two of its sides.
const FRAME_RUN: usize = 6;

/// One side of a cell: from corner `from` to corner `to` (vertex ids), and
/// its half-edge relative to the first crack's (`2·crack + backwards`).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct CellSide {
    pub from: u32,
    pub to: u32,
    pub half: u32,
}

/// Every cell's sides, grouped by seed: counted with [`Sides::count`]
/// while the cracks are made, then placed with [`Sides::place`].
pub(super) struct Sides {
    /// Seed `s`'s sides are `list[start[s]..start[s + 1]]` once placed.
    start: Vec<u32>,
    list: Vec<CellSide>,
}

impl Sides {
    /// Room for `seeds` seeds, no side counted yet.
    pub fn new(seeds: usize) -> Self {
        Sides {
            start: vec![0; seeds + 1],
            list: Vec::new(),
        }
    }

    /// Counts one more side for `seed`.
    pub fn count(&mut self, seed: usize) {
        self.start[seed + 1] += 1;
    }

    /// Turns the counts into offsets; then [`Sides::place`] fills them.
    pub fn finish_counting(&mut self) {
        for s in 1..self.start.len() {
            self.start[s] += self.start[s - 1];
        }
        let total = self.start[self.start.len() - 1] as usize;
        self.list = vec![CellSide::default(); total];
    }

    /// Places `side` of `seed`'s cell. `fill[seed]` counts the sides placed
    /// so far (zeroed by the caller).
    pub fn place(&mut self, seed: usize, side: CellSide, fill: &mut [u32]) {
        let at = self.start[seed] + fill[seed];
        fill[seed] += 1;
        self.list[at as usize] = side;
    }

    /// How many seeds there are.
    pub fn seeds(&self) -> usize {
        self.start.len() - 1
    }

    /// The sides of `seed`'s cell, in no particular order.
    fn of(&self, seed: usize) -> &[CellSide] {
        &self.list[self.start[seed] as usize..self.start[seed + 1] as usize]
    }
}

/// The frame and the numbering the rings need.
pub(super) struct Frame<'a> {
    /// Per vertex on the frame: (next vertex counter-clockwise, frame edge
    /// id); `(NONE, NONE)` off the frame.
    pub next: &'a [(u32, u32)],
    /// The edge id of the first crack (frame edges come before).
    pub first_crack: u32,
    /// How many edges there will be.
    pub edge_count: usize,
}

/// The cells, checked, in seed order; the total area, and whether the
/// rings prove separation.
pub(super) struct Cells {
    cells: Vec<Cell>,
    /// Sum of the cells' areas, m².
    pub area: f64,
    /// Every ring vertex is a tolerance or more from the lines of the sides
    /// next to its neighbours (see [`super::bulk`]).
    pub separated: bool,
    edge_count: usize,
}

/// A cell made: its face key, its ring (from the origin of its lowest
/// half-edge, metres), its area (m²) and the length of it on the frame
/// (metres).
struct Cell {
    key: FaceKey,
    outer: Vec<Point>,
    area: f64,
    frame_contact: f64,
}

/// Builds and checks every cell's ring; `None` when a ring does not close,
/// is not strictly convex and counter-clockwise, or uses a half-edge a
/// second time, or when a frame piece is not a side of exactly one cell
/// and a crack of exactly two. `position` gives a vertex id's point; `tol` is the
/// arrangement's tolerance, metres.
pub(super) fn build(
    sides: &Sides,
    frame: &Frame<'_>,
    position: impl Fn(u32) -> Point,
    tol: f64,
) -> Option<Cells> {
    let seeds = sides.seeds();
    let mut used = vec![0u8; frame.edge_count];
    let mut ring: Vec<(u32, u32)> = Vec::with_capacity(24);
    let mut cells: Vec<Cell> = Vec::with_capacity(seeds);
    let mut corners: Vec<Point> = Vec::with_capacity(24);
    let mut total_area = 0.0;
    let mut separated = true;
    let tol2 = tol * tol;
    let crack_half = 2 * frame.first_crack;
    let frame_halves = crack_half;
    for seed in 0..seeds {
        let list = sides.of(seed);
        if list.is_empty() {
            continue;
        }
        chain(list, frame, crack_half, &mut ring)?;
        let k = ring.len();
        if k < 3 {
            return None;
        }
        corners.clear();
        corners.extend(ring.iter().map(|&(v, _)| position(v)));
        // Strictly convex, counter-clockwise; each half-edge once.
        for i in 0..k {
            let (a, b, c) = (corners[i], corners[(i + 1) % k], corners[(i + 2) % k]);
            if orient(a, b, c) <= 0.0 {
                return None;
            }
            // Conservative separation: `c`'s distance to the line of the
            // side before it, and `a`'s to the side after it (for a convex
            // ring the nearest sides a vertex is not on).
            // Squared, to spare the square roots: cross < tol·|side|.
            let ab = b - a;
            let bc = c - b;
            let cross = ab.cross(c - a);
            let side2 = ab.dot(ab).max(bc.dot(bc));
            if cross <= 0.0 || cross * cross < tol2 * side2 {
                separated = false;
            }
            let (half, bit) = (ring[i].1, 1u8 << (ring[i].1 & 1));
            let slot = &mut used[(half >> 1) as usize];
            if *slot & bit != 0 {
                return None;
            }
            *slot |= bit;
        }
        // The ring from the origin of its lowest half-edge, as the face
        // walk would give it.
        let start = (0..k).min_by_key(|&i| ring[i].1).unwrap_or(0);
        let key = ring[start].1;
        let mut outer = Vec::with_capacity(k);
        outer.extend_from_slice(&corners[start..]);
        outer.extend_from_slice(&corners[..start]);
        let mut frame_contact = 0.0;
        for j in 0..k {
            if ring[(start + j) % k].1 < frame_halves {
                frame_contact += outer[j].distance(outer[(j + 1) % k]);
            }
        }
        let area = ring_area(&outer);
        total_area += area;
        cells.push(Cell {
            key,
            outer,
            area,
            frame_contact,
        });
    }
    // Frame pieces on one side (counter-clockwise), cracks on both.
    let first_crack = frame.first_crack as usize;
    let frame_ok = used[..first_crack].iter().all(|&u| u == 1);
    let cracks_ok = used[first_crack..].iter().all(|&u| u == 3);
    (frame_ok && cracks_ok).then_some(Cells {
        cells,
        area: total_area,
        separated,
        edge_count: frame.edge_count,
    })
}

/// Chains a cell's `list` of sides into `ring` ((vertex, half-edge) pairs,
/// counter-clockwise): each side is followed by the side starting where it
/// ends, or, where it leaves the pane, by the frame pieces up to where the
/// next side comes back in. `None` when the sides do not make one closed
/// ring.
fn chain(
    list: &[CellSide],
    frame: &Frame<'_>,
    crack_half: u32,
    ring: &mut Vec<(u32, u32)>,
) -> Option<()> {
    ring.clear();
    let starting = |at: u32| list.iter().position(|s| s.from == at);
    let mut current = 0;
    for visited in 1..=list.len() {
        let side = list[current];
        ring.push((side.from, crack_half + side.half));
        let mut at = side.to;
        let mut next = starting(at);
        let mut run = 0;
        while next.is_none() {
            let (v, id) = *frame.next.get(at as usize)?;
            if v == NONE || run == FRAME_RUN {
                return None;
            }
            ring.push((at, 2 * id));
            at = v;
            run += 1;
            next = starting(at);
        }
        current = next?;
        if current == 0 {
            return (visited == list.len()).then_some(());
        }
    }
    None
}

impl Cells {
    /// The fragments, in key order (as the face walk numbers faces).
    pub fn fragments(mut self) -> Faces {
        // Keys are distinct half-edges: each cell goes straight to its
        // place in key order.
        let mut by_key = vec![NONE; 2 * self.edge_count];
        for (i, cell) in self.cells.iter().enumerate() {
            by_key[cell.key as usize] = i as u32;
        }
        let mut keys = Vec::with_capacity(self.cells.len());
        let mut fragments = Vec::with_capacity(self.cells.len());
        for &i in by_key.iter().filter(|&&i| i != NONE) {
            let cell = &mut self.cells[i as usize];
            let fragment = Fragment {
                id: fragments.len() as u32,
                outer: std::mem::take(&mut cell.outer),
                holes: Vec::new(),
                cracks: Vec::new(),
                area: cell.area,
                frame_contact: cell.frame_contact,
                loose: cell.frame_contact == 0.0,
                triangles: Triangles::default(),
            };
            keys.push(cell.key);
            fragments.push(fragment);
        }
        Faces { keys, fragments }
    }
}
