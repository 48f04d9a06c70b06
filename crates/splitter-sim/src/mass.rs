//! Exact mass properties of a fragment's solid (its outline and holes
//! extruded through the thickness), from the rings' polygon moments.

use rapier3d::prelude::{MassProperties, Vector};
use splitter::Point;

/// The centroid of a fragment's solid (its `outer` ring less its
/// `holes`), pane frame, metres; `None` when its area is not positive.
pub(crate) fn centroid(outer: &[Point], holes: &[Vec<Point>]) -> Option<Point> {
    let (origin, m) = moments(outer, holes);
    (m.area > 0.0).then(|| Point::new(origin.x + m.x / m.area, origin.y + m.y / m.area))
}

/// The moments of the rings about a reference point on the outline (for
/// precision), and that point.
fn moments(outer: &[Point], holes: &[Vec<Point>]) -> (Point, Moments) {
    let origin = outer.first().copied().unwrap_or(Point::new(0.0, 0.0));
    let mut m = Moments::default();
    m.add_ring(outer, origin);
    for hole in holes {
        m.add_ring(hole, origin);
    }
    (origin, m)
}

/// Mass (kg), centre of mass and inertia of a fragment (its `outer` ring
/// and `holes`) as a glass prism of `thickness` metres and `density`
/// kg/m³, in the pane frame moved to `frame` (the centre of mass is given
/// relative to that point of the pane). Computed in f64 from the rings,
/// so the mass is exactly density × area × thickness and does not depend
/// on how the collider is shaped.
pub(crate) fn prism_mass(
    outer: &[Point],
    holes: &[Vec<Point>],
    thickness: f64,
    density: f64,
    frame: Point,
) -> MassProperties {
    let (origin, m) = moments(outer, holes);
    if m.area <= 0.0 {
        return MassProperties::default();
    }
    let (cx, cy) = (m.x / m.area, m.y / m.area);
    // Second moments about the centroid.
    let sxx = m.xx - m.area * cx * cx;
    let syy = m.yy - m.area * cy * cy;
    let sxy = m.xy - m.area * cx * cy;
    let rho_t = density * thickness;
    let mass = rho_t * m.area;
    let through = mass * thickness * thickness / 12.0;
    let ixx = rho_t * syy + through;
    let iyy = rho_t * sxx + through;
    let izz = rho_t * (sxx + syy);
    let ixy = -rho_t * sxy;
    // The principal axes, here in f64 with libm: rapier would find them
    // with f32 `acos`/`cos` from the platform's maths library, whose last
    // bits differ between native and wasm builds. In-plane axes at angle
    // `theta` about z; z is a principal axis of a flat prism.
    let theta = 0.5 * libm::atan2(2.0 * ixy, ixx - iyy);
    let (sin, cos) = (libm::sin(theta), libm::cos(theta));
    let i1 = ixx * cos * cos + 2.0 * ixy * sin * cos + iyy * sin * sin;
    let i2 = ixx * sin * sin - 2.0 * ixy * sin * cos + iyy * cos * cos;
    let axes = rapier3d::math::Rotation::from_xyzw(
        0.0,
        0.0,
        libm::sin(0.5 * theta) as f32,
        libm::cos(0.5 * theta) as f32,
    );
    let com = Vector::new(
        (origin.x - frame.x + cx) as f32,
        (origin.y - frame.y + cy) as f32,
        0.0,
    );
    MassProperties::with_principal_inertia_frame(
        com,
        mass as f32,
        Vector::new(i1.max(0.0) as f32, i2.max(0.0) as f32, izz as f32),
        axes,
    )
}

/// Area and first and second moments of area, ∫1, ∫x, ∫y, ∫x², ∫y², ∫xy
/// (a counter-clockwise ring adds, a clockwise one subtracts).
#[derive(Default)]
struct Moments {
    area: f64,
    x: f64,
    y: f64,
    xx: f64,
    yy: f64,
    xy: f64,
}

