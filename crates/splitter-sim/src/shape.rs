//! Collision shapes of glass: fragments extruded through the pane's
//! thickness, in the pane frame moved to a `frame` point of the pane (a
//! loose shard's centre of mass, so that its body's origin is its centre;
//! the held glass's is the pane's origin), z from −t/2 to +t/2.

use rapier3d::prelude::{Pose, SharedShape, Vector};
#[cfg(test)]
use splitter::orient;
use splitter::{convex_parts, Fragment, Point};

/// How far a loose shard's collider is drawn in from its true outline,
/// metres. Shards start exactly touching their neighbours and the held
/// glass; without a gap the continuous collision detection sees those
/// contacts as impacts at time zero and pins the shards in the pane. Its
/// mass comes from the true outline ([`crate::mass`]).
pub(crate) const INSET: f64 = 2e-4;

/// How far [`INSET`] may move a corner of a collider, metres: a sliver
/// scaled until its long edges are [`INSET`] in would lose millimetres at
/// its ends, which then dip into the floor the collider rests on.
pub(crate) const REACH: f64 = 5e-4;

/// A collider for a loose fragment, drawn in by [`INSET`] (less on
/// slivers: see [`REACH`]) and extruded through the thickness: with
/// `parts`, the fragment's own shape (see [`parts_shape`]); else the convex
/// hull of its outline, or the parts should the hull fail. `None` when
/// nothing solid is left (every triangle degenerate). Coordinates are
/// relative to `frame`, a point of the pane.
pub(crate) fn loose_shape(
    fragment: &Fragment,
    thickness: f64,
    parts: bool,
    frame: Point,
) -> Option<SharedShape> {
    if !parts {
        if let Some(hull) = convex_prism(&shrink(&fragment.outer, INSET, REACH), thickness, frame) {
            return Some(hull);
        }
    }
    parts_shape(fragment, thickness, frame)
}

/// The fragment's own shape: its convex parts ([`splitter::convex_parts`],
/// a Hertel–Mehlhorn partition of its triangles), each drawn in by
/// [`INSET`] and extruded through the thickness, together one compound (a
/// concave shard collides as itself, not as its hull).
fn parts_shape(fragment: &Fragment, thickness: f64, frame: Point) -> Option<SharedShape> {
    let parts: Vec<_> = convex_parts(&fragment.triangles)
        .iter()
        .filter_map(|part| convex_prism(&shrink(part, INSET, REACH), thickness, frame))
        .map(|prism| (Pose::IDENTITY, prism))
        .collect();
    (!parts.is_empty()).then(|| SharedShape::compound(parts))
}

/// One compound of the convex parts of every fragment given, extruded
/// through the thickness (the held glass, true to its outline); `None`
/// when there is no part.
pub(crate) fn compound<'a>(
    fragments: impl IntoIterator<Item = &'a Fragment>,
    thickness: f64,
) -> Option<SharedShape> {
    let mut parts = Vec::new();
    for f in fragments {
        for part in convex_parts(&f.triangles) {
            if let Some(prism) = convex_prism(&part, thickness, PANE_ORIGIN) {
                parts.push((Pose::IDENTITY, prism));
            }
        }
    }
    (!parts.is_empty()).then(|| SharedShape::compound(parts))
}

/// True when the counter-clockwise ring never turns clockwise (collinear
/// points allowed), by the exact orientation predicate. (Tests check the
/// inset with it.)
#[cfg(test)]
pub(crate) fn is_convex(ring: &[Point]) -> bool {
    let n = ring.len();
    n >= 3 && (0..n).all(|i| orient(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]) >= 0.0)
}

/// A convex counter-clockwise ring scaled towards its vertex average so
/// that every edge moves in by `inset`, unless that would move a vertex by
/// more than `reach` (a sliver's ends: it is then scaled less, and its long
/// edges move in by less), and by at most half the distance to the centre
/// on small pieces.
pub(crate) fn shrink(ring: &[Point], inset: f64, reach: f64) -> Vec<Point> {
    let n = ring.len() as f64;
    let cx = ring.iter().map(|p| p.x).sum::<f64>() / n;
    let cy = ring.iter().map(|p| p.y).sum::<f64>() / n;
    let mut nearest = f64::INFINITY;
    for (i, a) in ring.iter().enumerate() {
        let b = ring[(i + 1) % ring.len()];
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let len = (dx * dx + dy * dy).sqrt();
        if len > 0.0 {
            nearest = nearest.min(((cx - a.x) * dy - (cy - a.y) * dx).abs() / len);
        }
    }
    let farthest = ring
        .iter()
        .map(|p| ((p.x - cx).powi(2) + (p.y - cy).powi(2)).sqrt())
        .fold(0.0, f64::max);
    let scale = if nearest.is_finite() && nearest > 0.0 {
        (1.0 - inset / nearest).max(1.0 - reach / farthest).max(0.5)
    } else {
        1.0
    };
    ring.iter()
        .map(|p| Point::new(cx + scale * (p.x - cx), cy + scale * (p.y - cy)))
        .collect()
}

/// The pane frame's origin, as a `frame` point.
pub(crate) const PANE_ORIGIN: Point = Point { x: 0.0, y: 0.0 };

