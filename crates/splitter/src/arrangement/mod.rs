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

mod buckets;
mod candidates;
mod clearance;
mod extend;
mod front;
mod grid;
mod inward;
mod validate;

use candidates::{gather_close, Near, Scratch};
pub use extend::Step;
pub use front::{Formation, Front};
pub use grid::BroadPhase;

use crate::error::{check_range, Error};
use crate::geometry::Point;
use crate::pane::Pane;
use crate::tolerance::SEPARATION;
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
    /// The first edge not yet listed in the grid, if any: edges from a bulk
    /// insertion ([`Arrangement::insert_planar`]) are listed on the first
    /// grid query or insertion after it, in order, as if listed at once.
    /// Its cracks get their `segs` and `stamps` entries then too.
    unlisted: Option<u32>,
    /// Per-edge visit stamps that deduplicate grid candidates.
    stamps: Vec<u32>,
    stamp: u32,
    /// Endpoint positions of each edge, beside `edges` for fast scans.
    segs: Vec<[Point; 2]>,
    /// Buffers the candidates of an insertion are gathered into (reused
    /// between insertions; nothing is read from them across calls).
    scratch: Scratch,
    /// No vertex lies within half the tolerance of an edge it is not on.
    separated: bool,
    /// Vertices on no edge yet ([`Arrangement::insert_point`] in open
    /// glass): the grid lists edges only, so these are looked at apart.
    /// Usually empty or one (a strike's origin, until its first crack).
    lone: Vec<VertexId>,
    /// How many of `edges` are cracks.
    cracks: usize,
    /// When each edge formed (see [`Formation`]), beside `edges`.
    formations: Vec<Formation>,
}

/// The arrangement's length tolerance as a fraction of the pane's diagonal:
/// points closer than this are one point. 1e-7 of 2 m is 0.2 µm:
/// numerically significant, visually nothing.
pub const RELATIVE_TOLERANCE: f64 = 1e-7;

impl Arrangement {
    /// An uncracked pane: the frame's corners (the rectangle's four, or
    /// the outline's vertices) and the frame edges between them,
    /// counter-clockwise (every frame edge keeps the glass on its left,
    /// also when split). `cell` is the grid's
    /// cell size in metres (about two crack steps works well; any positive
    /// size works). Fails on an invalid pane or a cell that is not a
    /// positive finite number.
    pub fn new(pane: &Pane, cell: f64, broad_phase: BroadPhase) -> Result<Self, Error> {
        pane.validate()?;
        check_range(
            "grid cell",
            cell,
            f64::MIN_POSITIVE,
            f64::MAX,
            "the grid cell must be a positive number of metres",
        )?;
        let diagonal = pane.width.hypot(pane.height);
        let mut arrangement = Arrangement {
            pane: pane.clone(),
            tolerance: RELATIVE_TOLERANCE * diagonal,
            broad_phase,
            vertices: Vec::new(),
            edges: Vec::new(),
            grid: Grid::new(pane.width, pane.height, cell),
            unlisted: None,
            stamps: Vec::new(),
            stamp: 0,
            segs: Vec::new(),
            scratch: Scratch::default(),
            separated: true,
            cracks: 0,
            formations: Vec::new(),
            lone: Vec::new(),
        };
        // The frame: the rectangle's four corners or the outline's
        // vertices, counter-clockwise, and the edges between them.
        let corners: Vec<VertexId> = pane
            .frame()
            .into_iter()
            .map(|c| arrangement.push_vertex(c))
            .collect();
        let n = corners.len();
        for i in 0..n {
            let (a, b) = (corners[i], corners[(i + 1) % n]);
            arrangement.push_edge(a, b, EdgeKind::Frame, Formation::FRAME);
        }
        Ok(arrangement)
    }

    /// True when no vertex lies within half the tolerance of an edge it is
    /// not an endpoint of. Insertion keeps it so in all but near-degenerate
    /// cases and notes when it cannot; [`Arrangement::validate`] checks the
    /// claim. While it holds, rounding coordinates to a grid finer than a
    /// sixth of the tolerance keeps every ring of the arrangement simple.
    pub fn is_well_separated(&self) -> bool {
        self.separated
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
        self.cracks
    }

    /// When each edge formed, indexed by [`EdgeId`] like
    /// [`Arrangement::edges`].
    pub fn formations(&self) -> &[Formation] {
        &self.formations
    }

    /// Makes room for `vertices` more vertices and `edges` more edges
    /// (a hint for bulk growth such as tempered dicing; changes nothing
    /// else).
    pub(crate) fn reserve(&mut self, vertices: usize, edges: usize) {
        self.vertices.reserve(vertices);
        self.edges.reserve(edges);
        self.formations.reserve(edges);
        self.segs.reserve(edges);
        self.stamps.reserve(edges);
        self.grid.reserve(3 * edges);
    }