impl Moments {
    fn add_ring(&mut self, ring: &[Point], origin: Point) {
        let n = ring.len();
        for i in 0..n {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            let (x0, y0, x1, y1) = (
                a.x - origin.x,
                a.y - origin.y,
                b.x - origin.x,
                b.y - origin.y,
            );
            let c = x0 * y1 - x1 * y0;
            self.area += c / 2.0;
            self.x += (x0 + x1) * c / 6.0;
            self.y += (y0 + y1) * c / 6.0;
            self.xx += (x0 * x0 + x0 * x1 + x1 * x1) * c / 12.0;
            self.yy += (y0 * y0 + y0 * y1 + y1 * y1) * c / 12.0;
            self.xy += (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) * c / 24.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rapier3d::prelude::SharedShape;

    /// A slanted triangle's prism, `scale` times the size of a small shard.
    fn slanted_triangle(scale: f64) -> [Point; 3] {
        [(0.3, 0.2), (0.33, 0.21), (0.31, 0.225)].map(|(x, y)| Point::new(scale * x, scale * y))
    }

    fn largest(m: &rapier3d::math::Matrix) -> f32 {
        m.to_cols_array().iter().fold(0.0f32, |a, v| a.max(v.abs()))
    }

    #[test]
    fn a_slanted_triangle_matches_rapier() {
        // 30 times a small shard: rapier's own eigen solver keeps the axes
        // of a tensor this large (see the test below for a small one).
        let ring = slanted_triangle(30.0);
        let t = 0.006;
        let ours = prism_mass(&ring, &[], t, 2500.0, Point::new(0.0, 0.0));
        let points: Vec<Vector> = ring
            .iter()
            .flat_map(|q| {
                [-0.5 * t, 0.5 * t].map(|z| Vector::new(q.x as f32, q.y as f32, z as f32))
            })
            .collect();
        let theirs = SharedShape::convex_hull(&points)
            .unwrap()
            .mass_properties(2500.0);
        assert!((ours.mass() - theirs.mass()).abs() < 1e-4 * theirs.mass());
        assert!((ours.local_com - theirs.local_com).length() < 1e-5);
        let (a, b) = (
            ours.reconstruct_inertia_matrix(),
            theirs.reconstruct_inertia_matrix(),
        );
        let scale = largest(&b);
        assert!(b.x_axis.y.abs() > 0.05 * scale, "slanted: {b:?}");
        for (u, v) in a.to_cols_array().iter().zip(b.to_cols_array()) {
            assert!((u - v).abs() < 1e-3 * scale, "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn a_small_shard_keeps_its_principal_axes() {
        // Rapier's `with_inertia_matrix` returns identity axes for a tensor
        // this small (about 1e-7 kg m²), dropping the products of inertia;
        // ours are found in f64 and kept.
        let small = prism_mass(
            &slanted_triangle(1.0),
            &[],
            0.006,
            2500.0,
            Point::new(0.0, 0.0),
        );
        // The same prism 30 times as large in every direction (thickness
        // too), whose tensor is 30^5 times this one: rapier keeps its axes.
        let large = prism_mass(
            &slanted_triangle(30.0),
            &[],
            0.18,
            2500.0,
            Point::new(0.0, 0.0),
        );
        let (a, b) = (
            small.reconstruct_inertia_matrix(),
            large.reconstruct_inertia_matrix(),
        );
        // Scaling does not change the ratio of a product of inertia to the
        // diagonal.
        let (ra, rb) = (a.x_axis.y / a.x_axis.x, b.x_axis.y / b.x_axis.x);
        assert!(ra.abs() > 0.1, "{a:?}");
        assert!((ra - rb).abs() < 0.02 * rb.abs(), "{ra} vs {rb}");
        let rapier = MassProperties::with_inertia_matrix(Vector::ZERO, small.mass(), a);
        assert!(
            rapier.reconstruct_inertia_matrix().x_axis.y.abs() < 1e-3 * largest(&a),
            "rapier keeps the axes now: use its solver again"
        );
    }

    #[test]
    fn in_the_frame_of_its_centroid_the_centre_of_mass_is_the_origin() {
        let p = Point::new;
        let outer = [p(1.0, 1.0), p(1.4, 1.0), p(1.4, 1.2), p(1.0, 1.2)];
        let holes = [vec![p(1.1, 1.05), p(1.1, 1.1), p(1.2, 1.1), p(1.2, 1.05)]];
        let c = centroid(&outer, &holes).unwrap();
        // The box's centre (1.2, 1.1) moved away from the hole at (1.15, 1.075).
        let expected = (0.08 * 1.2 - 0.005 * 1.15) / 0.075;
        assert!((c.x - expected).abs() < 1e-12, "{c:?}");
        let pane = prism_mass(&outer, &holes, 0.006, 2500.0, Point::new(0.0, 0.0));
        let own = prism_mass(&outer, &holes, 0.006, 2500.0, c);
        assert!(own.local_com.length() < 1e-6, "{:?}", own.local_com);
        assert!((pane.local_com.x - c.x as f32).abs() < 1e-6);
        assert_eq!(own.mass(), pane.mass());
        assert_eq!(own.principal_inertia(), pane.principal_inertia());
        assert!(centroid(&[p(0.0, 0.0), p(1.0, 0.0), p(2.0, 0.0)], &[]).is_none());
    }

    #[test]
    fn a_square_with_a_hole_matches_rapier_on_the_same_solid() {
        let p = Point::new;
        let outer = [p(1.0, 1.0), p(1.4, 1.0), p(1.4, 1.2), p(1.0, 1.2)];
        let holes = [vec![p(1.1, 1.05), p(1.1, 1.1), p(1.2, 1.1), p(1.2, 1.05)]];
        let t = 0.006;
        let ours = prism_mass(&outer, &holes, t, 2500.0, Point::new(0.0, 0.0));
        assert!((f64::from(ours.mass()) - 2500.0 * 0.075 * t).abs() < 1e-6);
        // The same solid as a box minus a box, by rapier.
        let cube = |x0: f32, y0: f32, x1: f32, y1: f32| {
            let s = SharedShape::cuboid(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * t as f32);
            let pose = rapier3d::math::Pose::from_translation(Vector::new(
                0.5 * (x0 + x1),
                0.5 * (y0 + y1),
                0.0,
            ));
            s.mass_properties(2500.0).transform_by(&pose)
        };
        let theirs = cube(1.0, 1.0, 1.4, 1.2) - cube(1.1, 1.05, 1.2, 1.1);
        assert!((ours.local_com - theirs.local_com).length() < 1e-5);
        let (a, b) = (
            ours.reconstruct_inertia_matrix(),
            theirs.reconstruct_inertia_matrix(),
        );
        for (u, v) in a.to_cols_array().iter().zip(b.to_cols_array()) {
            assert!(
                (u - v).abs() < 1e-3 * b.to_cols_array()[0].abs(),
                "{a:?} vs {b:?}"
            );
        }
    }
}
