//! The glass pane and the strike that hits it.

use crate::error::{check_range, Error};
use crate::geometry::Point;
use crate::glass::Glass;
use crate::outline::{Outline, Shape};
use std::sync::Arc;

/// A glass pane held by a frame all round: a `width × height` rectangle,
/// or any simple polygon ([`Pane::with_outline`], [`Pane::shaped`]) whose
/// bounding box is `width × height` with its lower-left corner at the
/// origin.
#[derive(Clone, Debug, PartialEq)]
pub struct Pane {
    /// Width, metres (x extent). Default 1.4.
    pub width: f64,
    /// Height, metres (y extent). Default 1.4.
    pub height: f64,
    /// Thickness, metres. Default 0.006 (6 mm float glass).
    pub thickness: f64,
    /// What it is made of. Default annealed (float) glass.
    pub glass: Glass,
    /// The outline when it is not the rectangle (shared, immutable).
    outline: Option<Arc<Outline>>,
}

impl Default for Pane {
    /// The default pane: 1.4 m × 1.4 m × 6 mm.
    fn default() -> Self {
        Pane::new(1.4, 1.4, 0.006)
    }
}

/// Largest accepted pane side, metres.
pub const MAX_PANE_SIDE: f64 = 100.0;
/// Smallest accepted pane side, metres.
pub const MIN_PANE_SIDE: f64 = 0.01;
/// Largest accepted ratio of the pane's longer side to its shorter one.
/// Beyond it the one length tolerance (a fraction of the diagonal) grows
/// coarse against the short side.
pub const MAX_ASPECT_RATIO: f64 = 100.0;
/// Smallest accepted pane thickness, metres: 0.5 mm. The thinnest window
/// and picture glass is about 2 mm and tempered glass is made from 3 mm;
/// thinner sheets (display glass, 0.1–0.4 mm) bend rather than crack the
/// way this model describes. It also keeps every shard's mass and inertia
/// far inside normal floating point: a thickness of 1e-308 m gave
/// subnormal masses.
pub const MIN_THICKNESS: f64 = 0.0005;
/// Largest accepted pane thickness, metres.
pub const MAX_THICKNESS: f64 = 0.1;
/// Largest accepted impact velocity, m/s.
pub const MAX_VELOCITY: f64 = 2000.0;

impl Pane {
    /// An annealed pane of the given size, metres. Validated when used.
    pub const fn new(width: f64, height: f64, thickness: f64) -> Self {
        Pane {
            width,
            height,
            thickness,
            glass: Glass::Annealed,
            outline: None,
        }
    }

    /// An annealed pane of `thickness` metres with the given outline
    /// (metres, either orientation, shifted so that its bounding box
    /// starts at the origin; see [`Outline::new`]). Four vertices that are
    /// the corners of an axis-aligned rectangle make the plain rectangular
    /// pane. Fails with [`Error::Outline`] naming the problem, or on a
    /// bounding box or thickness out of range.
    pub fn with_outline(points: &[Point], thickness: f64) -> Result<Self, Error> {
        let outline = Outline::new(points).map_err(Error::Outline)?;
        Self::of_outline(outline, thickness)
    }

    /// An annealed pane of `shape` in a `width × height` box, `thickness`
    /// metres (see [`Shape::outline`]).
    pub fn shaped(shape: Shape, width: f64, height: f64, thickness: f64) -> Result<Self, Error> {
        match shape.outline(width, height)? {
            None => {
                let pane = Pane::new(width, height, thickness);
                pane.validate()?;
                Ok(pane)
            }
            Some(outline) => Self::of_outline(outline, thickness),
        }
    }

    fn of_outline(outline: Outline, thickness: f64) -> Result<Self, Error> {
        let mut pane = Pane::new(outline.width(), outline.height(), thickness);
        if !outline.is_rectangle() {
            pane.outline = Some(Arc::new(outline));
        }
        pane.validate()?;
        Ok(pane)
    }

    /// The outline, or `None` for the `width × height` rectangle.
    pub fn outline(&self) -> Option<&Outline> {
        self.outline.as_deref()
    }

    /// True when the pane is its `width × height` rectangle.
    pub fn is_rectangle(&self) -> bool {
        self.outline.is_none()
    }

    /// The frame's corners, counter-clockwise: the outline's vertices, or
    /// the rectangle's four [`Pane::corners`].
    pub fn frame(&self) -> Vec<Point> {
        match &self.outline {
            Some(outline) => outline.points().to_vec(),
            None => self.corners().to_vec(),
        }
    }

    /// Length of the frame (the outline's perimeter), metres.
    pub fn perimeter(&self) -> f64 {
        match &self.outline {
            Some(outline) => outline.perimeter(),
            None => 2.0 * (self.width + self.height),
        }
    }

    /// The same pane made of `glass`.
    pub const fn with_glass(mut self, glass: Glass) -> Self {
        self.glass = glass;
        self
    }

