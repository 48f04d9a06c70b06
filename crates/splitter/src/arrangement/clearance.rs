//! Keeping the [well-separated](Arrangement::is_well_separated) claim
//! honest: after a crack edge is added, the places where a vertex may have
//! come within half the tolerance of an edge are checked, and the claim is
//! dropped when one has.

use super::{Arrangement, VertexId};
use crate::geometry::closest_on_segment;

impl Arrangement {
    /// After a crack edge `from → to` was added that ends where
    /// `self.close` was gathered: if a vertex of another edge there lies
    /// within half the tolerance of it, the arrangement is no longer
    /// well separated.
    pub(super) fn note_clearance(&mut self, from: VertexId, to: VertexId) {
        let (a, q) = (self.position(from), self.position(to));
        let limit = 0.5 * self.tolerance;
        let close = self
            .close
            .iter()
            .flat_map(|n| [(n.edge.a, n.u), (n.edge.b, n.v)]);
        let crowded = close
            .filter(|&(w, _)| w != from && w != to)
            .any(|(_, wp)| closest_on_segment(a, q, wp).1 < limit);
        self.separated &= !crowded;
    }

    /// After a crack edge `from → to` was added, where `self.near` was
    /// gathered around it: the edges already at `from` are the ones
    /// [`Arrangement::extend`] never tests for hits, so one of them at a
    /// small angle to the new edge can have its far end within half the
    /// tolerance of the new edge, or the new edge's end `to` within half
    /// the tolerance of it. Either drops the claim.
    pub(super) fn note_fan(&mut self, from: VertexId, to: VertexId) {
        if !self.separated {
            return;
        }
        let (a, q) = (self.position(from), self.position(to));
        let limit = 0.5 * self.tolerance;
        let crowded = self.near.iter().any(|n| {
            let other = match (n.edge.a == from, n.edge.b == from) {
                (true, _) => (n.edge.b, n.v),
                (_, true) => (n.edge.a, n.u),
                _ => return false,
            };
            other.0 != to
                && (closest_on_segment(a, q, other.1).1 < limit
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
    fn a_short_crack_beside_an_edge_at_its_start_drops_the_claim() {
        // Unit pane: the tolerance is 1.41e-7 m.
        let pane = Pane::new(1.0, 1.0, 0.006);
        let mut arr = Arrangement::new(&pane, 0.1, BroadPhase::Grid).unwrap();
        let a = arr.insert_point(Point::new(0.5, 0.5)).unwrap();
        assert!(matches!(arr.extend(a, Point::new(0.9, 0.5)), Step::Open(_)));
        assert!(arr.is_well_separated());
        // Three tolerances long, ending 5e-8 m (a third of the tolerance)
        // beside the first crack: it hits nothing, but its end crowds it.
        let end = Point::new(0.5 + 4e-7, 0.5 + 5e-8);
        assert!(matches!(arr.extend(a, end), Step::Open(_)));
        assert!(!arr.is_well_separated());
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