/// The corners of `fragment`'s true solid (its outer ring at both faces,
/// not drawn in), relative to `frame`, a point of the pane.
pub(crate) fn corners(fragment: &Fragment, thickness: f64, frame: Point) -> Vec<Vector> {
    let h = 0.5 * thickness;
    fragment
        .outer
        .iter()
        .flat_map(|&p| [lift(p, -h, frame), lift(p, h, frame)])
        .collect()
}

/// `p` at height `z`, relative to `frame` (subtracted in f64).
fn lift(p: Point, z: f64, frame: Point) -> Vector {
    Vector::new((p.x - frame.x) as f32, (p.y - frame.y) as f32, z as f32)
}

/// A convex counter-clockwise ring extruded through the thickness: the
/// convex hull of its corners at both faces (collinear corners dropped by
/// the hull), relative to `frame`. `None` when it is degenerate.
pub(crate) fn convex_prism(ring: &[Point], thickness: f64, frame: Point) -> Option<SharedShape> {
    let h = 0.5 * thickness;
    let points: Vec<Vector> = ring
        .iter()
        .flat_map(|&p| [lift(p, -h, frame), lift(p, h, frame)])
        .collect();
    SharedShape::convex_hull(&points)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn convexity_by_exact_orientation() {
        assert!(is_convex(&[p(0., 0.), p(1., 0.), p(1., 1.), p(0., 1.)]));
        // A collinear point on an edge keeps it convex.
        assert!(is_convex(&[p(0., 0.), p(0.5, 0.), p(1., 0.), p(0., 1.)]));
        // A reflex corner does not.
        assert!(!is_convex(&[p(0., 0.), p(1., 0.), p(0.3, 0.3), p(0., 1.)]));
        assert!(!is_convex(&[p(0., 0.), p(1., 0.)]));
    }

    #[test]
    fn shrink_moves_every_edge_in_by_the_inset() {
        let square = [p(0., 0.), p(1., 0.), p(1., 1.), p(0., 1.)];
        let s = shrink(&square, 0.01, 1.0);
        assert!((s[0].x - 0.01).abs() < 1e-12 && (s[2].y - 0.99).abs() < 1e-12);
        let tiny = shrink(&[p(0., 0.), p(1e-4, 0.), p(0., 1e-4)], 0.01, 1.0);
        assert!(is_convex(&tiny) && tiny[1].x > 0.0);
    }

    #[test]
    fn shrink_moves_no_corner_further_than_the_reach() {
        // A sliver 0.6 mm wide and 16 mm long: scaled until its long edges
        // are the inset in, its ends would move in by millimetres.
        let sliver = [p(0., 0.), p(0.016, 0.), p(0.016, 6e-4), p(0., 6e-4)];
        let s = shrink(&sliver, INSET, REACH);
        for (a, b) in sliver.iter().zip(&s) {
            let moved = ((a.x - b.x).powi(2) + (a.y - b.y).powi(2)).sqrt();
            assert!(moved <= REACH * (1.0 + 1e-9), "{moved}");
        }
        // Still strictly inside, edges moved in.
        assert!(s[0].x > 0.0 && s[0].y > 0.0 && s[2].x < 0.016 && s[2].y < 6e-4);
        assert!(is_convex(&s));
    }

    #[test]
    fn a_prism_has_the_rings_volume() {
        let t = 0.006;
        let shape = convex_prism(&[p(0., 0.), p(0.2, 0.), p(0., 0.1)], t, PANE_ORIGIN).unwrap();
        let volume = shape.mass_properties(1.0).mass();
        let expected = 0.5 * 0.2 * 0.1 * t;
        assert!(
            (volume as f64 - expected).abs() < 1e-4 * expected,
            "{volume}"
        );
    }

    #[test]
    fn an_l_shaped_shard_collides_as_itself_not_its_hull() {
        use splitter::{Fragment, Triangles};
        let outer = vec![
            p(0., 0.),
            p(0.2, 0.),
            p(0.2, 0.1),
            p(0.1, 0.1),
            p(0.1, 0.2),
            p(0., 0.2),
        ];
        let fragment = Fragment {
            id: 1,
            triangles: Triangles {
                vertices: outer.clone(),
                indices: vec![0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5],
            },
            outer,
            holes: vec![],
            cracks: vec![],
            area: 0.03,
            frame_contact: 0.0,
            loose: true,
        };
        let shape = loose_shape(&fragment, 0.006, true, PANE_ORIGIN).unwrap();
        let parts = shape.as_compound().unwrap().shapes().len();
        assert_eq!(parts, 2);
        // The notch's corner (0.15, 0.15) is outside; the hull would hold it.
        let inside = |x: f32, y: f32| shape.contains_local_point(Vector::new(x, y, 0.0));
        assert!(!inside(0.15, 0.15));
        assert!(inside(0.05, 0.15) && inside(0.15, 0.05));
        // Without parts: the hull, one convex shape holding the notch.
        let hull = loose_shape(&fragment, 0.006, false, PANE_ORIGIN).unwrap();
        assert!(hull.as_compound().is_none());
        assert!(hull.contains_local_point(Vector::new(0.12, 0.12, 0.0)));
    }
}
