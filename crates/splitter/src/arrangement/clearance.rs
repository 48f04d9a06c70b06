//! Keeping the [well-separated](Arrangement::is_well_separated) claim
//! honest: after a crack edge is added, the places where a vertex may have
//! come within half the tolerance of an edge are checked, and the claim is
//! dropped when one has.

use super::candidates::Near;
use super::{Arrangement, VertexId};
use crate::geometry::{closest_on_segment, Point};
use crate::tolerance::{FAN_END, FAN_REACH, SEPARATION};

/// True when the edge from a segment's start `a` to `a + d` may crowd the
/// new edge aimed from `a` at `a + e`, where `o` is
/// `orient(a, a + e, a + d)` and `tol` the tolerance: its far end
/// lies within `FAN_REACH` tolerances of the line the segment was aimed
/// along, or the aimed end within `FAN_END` tolerances of the edge's line,
/// and the edge does not point away behind `a`. (An edge behind `a` is
/// its length from anything on a new edge that goes forward, or that
/// ends, snapped, at most about `FAN_REACH` tolerances from `a`; three
/// times that leaves room.) Only then can [`Arrangement::note_fan`] find
/// it crowded. Rarely called, so out of line.
#[cold]
#[inline(never)]
pub(super) fn fan_crowds(d: Point, e: Point, o: f64, tol: f64) -> bool {
    let (o2, dd, ee) = (o * o, d.dot(d), e.dot(e));
    let (reach, end) = (FAN_REACH * tol, FAN_END * tol);
    let near_line = o2 <= reach * reach * ee || o2 <= end * end * dd;
    let behind = 3.0 * reach;
    near_line && (d.dot(e) > 0.0 || dd <= behind * behind)
}

/// True when the edge from `a` to `other` and the new segment from `a`
/// to `p` (with `o = orient(a, p, other)`) run along each other within the
/// tolerance `tol`: they leave `a` on the same side, and the far end of one
/// lies within `tol` of the other. Points that close are one point, so the
/// new segment would double the edge: [`Arrangement::extend`] refuses it
/// as it refuses a segment exactly along an edge. (Added, it would leave a
/// sliver thinner than the tolerance, and subdividing it could put a
/// rounded point across the edge.) Rarely called, so out of line.
#[cold]
#[inline(never)]
pub(super) fn fan_overlaps(a: Point, other: Point, p: Point, o: f64, tol: f64) -> bool {
    let (d, e) = (other - a, p - a);
    let forward = d.dot(e) > 0.0;
    // |o| is the distance of each far end from the other's line times the
    // other's length: a cheap bound before the exact distances.
    let bound = tol * d.length().max(e.length());
    forward
        && o.abs() <= bound
        && (closest_on_segment(a, p, other).1 <= tol || closest_on_segment(a, other, p).1 <= tol)
}

impl Arrangement {
    /// After a crack edge `from → to` was added that ends where `close`
    /// was gathered: if a vertex of another edge there lies within half
    /// the tolerance of it, the arrangement is no longer well separated.
    pub(super) fn note_clearance(&mut self, from: VertexId, to: VertexId, close: &[Near]) {
        let (a, q) = (self.position(from), self.position(to));
        let limit = SEPARATION * self.tolerance;
        let close = close
            .iter()
            .flat_map(|n| [(n.edge.a, n.u), (n.edge.b, n.v)]);
        let crowded = close
            .filter(|&(w, _)| w != from && w != to)
            .any(|(_, wp)| closest_on_segment(a, q, wp).1 < limit);
        self.separated &= !crowded;
    }

    /// After a crack edge `from → to` was added: the edges already at
    /// `from` are the ones [`Arrangement::extend`] never tests for hits, so
    /// one of them at a small angle to the new edge can have its far end
    /// within half the tolerance of the new edge, or the new edge's end
    /// `to`, when it is a new free vertex, within half the tolerance of it.
    /// Either drops the claim. Measures every edge at `from` in `near`
    /// (candidates gathered from `from`, so they hold them all).
    ///
    /// `extend` calls this only when one of those edges is suspect: its far
    /// end within `FAN_REACH` tolerances of the line the segment was aimed
    /// along, or the aimed end within about half the tolerance of the
    /// edge's line. Otherwise no far end can come near the new edge, and
    /// `to` is the aimed end, clear of them, or it is a point that was
    /// already clear: an existing vertex (when the claim holds), or a split
    /// point `extend` has kept a tolerance from every edge but the one it
    /// splits.
    pub(super) fn note_fan(&mut self, from: VertexId, to: VertexId, near: &[Near]) {
        if !self.separated {
            return;
        }
        let (a, q) = (self.position(from), self.position(to));
        let limit = SEPARATION * self.tolerance;
        let crowded = near.iter().any(|n| {
            let (w, o) = match (n.edge.a == from, n.edge.b == from) {
                (true, _) => (n.edge.b, n.v),
                (_, true) => (n.edge.a, n.u),
                _ => return false,
            };
            w != to
                && (closest_on_segment(a, q, o).1 < limit
                    || closest_on_segment(n.u, n.v, q).1 < limit)
        });
        self.separated &= !crowded;
    }
}

#[cfg(test)]
mod tests {
    use crate::arrangement::{Arrangement, BroadPhase, Step};
    use crate::geometry::Point;
    use crate::pane::Pane;

    #[test]
    fn a_short_crack_ending_within_the_tolerance_of_an_edge_at_its_start_is_refused() {
        // Unit pane: the tolerance is 1.41e-7 m.
        let pane = Pane::new(1.0, 1.0, 0.006);
        let mut arr = Arrangement::new(&pane, 0.1, BroadPhase::Grid).unwrap();
        let a = arr.insert_point(Point::new(0.5, 0.5)).unwrap();
        assert!(matches!(arr.extend(a, Point::new(0.9, 0.5)), Step::Open(_)));
        assert!(arr.is_well_separated());
        // Three tolerances long, ending 5e-8 m (a third of the tolerance)
        // beside the first crack: it would run along it, one point with
        // it, and crowd it.
        let end = Point::new(0.5 + 4e-7, 0.5 + 5e-8);
        assert_eq!(arr.extend(a, end), Step::Blocked);
        // Likewise a long crack at so small an angle that the first one's
        // far end lies within the tolerance of it.
        let far = Point::new(0.95, 0.5 + 1e-7);
        assert_eq!(arr.extend(a, far), Step::Blocked);
        // Just over the tolerance it goes in, and keeps the claim.
        let clear = Point::new(0.5 + 4e-7, 0.5 + 1.5e-7);
        assert!(matches!(arr.extend(a, clear), Step::Open(_)));
        assert!(arr.is_well_separated());
        arr.validate().unwrap();
    }

    #[test]
    fn an_ordinary_crack_keeps_the_claim() {
        let pane = Pane::new(1.0, 1.0, 0.006);
        let mut arr = Arrangement::new(&pane, 0.1, BroadPhase::Grid).unwrap();
        let a = arr.insert_point(Point::new(0.5, 0.5)).unwrap();
        assert!(matches!(arr.extend(a, Point::new(0.9, 0.5)), Step::Open(_)));
        assert!(matches!(arr.extend(a, Point::new(0.9, 0.6)), Step::Open(_)));
        assert!(matches!(arr.extend(a, Point::new(0.2, 0.5)), Step::Open(_)));
        assert!(arr.is_well_separated());
        arr.validate().unwrap();
    }
}
