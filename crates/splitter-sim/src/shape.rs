//! Collision shapes of glass: fragments extruded through the pane's
//! thickness, in pane-frame coordinates (z from −t/2 to +t/2).

use rapier3d::prelude::{Pose, SharedShape, Vector};
use splitter::{orient, Fragment, Point};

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

/// A collider for a loose fragment, drawn in by [`INSET`] (less on slivers:
/// see [`REACH`]): the convex hull
/// of its outline extruded through the thickness (a concave shard or one
/// with holes collides as its hull: one convex part is several times
/// cheaper than a compound of triangle prisms, and shards are small), or,
/// should the hull fail, a compound of one prism per triangle. `None` when
/// nothing solid is left (every triangle degenerate).
pub(crate) fn loose_shape(fragment: &Fragment, thickness: f64) -> Option<SharedShape> {
    let ring = shrink(&fragment.outer, INSET, REACH);
    if let Some(shape) = convex_prism(&ring, thickness) {
        return Some(shape);
    }
    let parts: Vec<_> = fragment
        .triangles
        .iter()
        .filter_map(|tri| {
            let [a, b, c] = shrink(&tri, INSET, REACH)[..] else {
                return None;
            };
            triangle_prism([a, b, c], thickness)
        })
        .map(|prism| (Pose::IDENTITY, prism))
        .collect();
    (!parts.is_empty()).then(|| SharedShape::compound(parts))
}

/// One compound of triangle prisms for every fragment given (the held
/// glass, true to its outline); `None` when there is no triangle.
pub(crate) fn compound<'a>(
    fragments: impl IntoIterator<Item = &'a Fragment>,
    thickness: f64,
) -> Option<SharedShape> {
    let mut parts = Vec::new();
    for f in fragments {
        for tri in f.triangles.iter() {
            if let Some(prism) = triangle_prism(tri, thickness) {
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
fn shrink(ring: &[Point], inset: f64, reach: f64) -> Vec<Point> {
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

fn lift(p: Point, z: f64) -> Vector {
    Vector::new(p.x as f32, p.y as f32, z as f32)
}

/// The convex hull of a convex ring extruded through the thickness.
fn convex_prism(ring: &[Point], thickness: f64) -> Option<SharedShape> {
    let h = 0.5 * thickness;
    let points: Vec<Vector> = ring
        .iter()
        .flat_map(|&p| [lift(p, -h), lift(p, h)])
        .collect();
    SharedShape::convex_hull(&points)
}

/// A counter-clockwise triangle extruded through the thickness, its eight
/// faces given (no hull computed); `None` when it is degenerate.
fn triangle_prism([a, b, c]: [Point; 3], thickness: f64) -> Option<SharedShape> {
    let h = 0.5 * thickness;
    if orient(a, b, c) <= 0.0 {
        return None;
    }
    // 0, 1, 2 at the back (−t/2); 3, 4, 5 at the front.
    let points = vec![
        lift(a, -h),
        lift(b, -h),
        lift(c, -h),
        lift(a, h),
        lift(b, h),
        lift(c, h),
    ];
    const FACES: [[u32; 3]; 8] = [
        [3, 4, 5],
        [0, 2, 1],
        [0, 1, 4],
        [0, 4, 3],
        [1, 2, 5],
        [1, 5, 4],
        [2, 0, 3],
        [2, 3, 5],
    ];
    SharedShape::convex_mesh(points.clone(), &FACES).or_else(|| SharedShape::convex_hull(&points))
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
    fn triangle_prism_has_the_triangles_volume() {
        let t = 0.006;
        let shape = triangle_prism([p(0., 0.), p(0.2, 0.), p(0., 0.1)], t).unwrap();
        let volume = shape.mass_properties(1.0).mass();
        let expected = 0.5 * 0.2 * 0.1 * t;
        assert!(
            (volume as f64 - expected).abs() < 1e-4 * expected,
            "{volume}"
        );
        assert!(triangle_prism([p(0., 0.), p(0.0, 0.1), p(0.2, 0.)], t).is_none());
        assert!(triangle_prism([p(0., 0.), p(0.1, 0.1), p(0.2, 0.2)], t).is_none());
    }
}
