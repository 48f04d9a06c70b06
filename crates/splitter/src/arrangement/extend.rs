//! Growing a crack by one straight segment.

use super::candidates::{gather_close, Bounds, Candidates, Near, Scratch};
use super::clearance::{fan_crowds, fan_overlaps};
use super::{Arrangement, EdgeId, EdgeKind, Formation, Front, VertexId};
use crate::frame_box::FrameBox;
use crate::geometry::{closest_on_segment, on_segment, orient, segments_cross, Point};
use crate::tolerance::{CLOSE, FAN_END, FAN_REACH, SEPARATION, SNAP_REACH};

/// The result of [`Arrangement::extend`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// The segment was added and ends at a new free vertex: the crack may go on.
    Open(VertexId),
    /// The segment met an existing crack or the frame and joined it at this
    /// vertex: the crack stops here.
    Joined(VertexId),
    /// Nothing was added: the direction runs along an existing edge, leaves
    /// the pane, or is shorter than the tolerance. The crack stops.
    Blocked,
}

/// The first thing a new segment meets.
#[derive(Clone, Copy, Debug)]
enum Hit {
    /// A vertex lies within the tolerance of the segment.
    Vertex(VertexId),
    /// The segment crosses the interior of an edge at `at`.
    Edge(EdgeId, Point),
}

impl Hit {
    /// True when this hit, at `t` along the segment (0 at its start, 1 at
    /// its end), comes before `other` at `other_t`: the smaller `t`; at
    /// an equal `t` a vertex before an edge, then the smaller id. A total
    /// order on the hits, so the one kept does not depend on the order the
    /// broad phase lists the candidates in.
    fn precedes(self, t: f64, other: Hit, other_t: f64) -> bool {
        let rank = |h: Hit| match h {
            Hit::Vertex(v) => (0u8, v.0),
            Hit::Edge(e, _) => (1u8, e.0),
        };
        t < other_t || (t == other_t && rank(self) < rank(other))
    }
}

impl Arrangement {
    /// Grows a crack from vertex `from` straight towards `to` (metres).
    ///
    /// The segment is clipped to the pane, then at the first vertex or edge
    /// it meets (by exact predicates); an edge that is hit is split there.
    /// A segment ending within the tolerance of a vertex or an edge joins it.
    /// Before anything is changed, the new edge is checked to cross nothing:
    /// if it would (only conceivable for near-degenerate input), nothing is
    /// added and the result is [`Step::Blocked`].
    ///
    /// A `from` that is not a vertex of this arrangement, or a `to` that is
    /// not finite, adds nothing ([`Step::Blocked`]).
    ///
    /// The new crack edge is strike 0's, its front starting at `from`
    /// ([`Arrangement::extend_front`] says whose and how far it has run).
    pub fn extend(&mut self, from: VertexId, to: Point) -> Step {
        self.extend_front(from, to, Front::default())
    }

    /// [`Arrangement::extend`] for a crack whose front is at `front` when
    /// it leaves `from`: the new edge records it (see [`Formation`]), its
    /// far end reached that much farther on.
    pub fn extend_front(&mut self, from: VertexId, to: Point, front: Front) -> Step {
        let mut scratch = self.take_scratch();
        let step = self.add_segment(from, to, front, &mut scratch);
        self.put_scratch(scratch);
        step
    }

