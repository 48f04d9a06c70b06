//! Which piece of glass a strike lands on.

use crate::fragments::Fragment;
use crate::geometry::{closest_on_segment, on_segment, point_in_ring, Point};

/// True when `p` lies on one of `ring`'s edges.
fn on_ring(ring: &[Point], p: Point) -> bool {
    (0..ring.len()).any(|i| on_segment(ring[i], ring[(i + 1) % ring.len()], p))
}

/// True when `p` lies in `fragment`, its outline included (exact).
pub(super) fn covers(fragment: &Fragment, p: Point) -> bool {
    let rings = || std::iter::once(&fragment.outer).chain(&fragment.holes);
    if rings().any(|ring| on_ring(ring, p)) {
        return true;
    }
    point_in_ring(&fragment.outer, p) && !fragment.holes.iter().any(|h| point_in_ring(h, p))
}

/// True when `p` is within `reach` metres of one of `ring`'s edges.
fn near_ring(ring: &[Point], p: Point, reach: f64) -> bool {
    (0..ring.len()).any(|i| closest_on_segment(ring[i], ring[(i + 1) % ring.len()], p).1 <= reach)
}

/// The index of the first fragment in `glass` covering `p`, unless `p` is
/// within `reach` metres of the edge of a piece in `fallen` (it grazes a
/// hole: a miss; a strike point snapped onto the hole's edge would send
/// cracks into the hole).
pub(super) fn locate(
    glass: &[Fragment],
    fallen: &[Fragment],
    p: Point,
    reach: f64,
) -> Option<usize> {
    let on_hole_edge = fallen.iter().any(|f| {
        std::iter::once(&f.outer)
            .chain(&f.holes)
            .any(|r| near_ring(r, p, reach))
    });
    if on_hole_edge {
        return None;
    }
    glass.iter().position(|f| covers(f, p))
}
