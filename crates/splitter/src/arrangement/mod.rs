//! The planar arrangement: the one owner of all crack geometry.
//!
//! Vertices and straight edges in the pane, with the frame's four sides as
//! edges. Every crack segment enters through [`Arrangement::extend`], which
//! clips it at the first thing it meets, splits the edge it hits, and checks
//! with exact predicates that the new edge crosses nothing. So at every
//! moment no two edges cross, and no vertex lies inside an edge.
//!
//! Geometry lives here; the face structure (half-edges, rings) is built from
//! it afterwards by [`crate::fragments`].

mod extend;
mod grid;
mod validate;

pub use extend::Step;
pub use grid::BroadPhase;

use crate::geometry::Point;
use crate::pane::Pane;
use grid::Grid;

/// Index of a vertex in an [`Arrangement`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct VertexId(pub u32);

/// Index of an edge in an [`Arrangement`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct EdgeId(pub u32);

/// What an edge is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EdgeKind {
    /// A piece of the pane's border, held by the frame.
    Frame,
    /// A crack.
    Crack,
}

/// A straight edge between two vertices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    /// First endpoint.
    pub a: VertexId,
    /// Second endpoint.
    pub b: VertexId,
    /// Frame or crack.
    pub kind: EdgeKind,
}

/// Vertices and non-crossing edges covering the pane. See the module docs.
#[derive(Clone, Debug)]
pub struct Arrangement {
    pane: Pane,
    tolerance: f64,
    broad_phase: BroadPhase,
    vertices: Vec<Point>,
    edges: Vec<Edge>,
    grid: Grid,
    /// Per-edge visit stamps that deduplicate grid candidates.
    stamps: Vec<u32>,
    stamp: u32,
    /// Scratch list of candidate edges, reused between insertions.
    candidates: Vec<u32>,
    /// Scratch list of the candidates that came near the last segment.
    near: Vec<extend::Near>,
}

/// The arrangement's length tolerance as a fraction of the pane's diagonal:
/// points closer than this are one point. 1e-7 of 2 m is 0.2 µm:
/// numerically significant, visually nothing.
pub const RELATIVE_TOLERANCE: f64 = 1e-7;

/// How far (in tolerances) from a new segment candidates are gathered: a hit
/// may move the segment's end by one tolerance, and the checks after it look
/// two tolerances around that end.
pub(crate) const CANDIDATE_REACH: f64 = 3.0;

impl Arrangement {
    /// An uncracked pane: four corners, four frame edges. `cell` is the grid's
    /// cell size in metres (about two crack steps works well).
    pub fn new(pane: &Pane, cell: f64, broad_phase: BroadPhase) -> Self {
        let diagonal = pane.width.hypot(pane.height);
        let mut arrangement = Arrangement {
            pane: *pane,
            tolerance: RELATIVE_TOLERANCE * diagonal,
            broad_phase,
            vertices: Vec::new(),
            edges: Vec::new(),
            grid: Grid::new(pane.width, pane.height, cell),
            stamps: Vec::new(),
            stamp: 0,
            candidates: Vec::new(),
            near: Vec::new(),
        };
        let corners = pane.corners().map(|c| arrangement.push_vertex(c));
        for i in 0..4 {
            arrangement.push_edge(corners[i], corners[(i + 1) % 4], EdgeKind::Frame);
        }
        arrangement
    }

    /// The pane this arrangement covers.
    pub fn pane(&self) -> &Pane {
        &self.pane
    }