    /// [`Arrangement::extend_front`], gathering into the buffers `s`.
    fn add_segment(&mut self, from: VertexId, to: Point, front: Front, s: &mut Scratch) -> Step {
        if !to.is_finite() || from.0 as usize >= self.vertices.len() {
            return Step::Blocked;
        }
        let a = self.position(from);
        let Some(p) = self.clip_to_pane(a, to) else {
            return Step::Blocked;
        };
        let tol = self.tolerance;
        self.gather_near(a, p, &mut s.near);
        if !self.pane.is_rectangle() && !self.points_inward(from, a, p, s.near.all()) {
            return Step::Blocked;
        }

        let len = a.distance(p);
        let near_p = Bounds::of(p, p).grown(tol);
        let lim = tol * len;
        let mut best: Option<(f64, Hit)> = None;
        let mut end_on: Option<(f64, EdgeId)> = None;
        let consider = |t: f64, hit: Hit, best: &mut Option<(f64, Hit)>| {
            if best.is_none_or(|(bt, b)| hit.precedes(t, b, bt)) {
                *best = Some((t, hit));
            }
        };
        let mut runs_along = false;
        // Whether an edge at `from` may crowd the new edge (see
        // `fan_crowds`); most are ruled out by a bound on |o| alone, as the
        // edge's length is at most `w + h`.
        let mut fan_close = false;
        let span = self.pane.width + self.pane.height;
        let fan_bound = (FAN_REACH * tol * len).max(FAN_END * tol * span);
        for &Near { id, edge, u, v } in s.near.all() {
            let e = EdgeId(id);
            if edge.a == from || edge.b == from {
                // An edge at `from` can only be met by running along it:
                // exactly, or within the tolerance (the nearer far end
                // within the tolerance of the other edge; both bounds on
                // |o| then hold, as both lengths are at most `w + h`).
                let other = if edge.a == from { v } else { u };
                let o = orient(a, p, other);
                if o.abs() <= fan_bound.max(tol * span) {
                    runs_along |= o == 0.0 && (other - a).dot(p - a) > 0.0;
                    runs_along |= fan_overlaps(a, other, p, o, tol);
                    fan_close |= fan_crowds(other - a, p - a, o, tol);
                }
                continue;
            }
            // Signed distances (times `len`) of the edge's ends from the
            // line a → p; an edge wholly farther than the tolerance on one
            // side can neither touch nor cross the segment.
            let o1 = orient(a, p, u);
            let o2 = orient(a, p, v);
            if (o1 > lim && o2 > lim) || (o1 < -lim && o2 < -lim) {
                continue;
            }
            for (w, wp, o) in [(edge.a, u, o1), (edge.b, v, o2)] {
                if o.abs() <= lim {
                    let (t, d) = closest_on_segment(a, p, wp);
                    if d <= tol && t * len > tol {
                        consider(t, Hit::Vertex(w), &mut best);
                    } else if d < SEPARATION * tol && w != from && wp.distance(a) > tol {
                        // Too near the start along the segment to be its
                        // hit, yet beside it: the segment passes closer
                        // than half the tolerance to a vertex (campaign
                        // seed 16, case 8893). The claim no longer holds.
                        self.separated = false;
                    }
                }
            }
            let straddles = (o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0);
            let o3 = if straddles { orient(u, v, a) } else { 0.0 };
            let o4 = if straddles { orient(u, v, p) } else { 0.0 };
            if (o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0) {
                let t = (o3 / (o3 - o4)).clamp(0.0, 1.0);
                consider(t, Hit::Edge(e, a + (p - a) * t), &mut best);
            } else if near_p.overlaps(&Bounds::of(u, v)) {
                let (_, d) = closest_on_segment(u, v, p);
                if d <= tol && end_on.is_none_or(|(bd, be)| (d, e) < (bd, be)) {
                    end_on = Some((d, e));
                }
            }
        }

        // Vertices on no edge are in no grid cell: each is met like an
        // edge's end.
        for &w in &self.lone {
            let wp = self.vertices[w.0 as usize];
            if w != from && orient(a, p, wp).abs() <= lim {
                let (t, d) = closest_on_segment(a, p, wp);
                if d <= tol && t * len > tol {
                    consider(t, Hit::Vertex(w), &mut best);
                }
            }
        }
        if runs_along {
            return Step::Blocked;
        }
        let hit = match (best, end_on) {
            (Some((_, hit)), _) => Some(hit),
            (None, Some((_, e))) => {
                let [u, v] = self.segment(e);
                let (t, _) = closest_on_segment(u, v, p);
                Some(Hit::Edge(e, u + (v - u) * t))
            }
            (None, None) => None,
        };
        match hit {
            None => {
                // Nothing crossed a → p and no vertex is near it: clear.
                let w = self.push_vertex(p);
                self.push_edge(from, w, EdgeKind::Crack, Formation::grown(front, len));
                if fan_close {
                    self.note_fan(from, w, s.near.all());
                }
                Step::Open(w)
            }
            Some(Hit::Vertex(w)) => self.join_vertex(from, w, front, fan_close, s),
            Some(Hit::Edge(e, x)) => {
                gather_close(s.near.all(), x, tol, &mut s.close);
                let edge = self.edges[e.0 as usize];
                for w in [edge.a, edge.b] {
                    if self.position(w).distance(x) <= tol {
                        return self.join_vertex(from, w, front, fan_close, s);
                    }
                }
                // A split point that would sit within the tolerance of a
                // third edge (where `e` meets it at a small angle) is moved
                // onto the nearest vertex there instead, or refused: no
                // vertex is ever left closer than the tolerance to an edge
                // it is not on.
                if let Some(w) = self.crowding(e, x, &s.close) {
                    return match w {
                        Some(w) => self.join_vertex(from, w, front, fan_close, s),
                        None => Step::Blocked,
                    };
                }
                if !self.is_clear(from, a, x, Some(e), &mut s.near)
                    || !self.split_is_clear(e, x, &s.close)
                {
                    return Step::Blocked;
                }
                let m = self.split_edge(e, x);
                let formation = Formation::grown(front, a.distance(x));
                self.push_edge(from, m, EdgeKind::Crack, formation);
                self.note_clearance(from, m, &s.close);
                if fan_close {
                    self.note_fan(from, m, s.near.all());
                }
                Step::Joined(m)
            }
        }
    }