    fn push_vertex(&mut self, p: Point) -> VertexId {
        self.vertices.push(p);
        VertexId((self.vertices.len() - 1) as u32)
    }

    fn push_edge(
        &mut self,
        a: VertexId,
        b: VertexId,
        kind: EdgeKind,
        formation: Formation,
    ) -> EdgeId {
        self.list_unlisted();
        if !self.lone.is_empty() {
            self.lone.retain(|&v| v != a && v != b);
        }
        let id = self.push_unlisted_edge(a, b, kind, formation);
        self.index_edge(id.0);
        id
    }

    /// Adds an edge without listing it in the grid (the caller lists it,
    /// or leaves it to [`Arrangement::list_unlisted`]).
    fn push_unlisted_edge(
        &mut self,
        a: VertexId,
        b: VertexId,
        kind: EdgeKind,
        formation: Formation,
    ) -> EdgeId {
        let id = self.edges.len() as u32;
        self.edges.push(Edge { a, b, kind });
        self.formations.push(formation);
        self.cracks += (kind == EdgeKind::Crack) as usize;
        self.segs.push([self.position(a), self.position(b)]);
        self.stamps.push(0);
        EdgeId(id)
    }

    /// Lists the edges a bulk insertion left out of the grid, in order.
    /// Every grid query and grid insertion calls this first, so the grid
    /// holds exactly what listing each edge as it came would have put in
    /// it (nothing moves an edge before the next query).
    fn list_unlisted(&mut self) {
        self.cache_ends();
        let Some(first) = self.unlisted.take() else {
            return;
        };
        let count = self.edges.len() - first as usize;
        self.grid.reserve(3 * count);
        for id in first..self.edges.len() as u32 {
            self.index_edge(id);
        }
    }

    /// Gives the edges a bulk insertion left without them their cached
    /// endpoints and visit stamps.
    fn cache_ends(&mut self) {
        let (vertices, edges) = (&self.vertices, &self.edges);
        let ends = |e: &Edge| [vertices[e.a.0 as usize], vertices[e.b.0 as usize]];
        self.segs.extend(edges[self.segs.len()..].iter().map(ends));
        self.stamps.resize(edges.len(), 0);
    }

    /// Moves the second endpoint of edge `e` to vertex `m`.
    fn shorten(&mut self, e: EdgeId, m: VertexId) {
        self.edges[e.0 as usize].b = m;
        self.segs[e.0 as usize][1] = self.position(m);
    }

    /// Edge `e`'s formation split at `at` (a point on it): its part up to
    /// `at` and its part from there.
    fn split_formation(&self, e: EdgeId, at: Point) -> (Formation, Formation) {
        let [a, b] = self.segment(e);
        let formation = self.formations[e.0 as usize];
        formation.split(formation.run_at(a, b, at))
    }

    /// Makes the grid's cells at most `cell` metres (never coarser than
    /// before), re-listing every edge. Growth calls this before a strike
    /// whose cracks are denser than the grid was made for.
    pub fn refine_grid(&mut self, cell: f64) {
        if self.broad_phase == BroadPhase::AllPairs || cell >= self.grid.cell_size() {
            return;
        }
        self.cache_ends();
        self.unlisted = None;
        self.grid = Grid::new(self.pane.width, self.pane.height, cell);
        for id in 0..self.edges.len() as u32 {
            self.index_edge(id);
        }
    }