    /// Points closer than this many metres are treated as one.
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// All vertex positions, indexed by [`VertexId`].
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// All edges, indexed by [`EdgeId`].
    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }

    /// Position of vertex `v`.
    pub fn position(&self, v: VertexId) -> Point {
        self.vertices[v.0 as usize]
    }

    /// The two endpoint positions of edge `e`.
    pub fn segment(&self, e: EdgeId) -> [Point; 2] {
        let edge = self.edges[e.0 as usize];
        [self.position(edge.a), self.position(edge.b)]
    }

    /// Number of crack edges.
    pub fn crack_count(&self) -> usize {
        self.edges
            .iter()
            .filter(|e| e.kind == EdgeKind::Crack)
            .count()
    }

    fn push_vertex(&mut self, p: Point) -> VertexId {
        self.vertices.push(p);
        VertexId((self.vertices.len() - 1) as u32)
    }

    fn push_edge(&mut self, a: VertexId, b: VertexId, kind: EdgeKind) -> EdgeId {
        let id = self.edges.len() as u32;
        self.edges.push(Edge { a, b, kind });
        self.stamps.push(0);
        self.index_edge(id);
        EdgeId(id)
    }

    /// Makes the grid's cells at most `cell` metres (never coarser than
    /// before), re-listing every edge. Growth calls this before a strike
    /// whose cracks are denser than the grid was made for.
    pub fn refine_grid(&mut self, cell: f64) {
        if self.broad_phase == BroadPhase::AllPairs || cell >= self.grid.cell_size() {
            return;
        }
        self.grid = Grid::new(self.pane.width, self.pane.height, cell);
        for id in 0..self.edges.len() as u32 {
            self.index_edge(id);
        }
    }

    /// Lists edge `id` in the grid under its current geometry.
    fn index_edge(&mut self, id: u32) {
        if self.broad_phase == BroadPhase::AllPairs {
            return;
        }
        let [p, q] = self.segment(EdgeId(id));
        self.grid.insert(id, p, q, self.tolerance);
    }

    /// The most recently added edge (the one an [`Arrangement::extend`] that
    /// added something just made).
    pub fn last_edge(&self) -> EdgeId {
        EdgeId(self.edges.len() as u32 - 1)
    }

    /// Puts a vertex on edge `e` at `at`, which must lie on the edge (up to
    /// rounding) and more than the tolerance from its ends; returns it.
    /// Used for points along a crack just grown through [`Arrangement::extend`],
    /// which has already checked that nothing comes within the tolerance of
    /// it. The part from the edge's first endpoint keeps the id; the rest is
    /// the new [`Arrangement::last_edge`].
    pub(crate) fn subdivide(&mut self, e: EdgeId, at: Point) -> VertexId {
        debug_assert!({
            let [u, v] = self.segment(e);
            let (_, d) = crate::geometry::closest_on_segment(u, v, at);
            d <= self.tolerance
                && u.distance(at) > self.tolerance
                && v.distance(at) > self.tolerance
        });
        self.split_edge(e, at)
    }

    /// Splits edge `e` at `at` (a point on it, away from its ends); returns
    /// the new vertex. The edge keeps its id for the part from its first
    /// endpoint; the rest becomes a new edge of the same kind.
    fn split_edge(&mut self, e: EdgeId, at: Point) -> VertexId {
        let m = self.push_vertex(at);
        let Edge { b, kind, .. } = self.edges[e.0 as usize];
        self.edges[e.0 as usize].b = m;
        self.push_edge(m, b, kind);
        m
    }

    /// Fills `self.candidates` with each edge that may come within
    /// [`CANDIDATE_REACH`] tolerances of the segment `a b`, once.
    fn gather_candidates(&mut self, a: Point, b: Point) {
        let mut candidates = std::mem::take(&mut self.candidates);
        candidates.clear();
        match self.broad_phase {
            BroadPhase::AllPairs => candidates.extend(0..self.edges.len() as u32),
            BroadPhase::Grid => {
                self.stamp = self.stamp.wrapping_add(1);
                if self.stamp == 0 {
                    self.stamps.iter_mut().for_each(|s| *s = 0);
                    self.stamp = 1;
                }
                let (stamp, stamps) = (self.stamp, &mut self.stamps);
                let reach = CANDIDATE_REACH * self.tolerance;
                self.grid.for_each(a, b, reach, |e| {
                    if stamps[e as usize] != stamp {
                        stamps[e as usize] = stamp;
                        candidates.push(e);
                    }
                });
            }
        }
        self.candidates = candidates;
    }

    /// Adds the point `p` (on the pane) as a vertex and returns it: an
    /// existing vertex within the tolerance, or a new vertex splitting the
    /// edge it lies on, or a new free vertex.
    pub fn insert_point(&mut self, p: Point) -> VertexId {
        let p = Point::new(
            p.x.clamp(0.0, self.pane.width),
            p.y.clamp(0.0, self.pane.height),
        );
        self.gather_candidates(p, p);
        let tol = self.tolerance;
        let mut nearest_edge: Option<(f64, EdgeId)> = None;
        for i in 0..self.candidates.len() {
            let e = EdgeId(self.candidates[i]);
            let edge = self.edges[e.0 as usize];
            for v in [edge.a, edge.b] {
                if self.position(v).distance(p) <= tol {
                    return v;
                }
            }
            let [a, b] = self.segment(e);
            let (_, d) = crate::geometry::closest_on_segment(a, b, p);
            if d <= tol && nearest_edge.is_none_or(|(best, _)| d < best) {
                nearest_edge = Some((d, e));
            }
        }
        match nearest_edge {
            Some((_, e)) => {
                let [a, b] = self.segment(e);
                let (t, _) = crate::geometry::closest_on_segment(a, b, p);
                self.split_edge(e, a + (b - a) * t)
            }
            None => self.push_vertex(p),
        }
    }
}