    /// When some near edge other than `e` passes within the tolerance of `x`
    /// (a point on `e`), returns the vertex to join instead: the nearest
    /// endpoint of `e` or of such an edge within `SNAP_REACH` tolerances of
    /// `x`, or `Some(None)` when there is none. `None` when `x` is clear.
    ///
    /// Of vertices at the same distance, the one with the smaller id: the
    /// order the candidates come in decides nothing.
    ///
    /// Looks at `close`, the candidates gathered around `x`.
    fn crowding(&self, e: EdgeId, x: Point, close: &[Near]) -> Option<Option<VertexId>> {
        let tol = self.tolerance;
        let near_x = Bounds::of(x, x).grown(tol);
        let mut crowded = false;
        let edge = self.edges[e.0 as usize];
        let ends = [edge.a, edge.b].map(|w| (self.position(w).distance(x), w));
        let mut best = Some(if ends[1] < ends[0] { ends[1] } else { ends[0] });
        for n in close {
            if n.id == e.0 || !near_x.overlaps(&Bounds::of(n.u, n.v)) {
                continue;
            }
            if closest_on_segment(n.u, n.v, x).1 < tol {
                crowded = true;
                for (w, wp) in [(n.edge.a, n.u), (n.edge.b, n.v)] {
                    let d = wp.distance(x);
                    if best.is_none_or(|(bd, bw)| (d, w) < (bd, bw)) {
                        best = Some((d, w));
                    }
                }
            }
        }
        crowded.then(|| best.filter(|(d, _)| *d <= SNAP_REACH * tol).map(|(_, w)| w))
    }

