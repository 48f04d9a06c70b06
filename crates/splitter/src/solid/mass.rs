//! Mass, centre of mass and inertia of a glass slab.

use crate::triangulate::Triangles;

/// Mass properties of a solid, in the pane frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass, metres (z = 0: the slab is symmetric in thickness).
    pub center: [f64; 3],
    /// Inertia tensor about the centre of mass along the pane's axes, kg·m².
    pub inertia: [[f64; 3]; 3],
}

impl MassProperties {
    /// A slab of `thickness` metres over `triangles`, of `density` kg/m³.
    ///
    /// Second moments of area are summed per triangle about a nearby
    /// reference point (the first vertex) to keep the cancellation small,
    /// then moved to the centroid.
    pub fn of_slab(triangles: &Triangles, thickness: f64, density: f64) -> MassProperties {
        let origin = triangles.vertices.first().copied().unwrap_or_default();
        let (mut area, mut sx, mut sy) = (0.0, 0.0, 0.0);
        let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
        for [a, b, c] in triangles.iter() {
            let (a, b, c) = (a - origin, b - origin, c - origin);
            let da = 0.5 * (b - a).cross(c - a);
            area += da;
            sx += da * (a.x + b.x + c.x) / 3.0;
            sy += da * (a.y + b.y + c.y) / 3.0;
            let square = |p: f64, q: f64, r: f64| p * p + q * q + r * r + p * q + q * r + r * p;
            sxx += da / 6.0 * square(a.x, b.x, c.x);
            syy += da / 6.0 * square(a.y, b.y, c.y);
            sxy += da / 12.0
                * (2.0 * (a.x * a.y + b.x * b.y + c.x * c.y)
                    + a.x * b.y
                    + b.x * a.y
                    + a.x * c.y
                    + c.x * a.y
                    + b.x * c.y
                    + c.x * b.y);
        }
        if area <= 0.0 {
            return MassProperties {
                mass: 0.0,
                center: [origin.x, origin.y, 0.0],
                inertia: [[0.0; 3]; 3],
            };
        }
        let (cx, cy) = (sx / area, sy / area);
        // Second moments of area about the centroid, m⁴.
        let ixx = syy - area * cy * cy;
        let iyy = sxx - area * cx * cx;
        let ixy = sxy - area * cx * cy;
        let mass = density * area * thickness;
        let per_area = density * thickness;
        let through = area * thickness * thickness / 12.0;
        MassProperties {
            mass,
            center: [origin.x + cx, origin.y + cy, 0.0],
            inertia: [
                [per_area * (ixx + through), -per_area * ixy, 0.0],
                [-per_area * ixy, per_area * (iyy + through), 0.0],
                [0.0, 0.0, per_area * (ixx + iyy)],
            ],
        }
    }
}