    /// Adds a whole planar graph at once: tempered dicing's Voronoi cells
    /// (see [`crate::dicing`]). Only on an intact arrangement (the four
    /// corners and frame edges, no crack); returns `false` and changes
    /// nothing otherwise.
    ///
    /// `points` become vertices `4, 5, …` in order. `sides[i]` lists the
    /// vertices on frame side `i` (from corner `i` towards corner
    /// `i + 1`, counter-clockwise), in order: frame edge `i` is split there,
    /// keeping its id for the piece at corner `i`; the other pieces become
    /// new frame edges, side 0's first, in order. Then every `cracks` pair
    /// becomes a crack edge, in order. `separated` says whether the caller
    /// proved every vertex at least half the tolerance from every edge it
    /// is not on.
    ///
    /// Why this is safe without [`Arrangement::extend`]'s checks: the
    /// caller's graph is the dual of a Delaunay triangulation built with
    /// exact predicates, so its edges meet only at shared corners; corners
    /// closer than the tolerance were merged into one, corners within two
    /// tolerances of the frame moved onto it, and the caller has proven every
    /// cell a strictly convex counter-clockwise ring (exact `orient`),
    /// each crack a side of exactly two cells in opposite directions and
    /// each frame piece a side of one, with cell areas summing to the
    /// pane's: a consistently oriented cover of degree one, hence a planar
    /// subdivision. [`Arrangement::validate`] checks all of it again from
    /// scratch (crossings, vertices inside edges, separation).
    ///
    /// The cracks form as a front spreads from `origin` (metres), strike
    /// `strike`'s impact: each end when the front's distance reaches it.
    pub(crate) fn insert_planar(
        &mut self,
        points: &[Point],
        sides: [&[u32]; 4],
        cracks: &[[u32; 2]],
        separated: bool,
        (strike, origin): (u32, Point),
    ) -> bool {
        let rectangle = self.pane.is_rectangle();
        if !rectangle || self.vertices.len() != 4 || self.edges.len() != 4 || self.cracks != 0 {
            return false;
        }
        let frame: usize = sides.iter().map(|s| s.len()).sum();
        self.vertices.reserve(points.len());
        self.edges.reserve(frame + cracks.len());
        self.formations.reserve(frame + cracks.len());
        self.segs.reserve(frame);
        self.stamps.reserve(frame);
        self.vertices.extend_from_slice(points);
        // Listed in the grid on first use: a diced tempered pane is
        // usually never queried again (every piece is loose).
        let first = self.edges.len() as u32;
        for (i, side) in sides.iter().enumerate() {
            let Some(&first) = side.first() else {
                continue;
            };
            self.shorten(EdgeId(i as u32), VertexId(first));
            let end = VertexId(((i + 1) % 4) as u32);
            let chain = side.iter().map(|&v| VertexId(v)).chain([end]);
            for (a, b) in side.iter().map(|&v| VertexId(v)).zip(chain.skip(1)) {
                self.push_unlisted_edge(a, b, EdgeKind::Frame, Formation::FRAME);
            }
        }
        // The cracks in one go; their cached endpoints and stamps wait for
        // the first query ([`Arrangement::cache_ends`]).
        self.edges.extend(cracks.iter().map(|&[a, b]| Edge {
            a: VertexId(a),
            b: VertexId(b),
            kind: EdgeKind::Crack,
        }));
        let vertices = &self.vertices;
        self.formations.extend(cracks.iter().map(|&[a, b]| {
            let (p, q) = (vertices[a as usize], vertices[b as usize]);
            Formation::spread(strike, origin, p, q)
        }));
        self.cracks += cracks.len();
        self.unlisted = Some(first);
        self.separated &= separated;
        true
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

    /// Puts vertices on edge `e` at `points`, in order from its first
    /// endpoint; returns each one's vertex, or `None` where none was put.
    /// The points must lie on the edge (up to rounding), in order, and more
    /// than the tolerance from each other and from the edge's ends. Used
    /// for the points along a crack just grown by [`Arrangement::extend`],
    /// which has already checked that nothing crosses it or has a vertex
    /// within the tolerance of it. The first piece keeps the id `e`; each
    /// piece is listed in the grid once, along its own extent.
    ///
    /// A point is left out when it lies farther than the tolerance from the
    /// edge (its end was moved onto a vertex well off the line it was aimed
    /// along), or within half the tolerance of another edge. Only an edge
    /// sharing an end of `e` at a small angle can come that near: nothing
    /// else has a vertex near `e`, and the distance to an edge at one end
    /// grows along `e` away from that end. So points are tested from the
    /// first until one is clear, and from the last back until one is clear;
    /// the points between them are clear too. A point that near an edge
    /// would make a vertex that rounding to the triangulator's grid puts
    /// on the edge, or across it.
    pub(crate) fn subdivide(&mut self, e: EdgeId, points: &[Point]) -> Vec<Option<VertexId>> {
        let Edge { b, kind, .. } = self.edges[e.0 as usize];
        let [u, v] = self.segment(e);
        let mut keep: Vec<bool> = points
            .iter()
            .map(|&q| crate::geometry::closest_on_segment(u, v, q).1 <= self.tolerance)
            .collect();
        let forward = (0..points.len()).find(|&i| keep[i] && !self.crowds(e, points[i]));
        let first = forward.unwrap_or(points.len());
        let backward = (first..points.len())
            .rev()
            .find(|&i| keep[i] && !self.crowds(e, points[i]));
        let last = backward.map_or(first, |i| i + 1);
        for (i, k) in keep.iter_mut().enumerate() {
            *k &= (first..last).contains(&i);
        }
        let mut made = Vec::with_capacity(points.len());
        let mut piece = e;
        for (&at, keep) in points.iter().zip(keep) {
            if !keep {
                made.push(None);
                continue;
            }
            debug_assert!({
                let [u, v] = self.segment(piece);
                u.distance(at) > self.tolerance && v.distance(at) > self.tolerance
            });
            let (before, after) = self.split_formation(piece, at);
            let m = self.push_vertex(at);
            self.shorten(piece, m);
            self.formations[piece.0 as usize] = before;
            if piece != e {
                self.index_edge(piece.0);
            }
            piece = self.push_unlisted_edge(m, b, kind, after);
            made.push(Some(m));
        }
        if piece != e {
            self.index_edge(piece.0);
        }
        made
    }

    /// True when an edge other than `e` passes within half the tolerance of
    /// `q`.
    fn crowds(&mut self, e: EdgeId, q: Point) -> bool {
        let limit = SEPARATION * self.tolerance;
        let mut scratch = self.take_scratch();
        self.gather_near(q, q, &mut scratch.near);
        gather_close(scratch.near.all(), q, self.tolerance, &mut scratch.close);
        let crowded = scratch
            .close
            .iter()
            .any(|n| n.id != e.0 && crate::geometry::closest_on_segment(n.u, n.v, q).1 < limit);
        self.put_scratch(scratch);
        crowded
    }

    /// Splits edge `e` at `at` (a point on it, away from its ends); returns
    /// the new vertex. The edge keeps its id for the part from its first
    /// endpoint; the rest becomes a new edge of the same kind.
    fn split_edge(&mut self, e: EdgeId, at: Point) -> VertexId {
        let (before, after) = self.split_formation(e, at);
        let m = self.push_vertex(at);
        let Edge { b, kind, .. } = self.edges[e.0 as usize];
        self.shorten(e, m);
        self.formations[e.0 as usize] = before;
        self.push_edge(m, b, kind, after);
        m
    }

    /// Adds the point `p` (on the pane, its edge included) as a vertex and
    /// returns it: an existing vertex within the tolerance (the nearest),
    /// or a new vertex splitting the edge it lies on (the nearest), or a
    /// new free vertex. `None` when `p` is not finite or not on the pane.
    pub fn insert_point(&mut self, p: Point) -> Option<VertexId> {
        if !p.is_finite() || !self.pane.in_box(p) {
            return None;
        }
        let mut scratch = self.take_scratch();
        self.gather_near(p, p, &mut scratch.near);
        let vertex = self.insert_point_among(p, scratch.near.all());
        self.put_scratch(scratch);
        vertex
    }

    /// [`Arrangement::insert_point`] with the candidates `near` gathered
    /// at `p`.
    fn insert_point_among(&mut self, p: Point, near: &[Near]) -> Option<VertexId> {
        let tol = self.tolerance;
        if let Some(&w) = self
            .lone
            .iter()
            .find(|&&w| self.position(w).distance(p) <= tol)
        {
            return Some(w);
        }
        // The nearest vertex within the tolerance, else the nearest edge;
        // at equal distances the smaller id, so the order the candidates
        // come in decides nothing.
        let mut nearest_vertex: Option<(f64, VertexId)> = None;
        let mut nearest_edge: Option<(f64, EdgeId)> = None;
        for &Near { id, edge, u, v } in near {
            for (w, wp) in [(edge.a, u), (edge.b, v)] {
                let d = wp.distance(p);
                if d <= tol && nearest_vertex.is_none_or(|best| (d, w) < best) {
                    nearest_vertex = Some((d, w));
                }
            }
            let (_, d) = crate::geometry::closest_on_segment(u, v, p);
            let e = EdgeId(id);
            if d <= tol && nearest_edge.is_none_or(|best| (d, e) < best) {
                nearest_edge = Some((d, e));
            }
        }
        if let Some((_, w)) = nearest_vertex {
            return Some(w);
        }
        match nearest_edge {
            Some((_, e)) => {
                let [a, b] = self.segment(e);
                let (t, _) = crate::geometry::closest_on_segment(a, b, p);
                let x = a + (b - a) * t;
                let limit = SEPARATION * self.tolerance;
                let crowded = near.iter().any(|n| {
                    n.id != e.0 && crate::geometry::closest_on_segment(n.u, n.v, x).1 < limit
                });
                self.separated &= !crowded;
                Some(self.split_edge(e, x))
            }
            // Off an outline and near none of its edges: not on the pane.
            None if !self.pane.contains(p) => None,
            None => {
                let w = self.push_vertex(p);
                self.lone.push(w);
                Some(w)
            }
        }
    }
}