    /// Joins `from` to the existing vertex `w` with a new crack edge, unless
    /// they are already joined or the edge would cross something.
    /// `front`: the crack's front at `from`. `fan_close`: an edge at `from`
    /// may crowd the new edge (see [`Arrangement::note_fan`]). `s`: the
    /// candidates gathered along the segment aimed from `from`.
    fn join_vertex(
        &mut self,
        from: VertexId,
        w: VertexId,
        front: Front,
        fan_close: bool,
        s: &mut Scratch,
    ) -> Step {
        let (a, q) = (self.position(from), self.position(w));
        gather_close(s.near.all(), q, self.tolerance, &mut s.close);
        let already = s.close.iter().any(|n| {
            let e = n.edge;
            (e.a == from && e.b == w) || (e.a == w && e.b == from)
        });
        if already || w == from || !self.is_clear(from, a, q, None, &mut s.near) {
            return Step::Blocked;
        }
        let formation = Formation::grown(front, a.distance(q));
        self.push_edge(from, w, EdgeKind::Crack, formation);
        self.note_clearance(from, w, &s.close);
        if fan_close {
            self.note_fan(from, w, s.near.all());
        }
        Step::Joined(w)
    }

    /// True when the segment `a q` from vertex `from` would cross no
    /// edge, pass through no vertex, and pass no vertex closer than half
    /// the tolerance away from its ends. `ignore` is an edge that is about
    /// to be split at `q`.
    ///
    /// `q` is the first hit on the segment `near` was gathered along from
    /// `a`, moved onto the vertex or edge it hit: by at most the tolerance, or up to
    /// [`SNAP_REACH`] tolerances when a crowded split point was moved to a
    /// vertex. Every edge that crosses `a q` comes within the candidate
    /// reach of the gathered segment when `q` lies within two tolerances
    /// of it (distance to a segment is convex along `a q`); otherwise the
    /// candidates are gathered again along `a q`. All candidates are
    /// tested: one crossing `a q` near `a` need not come near `q` (a
    /// vertex within the tolerance of `a` but not `a`, or one hit no
    /// earlier than `q` because it lies within the tolerance of `a` along
    /// the segment).
    ///
    /// A vertex near the segment would have been its first hit had the
    /// segment been aimed along `a q`; only a snapped end swings the edge
    /// onto one, which would leave a sliver thinner than the tolerance:
    /// refused. (Vertices within the tolerance of `a` or `q` are those
    /// points themselves.)
    fn is_clear(
        &mut self,
        from: VertexId,
        a: Point,
        q: Point,
        ignore: Option<EdgeId>,
        near: &mut Candidates,
    ) -> bool {
        let tol = self.tolerance;
        if a.distance(q) <= tol {
            return false;
        }
        let [g0, g1] = near.along;
        if g0 != a || closest_on_segment(g0, g1, q).1 > CLOSE * tol {
            self.gather_near(a, q, near);
        }
        let limit = SEPARATION * tol;
        let span = Bounds::of(a, q).grown(limit);
        // Cheapest test first: most ends lie outside the span (a vertex on
        // `a q` lies inside it too).
        let in_the_way = |w: VertexId, wp: Point| {
            span.overlaps(&Bounds::of(wp, wp))
                && w != from
                && wp != q
                && (on_segment(a, q, wp)
                    || (closest_on_segment(a, q, wp).1 < limit
                        && wp.distance(a) > tol
                        && wp.distance(q) > tol))
        };
        let position = |w: VertexId| self.vertices[w.0 as usize];
        if self.lone.iter().any(|&w| in_the_way(w, position(w))) {
            return false;
        }
        // An edge with both ends strictly on one side of the line of `a q`
        // and farther than twice `limit` from it cannot cross `a q`, and
        // neither end is in the way: skip it before the exact tests. (The
        // cross products' rounding, a few ulps of the pane's size times
        // |a q|, is far below the margin of tol·|a q|, so their signs are
        // the exact orientations' and the ends are beyond `limit` however
        // the distances round.)
        let d = q - a;
        let margin2 = (2.0 * limit) * (2.0 * limit) * d.dot(d);
        let side = |p: Point| {
            let c = d.cross(p - a);
            (c * c > margin2).then_some(c > 0.0)
        };
        near.all().iter().all(|&Near { id, edge, u, v }| {
            if Some(EdgeId(id)) == ignore || !span.overlaps(&Bounds::of(u, v)) {
                return true;
            }
            if let (Some(su), Some(sv)) = (side(u), side(v)) {
                if su == sv {
                    return true;
                }
            }
            !segments_cross(a, q, u, v) && !in_the_way(edge.a, u) && !in_the_way(edge.b, v)
        })
    }