    /// Checks that every dimension is finite and in range.
    pub fn validate(&self) -> Result<(), Error> {
        const SIDE: &str = "a pane side must be between 0.01 and 100 metres";
        check_range("pane width", self.width, MIN_PANE_SIDE, MAX_PANE_SIDE, SIDE)?;
        check_range(
            "pane height",
            self.height,
            MIN_PANE_SIDE,
            MAX_PANE_SIDE,
            SIDE,
        )?;
        check_range(
            "pane aspect ratio",
            self.width.max(self.height) / self.width.min(self.height),
            1.0,
            MAX_ASPECT_RATIO,
            "the longer side may be at most 100 times the shorter",
        )?;
        check_range(
            "pane thickness",
            self.thickness,
            MIN_THICKNESS,
            MAX_THICKNESS,
            "thickness must be between 0.0005 and 0.1 metres (0.5 to 100 mm)",
        )
    }

    /// Area, square metres (the outline's).
    pub fn area(&self) -> f64 {
        match &self.outline {
            Some(outline) => outline.area(),
            None => self.width * self.height,
        }
    }

    /// The centre of the pane's bounding box, metres: the point the break
    /// decision measures distance from (see [`crate::break_limit`]).
    pub fn center(&self) -> Point {
        Point::new(0.5 * self.width, 0.5 * self.height)
    }

    /// The four corners, counter-clockwise from the lower-left.
    pub fn corners(&self) -> [Point; 4] {
        [
            Point::new(0.0, 0.0),
            Point::new(self.width, 0.0),
            Point::new(self.width, self.height),
            Point::new(0.0, self.height),
        ]
    }

    /// True when `p` lies on the pane, its edge included (exact).
    pub fn contains(&self, p: Point) -> bool {
        self.in_box(p) && self.outline.as_ref().is_none_or(|o| o.contains(p))
    }

    /// True when `p` lies in the bounding box, its edge included.
    pub fn in_box(&self, p: Point) -> bool {
        p.x >= 0.0 && p.x <= self.width && p.y >= 0.0 && p.y <= self.height
    }
}

/// One projectile hit: where, how fast, and the seed of its randomness.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Strike {
    /// Impact point, metres from the lower-left corner.
    pub at: Point,
    /// Impact velocity, m/s, in `[0, 2000]`. The report's ball breaks the
    /// default pane at about 10 m/s at the centre.
    pub velocity: f64,
    /// Seed of every random choice this strike makes.
    pub seed: u64,
}

impl Strike {
    /// A strike at `at` with `velocity` m/s and `seed`.
    pub fn new(at: Point, velocity: f64, seed: u64) -> Self {
        Strike { at, velocity, seed }
    }

    /// Checks the strike against `pane`: finite numbers, velocity in range,
    /// the point on the pane (its edge allowed): inside its outline, not
    /// only its bounding box.
    pub fn validate(&self, pane: &Pane) -> Result<(), Error> {
        check_range("strike x", self.at.x, f64::MIN, f64::MAX, "")?;
        check_range("strike y", self.at.y, f64::MIN, f64::MAX, "")?;
        check_range(
            "velocity",
            self.velocity,
            0.0,
            MAX_VELOCITY,
            "velocity must be between 0 and 2000 m/s",
        )?;
        if !pane.in_box(self.at) {
            return Err(Error::StrikeOffPane {
                x: self.at.x,
                y: self.at.y,
                width: pane.width,
                height: pane.height,
            });
        }
        if !pane.contains(self.at) {
            return Err(Error::StrikeOffOutline {
                x: self.at.x,
                y: self.at.y,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_pane_is_valid() {
        assert_eq!(Pane::default().validate(), Ok(()));
    }

    #[test]
    fn bad_panes_are_rejected() {
        for (w, h, t) in [
            (f64::NAN, 1.0, 0.006),
            (1.0, f64::INFINITY, 0.006),
            (0.0, 1.0, 0.006),
            (-1.0, 1.0, 0.006),
            (1.0, 1.0, 0.0),
            (1.0, 1.0, -0.006),
            (1.0, 1.0, 0.000_499),
            (1.0, 1.0, 2.2e-308),
            (1e9, 1.0, 0.006),
            (100.0, 0.5, 0.006),
        ] {
            assert!(Pane::new(w, h, t).validate().is_err(), "{w} {h} {t}");
        }
    }

    #[test]
    fn strikes_on_the_edge_are_allowed_off_it_are_not() {
        let pane = Pane::default();
        let ok = |x, y| Strike::new(Point::new(x, y), 20.0, 0).validate(&pane);
        assert_eq!(ok(0.0, 0.0), Ok(()));
        assert_eq!(ok(1.4, 0.7), Ok(()));
        assert!(matches!(ok(1.5, 0.7), Err(Error::StrikeOffPane { .. })));
        assert!(matches!(ok(-1e-9, 0.7), Err(Error::StrikeOffPane { .. })));
        assert!(matches!(ok(f64::NAN, 0.7), Err(Error::NotFinite { .. })));
        let fast = Strike::new(pane.center(), 2000.1, 0).validate(&pane);
        assert!(matches!(fast, Err(Error::OutOfRange { .. })));
        let slow = Strike::new(pane.center(), -1.0, 0).validate(&pane);
        assert!(matches!(slow, Err(Error::OutOfRange { .. })));
    }
}
