//! The candidates of one insertion: the edges the broad phase finds near
//! a segment, with their endpoints, handed to the exact tests as slices.
//!
//! Each query fills a buffer its caller owns ([`Candidates`], reused
//! between insertions through [`Scratch`]); every test takes the
//! candidates it reads as an argument, so none depends on another having
//! run first.

use super::grid::BroadPhase;
use super::{Arrangement, EdgeKind, VertexId};
use crate::geometry::{closest_on_segment, Point};
use crate::tolerance::{CANDIDATE_REACH, CLOSE};

/// A candidate edge that came near the segment being added, with its
/// endpoints' positions.
#[derive(Clone, Copy, Debug)]
pub(super) struct Near {
    pub id: u32,
    pub edge: super::Edge,
    pub u: Point,
    pub v: Point,
}

impl Near {
    /// A placeholder (edge 0 from vertex 0 to itself at the origin).
    pub const NONE: Near = Near {
        id: 0,
        edge: super::Edge {
            a: VertexId(0),
            b: VertexId(0),
            kind: EdgeKind::Frame,
        },
        u: Point::new(0.0, 0.0),
        v: Point::new(0.0, 0.0),
    };
}

/// An axis-aligned box, for cheap rejection before exact tests.
#[derive(Clone, Copy)]
pub(super) struct Bounds {
    lo: Point,
    hi: Point,
}

impl Bounds {
    /// The box spanned by `a` and `b` (finite points). Plain comparisons
    /// rather than `f64::min`/`max`, whose NaN rules cost instructions in
    /// the candidate loops; for finite coordinates the box is the same
    /// (up to the sign of a zero, which no comparison sees).
    #[inline]
    pub fn of(a: Point, b: Point) -> Self {
        let min = |p: f64, q: f64| if p < q { p } else { q };
        let max = |p: f64, q: f64| if p > q { p } else { q };
        Bounds {
            lo: Point::new(min(a.x, b.x), min(a.y, b.y)),
            hi: Point::new(max(a.x, b.x), max(a.y, b.y)),
        }
    }

    pub fn grown(self, d: f64) -> Self {
        Bounds {
            lo: Point::new(self.lo.x - d, self.lo.y - d),
            hi: Point::new(self.hi.x + d, self.hi.y + d),
        }
    }

    /// True when the closed boxes share a point. All four comparisons are
    /// made, with no branch between them: the candidate loops call this
    /// for boxes that miss often and unpredictably.
    #[inline]
    pub fn overlaps(&self, o: &Bounds) -> bool {
        (self.lo.x <= o.hi.x)
            & (o.lo.x <= self.hi.x)
            & (self.lo.y <= o.hi.y)
            & (o.lo.y <= self.hi.y)
    }
}

/// The edges near a segment: every edge that comes within
/// [`CANDIDATE_REACH`] tolerances of its bounding box, once each.
#[derive(Clone, Debug, Default)]
pub(super) struct Candidates {
    /// The segment they were gathered along.
    pub along: [Point; 2],
    /// The edges, in the broad phase's order (which decides nothing),
    /// then slots left from earlier queries: the buffer keeps its length,
    /// so that filling it needs no capacity checks.
    slots: Vec<Near>,
    /// How many of `slots` are this query's candidates.
    len: usize,
    /// The grid cells the query walked (scratch).
    cells: Vec<(u32, u32)>,
    /// The ids of the grid entries walked, the kept ones first (scratch,
    /// of the longest walk's length).
    ids: Vec<u32>,
}

impl Candidates {
    /// The candidates.
    #[inline]
    pub fn all(&self) -> &[Near] {
        &self.slots[..self.len]
    }
}

/// Buffers an insertion gathers into, kept by the arrangement between
/// insertions so that the hot path allocates nothing. Nothing is read from
/// them across calls: each insertion takes them, fills them and gives them
/// back.
#[derive(Clone, Debug, Default)]
pub(super) struct Scratch {
    /// Candidates along the segment being added.
    pub near: Candidates,
    /// The part of `near` close to where the segment ends.
    pub close: Vec<Near>,
}

/// The entries of `near` that come within [`CLOSE`] tolerances of `q`,
/// into `close` (cleared first).
pub(super) fn gather_close(near: &[Near], q: Point, tolerance: f64, close: &mut Vec<Near>) {
    let reach = CLOSE * tolerance;
    let around = Bounds::of(q, q).grown(reach);
    close.clear();
    let within = near.iter().filter(|n| {
        around.overlaps(&Bounds::of(n.u, n.v)) && closest_on_segment(n.u, n.v, q).1 <= reach
    });
    close.extend(within);
}

impl Arrangement {
    /// Takes the arrangement's gathering buffers for one insertion (give
    /// them back with [`Arrangement::put_scratch`]).
    pub(super) fn take_scratch(&mut self) -> Scratch {
        std::mem::take(&mut self.scratch)
    }

    /// Gives back the buffers [`Arrangement::take_scratch`] lent.
    pub(super) fn put_scratch(&mut self, scratch: Scratch) {
        self.scratch = scratch;
    }

    /// Fills `candidates` with every edge that comes within
    /// [`CANDIDATE_REACH`] tolerances of the segment `a b`'s bounding box,
    /// once each, with its endpoints.
    pub(super) fn gather_near(&mut self, a: Point, b: Point, candidates: &mut Candidates) {
        self.list_unlisted();
        candidates.along = [a, b];
        let (slots, cells) = (&mut candidates.slots, &mut candidates.cells);
        let reach = CANDIDATE_REACH * self.tolerance;
        let bounds = Bounds::of(a, b).grown(reach);
        // Plain slices, captured by value: the loop below keeps them in
        // registers rather than reloading each vector through a reference.
        let (edges, segs) = (self.edges.as_slice(), self.segs.as_slice());
        candidates.len = match self.broad_phase {
            // No broad phase at all: every edge goes to the exact tests.
            BroadPhase::AllPairs => {
                slots.clear();
                slots.extend((0..edges.len()).map(|i| Near {
                    id: i as u32,
                    edge: edges[i],
                    u: segs[i][0],
                    v: segs[i][1],
                }));
                slots.len()
            }
            BroadPhase::Grid => {
                self.stamp = self.stamp.wrapping_add(1);
                if self.stamp == 0 {
                    self.stamps.iter_mut().for_each(|s| *s = 0);
                    self.stamp = 1;
                }
                let (stamp, stamps) = (self.stamp, self.stamps.as_mut_slice());
                // Every entry's id is written to the next free slot, and
                // the count moves past it only when it is kept: no branch
                // on the two tests, which fail often and unpredictably
                // (most entries are edges seen already or whose box lies
                // elsewhere). The kept ones come out in the grid's order,
                // and only they are then copied out with their endpoints.
                let ids = &mut candidates.ids;
                let mut kept = 0usize;
                self.grid.cells_near(a, b, reach, cells);
                self.grid.for_each_in(cells, |id| {
                    if kept == ids.len() {
                        ids.push(0);
                    }
                    let i = id as usize;
                    let fresh = stamps[i] != stamp;
                    stamps[i] = stamp;
                    let [u, v] = segs[i];
                    ids[kept] = id;
                    kept += (fresh & bounds.overlaps(&Bounds::of(u, v))) as usize;
                });
                if slots.len() < kept {
                    slots.resize(kept, Near::NONE);
                }
                for (slot, &id) in slots.iter_mut().zip(&ids[..kept]) {
                    let [u, v] = segs[id as usize];
                    let edge = edges[id as usize];
                    *slot = Near { id, edge, u, v };
                }
                kept
            }
        };
    }
}