    /// True when splitting edge `e` at `x` leaves both halves crossing
    /// nothing among the candidates near `x`.
    ///
    /// The halves differ from the edge by a sliver of rounding width at `x`;
    /// an edge that does not cross `e` and keeps its ends away from `e` can
    /// only cross a half by passing near `x` (`close`, the candidates
    /// gathered around `x`).
    fn split_is_clear(&self, e: EdgeId, x: Point, close: &[Near]) -> bool {
        let edge = self.edges[e.0 as usize];
        let (u, v) = (self.position(edge.a), self.position(edge.b));
        close.iter().all(|&Near { id, u: p, v: q, .. }| {
            id == e.0 || (!segments_cross(u, x, p, q) && !segments_cross(x, v, p, q))
        })
    }

    /// Clips the segment `a → to` to the pane's bounding box (for a pane
    /// with an outline, the outline's frame edges stop it further on, as
    /// any edge does; see [`Arrangement::points_inward`]). Returns the end
    /// point, with a coordinate set exactly on the border where it was cut,
    /// or `None` when less than the tolerance of it is inside.
    fn clip_to_pane(&self, a: Point, to: Point) -> Option<Point> {
        if self.pane.in_box(to) {
            return (a.distance(to) > self.tolerance).then_some(to);
        }
        // `a` is in the box, so the clip enters at 0; it leaves where the
        // segment crosses a side, or at `to`.
        let frame = FrameBox::of(&self.pane);
        let (_, (t, side)) = frame.clip(a, to)?;
        let p = a + (to - a) * t;
        let p = match side {
            Some(side) => frame.onto(side, p),
            None => frame.clamp(p),
        };
        (a.distance(p) > self.tolerance).then_some(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arrangement::BroadPhase;
    use crate::pane::Pane;

    fn unit_pane() -> Arrangement {
        Arrangement::new(&Pane::new(1.0, 1.0, 0.006), 0.1, BroadPhase::Grid).unwrap()
    }

    #[test]
    fn a_crack_stops_on_the_frame() {
        let mut arr = unit_pane();
        let c = arr.insert_point(Point::new(0.5, 0.5)).unwrap();
        let step = arr.extend(c, Point::new(2.0, 0.5));
        let Step::Joined(v) = step else {
            panic!("{step:?}")
        };
        assert_eq!(arr.position(v), Point::new(1.0, 0.5));
        assert!(arr.validate().is_ok());
    }

    #[test]
    fn axis_aligned_cracks_cross_detected_and_split() {
        // The report's multiples-of-90-degrees bug: must join, not pass.
        let mut arr = unit_pane();
        let a = arr.insert_point(Point::new(0.5, 0.2)).unwrap();
        assert!(matches!(arr.extend(a, Point::new(0.5, 0.8)), Step::Open(_)));
        let b = arr.insert_point(Point::new(0.2, 0.5)).unwrap();
        let Step::Joined(m) = arr.extend(b, Point::new(0.8, 0.5)) else {
            panic!()
        };
        assert_eq!(arr.position(m), Point::new(0.5, 0.5));
        assert_eq!(arr.crack_count(), 3);
        assert!(arr.validate().is_ok());
    }

    #[test]
    fn bad_input_adds_nothing() {
        let mut arr = unit_pane();
        assert_eq!(arr.insert_point(Point::new(f64::NAN, 0.5)), None);
        assert_eq!(arr.insert_point(Point::new(1.5, 0.5)), None);
        assert_eq!(
            arr.extend(VertexId(999), Point::new(0.5, 0.5)),
            Step::Blocked
        );
        assert_eq!(
            arr.extend(VertexId(0), Point::new(f64::INFINITY, 0.5)),
            Step::Blocked
        );
        let bad = Pane::new(f64::NAN, 1.0, 0.006);
        assert!(Arrangement::new(&bad, 0.1, BroadPhase::Grid).is_err());
        let pane = Pane::new(1.0, 1.0, 0.006);
        assert!(Arrangement::new(&pane, 0.0, BroadPhase::Grid).is_err());
        assert!(Arrangement::new(&pane, f64::NAN, BroadPhase::Grid).is_err());
        assert!(arr.validate().is_ok());
    }

    #[test]
    fn running_along_an_edge_is_blocked() {
        let mut arr = unit_pane();
        let corner = VertexId(0);
        assert_eq!(arr.extend(corner, Point::new(0.5, 0.0)), Step::Blocked);
        // Leaving the pane from its border is blocked too.
        let edge_point = arr.insert_point(Point::new(0.5, 0.0)).unwrap();
        assert_eq!(arr.extend(edge_point, Point::new(0.5, -0.3)), Step::Blocked);
        assert!(arr.validate().is_ok());
    }

    #[test]
    fn ending_near_a_vertex_snaps_to_it() {
        let mut arr = unit_pane();
        let a = arr.insert_point(Point::new(0.2, 0.2)).unwrap();
        let Step::Open(v) = arr.extend(a, Point::new(0.4, 0.4)) else {
            panic!()
        };
        let b = arr.insert_point(Point::new(0.6, 0.2)).unwrap();
        let near = Point::new(0.4 + 1e-9, 0.4 - 1e-9);
        assert_eq!(arr.extend(b, near), Step::Joined(v));
        assert!(arr.validate().is_ok());
    }

    #[test]
    fn an_exact_tie_goes_to_the_smaller_id_whatever_the_broad_phase() {
        // Two crack ends 1e-7 m either side of y = 0.5 (the tolerance is
        // 1.41e-7 m): a crack along y = 0.5 passes within the tolerance of
        // both at exactly the same point along it. The grid lists the later
        // edge first, the all-pairs baseline the earlier one; both must
        // join the vertex with the smaller id.
        for broad_phase in [BroadPhase::Grid, BroadPhase::AllPairs] {
            let pane = Pane::new(1.0, 1.0, 0.006);
            let mut arr = Arrangement::new(&pane, 0.1, broad_phase).unwrap();
            let ends = [(0.2, 0.5 - 1e-7), (0.8, 0.5 + 1e-7)].map(|(y0, y1)| {
                let start = arr.insert_point(Point::new(0.5, y0)).unwrap();
                let Step::Open(end) = arr.extend(start, Point::new(0.5, y1)) else {
                    panic!()
                };
                end
            });
            assert!(ends[0] < ends[1]);
            let a = arr.insert_point(Point::new(0.2, 0.5)).unwrap();
            let step = arr.extend(a, Point::new(0.8, 0.5));
            assert_eq!(step, Step::Joined(ends[0]), "{broad_phase:?}");
            // Between the two ends, the nearer one is taken.
            assert_eq!(arr.insert_point(Point::new(0.5, 0.5 + 4e-8)), Some(ends[1]));
            assert!(arr.validate().is_ok());
        }
    }

    #[test]
    fn grazing_a_vertex_joins_it() {
        let mut arr = unit_pane();
        let a = arr.insert_point(Point::new(0.2, 0.5)).unwrap();
        let Step::Open(v) = arr.extend(a, Point::new(0.5, 0.5)) else {
            panic!()
        };
        // Passes 1e-9 m from v: joins v rather than slipping past it.
        let b = arr.insert_point(Point::new(0.5 + 1e-9, 0.1)).unwrap();
        assert_eq!(arr.extend(b, Point::new(0.5 + 1e-9, 0.9)), Step::Joined(v));
        assert!(arr.validate().is_ok());
    }
}
