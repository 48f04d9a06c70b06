//! The geometric kernel: points, exact orientation, segment tests.
//!
//! Every side-of-line decision in the engine goes through [`orient`], which
//! wraps Shewchuk's adaptive-precision `orient2d` from the `robust` crate: its
//! sign is exact for any finite input, identical natively and in wasm.
//! Distances and intersection points are computed in plain `f64`.

use core::ops::{Add, Mul, Sub};

/// A point (or vector) in the pane's plane, in metres.
///
/// Origin at the pane's lower-left corner, x to the right, y up.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Point {
    /// Metres to the right of the lower-left corner.
    pub x: f64,
    /// Metres above the lower-left corner.
    pub y: f64,
}

impl Point {
    /// A point at (`x`, `y`) metres.
    pub const fn new(x: f64, y: f64) -> Self {
        Point { x, y }
    }

    /// The unit vector at `angle` radians counter-clockwise from +x.
    pub fn from_angle(angle: f64) -> Self {
        let (sin, cos) = libm::sincos(angle);
        Point::new(cos, sin)
    }

    /// Dot product.
    pub fn dot(self, o: Point) -> f64 {
        self.x * o.x + self.y * o.y
    }

    /// The z component of the 3D cross product.
    pub fn cross(self, o: Point) -> f64 {
        self.x * o.y - self.y * o.x
    }

    /// Euclidean length.
    pub fn length(self) -> f64 {
        self.dot(self).sqrt()
    }

    /// Distance to `o`.
    pub fn distance(self, o: Point) -> f64 {
        (self - o).length()
    }

    /// True when both coordinates are finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}

impl Add for Point {
    type Output = Point;
    fn add(self, o: Point) -> Point {
        Point::new(self.x + o.x, self.y + o.y)
    }
}

impl Sub for Point {
    type Output = Point;
    fn sub(self, o: Point) -> Point {
        Point::new(self.x - o.x, self.y - o.y)
    }
}

impl Mul<f64> for Point {
    type Output = Point;
    fn mul(self, k: f64) -> Point {
        Point::new(self.x * k, self.y * k)
    }
}

/// A straight crack segment between two points, in metres.
pub type Segment = [Point; 2];

/// Which side of the directed line `a → b` the point `c` lies on:
/// `> 0` left (counter-clockwise), `< 0` right, `0` exactly on the line.
///
/// The sign is exact; the magnitude approximates twice the signed area of
/// the triangle `a, b, c`.
#[inline]
pub fn orient(a: Point, b: Point, c: Point) -> f64 {
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// True when the open segments `a b` and `c d` cross at a single interior
/// point of both (a proper crossing). Touching and collinear overlap are not
/// crossings; exact.
pub fn segments_cross(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o1 = orient(a, b, c);
    let o2 = orient(a, b, d);
    if o1 == 0.0 || o2 == 0.0 || (o1 > 0.0) == (o2 > 0.0) {
        return false;
    }
    let o3 = orient(c, d, a);
    let o4 = orient(c, d, b);
    o3 != 0.0 && o4 != 0.0 && (o3 > 0.0) != (o4 > 0.0)
}

/// True when `p` lies exactly on the closed segment `a b` (exact).
pub fn on_segment(a: Point, b: Point, p: Point) -> bool {
    orient(a, b, p) == 0.0
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

/// The parameter `t` in `[0, 1]` of the point of segment `a b` closest to `p`,
/// and the distance from `p` to that point.
pub fn closest_on_segment(a: Point, b: Point, p: Point) -> (f64, f64) {
    let ab = b - a;
    let len2 = ab.dot(ab);
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (t, (a + ab * t).distance(p))
}

/// Twice the signed area of a closed ring (positive when counter-clockwise),
/// in square metres. Computed relative to the first point to limit rounding.
pub fn ring_area2(ring: &[Point]) -> f64 {
    let Some(&o) = ring.first() else { return 0.0 };
    let mut sum = 0.0;
    for i in 1..ring.len().saturating_sub(1) {
        sum += (ring[i] - o).cross(ring[i + 1] - o);
    }
    sum
}

/// The signed area of a closed ring, square metres (counter-clockwise > 0).
pub fn ring_area(ring: &[Point]) -> f64 {
    0.5 * ring_area2(ring)
}

/// True when `p` is strictly inside the closed ring (exact, by winding
/// number). Points on the ring count as outside.
pub fn point_in_ring(ring: &[Point], p: Point) -> bool {
    let n = ring.len();
    let mut winding = 0i32;
    for i in 0..n {
        let a = ring[i];
        let b = ring[(i + 1) % n];
        if on_segment(a, b, p) {
            return false;
        }
        if a.y <= p.y {
            if b.y > p.y && orient(a, b, p) > 0.0 {
                winding += 1;
            }
        } else if b.y <= p.y && orient(a, b, p) < 0.0 {
            winding -= 1;
        }
    }
    winding != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn crossing_is_proper_only() {
        assert!(segments_cross(p(0., 0.), p(2., 2.), p(0., 2.), p(2., 0.)));
        // Touching at an endpoint is not a crossing.
        assert!(!segments_cross(p(0., 0.), p(1., 1.), p(1., 1.), p(2., 0.)));
        // T-junction is not a crossing.
        assert!(!segments_cross(p(0., 0.), p(2., 0.), p(1., 0.), p(1., 1.)));
        // Collinear overlap is not a crossing.
        assert!(!segments_cross(p(0., 0.), p(2., 0.), p(1., 0.), p(3., 0.)));
        // Axis-aligned crossings are found (the report's 90-degree bug).
        assert!(segments_cross(p(0., -1.), p(0., 1.), p(-1., 0.), p(1., 0.)));
    }

    #[test]
    fn orientation_is_exact_near_degenerate() {
        // A point a hair off a long line: naive evaluation can get this wrong.
        let a = p(0.5, 0.5);
        let b = p(12.0, 12.0);
        let c = p(24.0, 24.0 + 1e-14);
        assert!(orient(a, b, c) > 0.0);
        assert_eq!(orient(a, b, p(6.0, 6.0)), 0.0);
    }

    #[test]
    fn ring_area_and_containment() {
        let square = [p(0., 0.), p(2., 0.), p(2., 2.), p(0., 2.)];
        assert_eq!(ring_area(&square), 4.0);
        let mut cw = square;
        cw.reverse();
        assert_eq!(ring_area(&cw), -4.0);
        assert!(point_in_ring(&square, p(1., 1.)));
        assert!(point_in_ring(&cw, p(1., 1.)));
        assert!(!point_in_ring(&square, p(3., 1.)));
        assert!(!point_in_ring(&square, p(2., 1.)));
    }

    #[test]
    fn closest_point_clamps_to_the_segment() {
        let (t, d) = closest_on_segment(p(0., 0.), p(2., 0.), p(1., 1.));
        assert_eq!((t, d), (0.5, 1.0));
        let (t, d) = closest_on_segment(p(0., 0.), p(2., 0.), p(3., 0.));
        assert_eq!((t, d), (1.0, 1.0));
    }
}
