//! The rectangle's border as the bulk path sees it: its four sides
//! (numbered counter-clockwise from the bottom: 0 bottom, 1 right, 2 top,
//! 3 left, each measured from its first corner), the band of two
//! tolerances along it where corners snap onto the frame, and the
//! Liang–Barsky clip of a segment to the rectangle.

use crate::geometry::Point;

/// The rectangle `[0, w] × [0, h]` (metres) and its snapping band.
pub(super) struct Border {
    /// Width, metres.
    pub w: f64,
    /// Height, metres.
    pub h: f64,
    /// Width of the band along the border where a corner is moved onto
    /// it, metres ([`crate::tolerance::CLOSE`] tolerances).
    pub band: f64,
}

/// Where a clipped segment enters or leaves the rectangle: its parameter
/// along the segment, and the side crossed there (`None`: that end is
/// inside).
pub(super) type ClipEnd = (f64, Option<usize>);

impl Border {
    /// Length of side `side`, metres.
    pub fn length(&self, side: usize) -> f64 {
        if side % 2 == 0 {
            self.w
        } else {
            self.h
        }
    }

    /// Position of `x` (on side `side`) along that side from its first
    /// corner, metres.
    pub fn along(&self, side: usize, x: Point) -> f64 {
        match side {
            0 => x.x,
            1 => x.y,
            2 => self.w - x.x,
            _ => self.h - x.y,
        }
    }

    /// `x` put exactly on side `side`, clamped to the side's extent.
    pub fn onto(&self, side: usize, x: Point) -> Point {
        let (w, h) = (self.w, self.h);
        match side {
            0 => Point::new(x.x.clamp(0.0, w), 0.0),
            1 => Point::new(w, x.y.clamp(0.0, h)),
            2 => Point::new(x.x.clamp(0.0, w), h),
            _ => Point::new(0.0, x.y.clamp(0.0, h)),
        }
    }

    /// True when `along` (metres along a side of length `length`) is more
    /// than the band from both of the side's corners.
    pub fn clear_of_corners(&self, along: f64, length: f64) -> bool {
        along > self.band && along < length - self.band
    }

    /// True when the box of `p q` reaches within the band of the
    /// rectangle.
    pub fn near(&self, p: Point, q: Point) -> bool {
        p.x.max(q.x) >= -self.band
            && p.x.min(q.x) <= self.w + self.band
            && p.y.max(q.y) >= -self.band
            && p.y.min(q.y) <= self.h + self.band
    }

    /// True when `c` is strictly inside the rectangle.
    pub fn inside(&self, c: Point) -> bool {
        c.x > 0.0 && c.x < self.w && c.y > 0.0 && c.y < self.h
    }

    /// Distance from `p` to the border, metres (inside or out).
    fn distance(&self, p: Point) -> f64 {
        let (dx, dy) = ((-p.x).max(p.x - self.w), (-p.y).max(p.y - self.h));
        if dx <= 0.0 && dy <= 0.0 {
            -(dx.max(dy))
        } else {
            dx.max(0.0).hypot(dy.max(0.0))
        }
    }

    /// Where Voronoi corner `c` goes: unchanged when it is farther than the
    /// band from the border; else moved onto the nearest side (and that
    /// side given). `None` when it would land within the band of a pane
    /// corner (the bulk path gives up there).
    pub fn place(&self, c: Point) -> Option<(Point, Option<usize>)> {
        if self.distance(c) > self.band {
            return Some((c, None));
        }
        let gaps = [
            c.y.abs(),
            (c.x - self.w).abs(),
            (c.y - self.h).abs(),
            c.x.abs(),
        ];
        let side = (0..4).min_by(|&i, &j| gaps[i].total_cmp(&gaps[j]))?;
        let x = match side {
            0 => Point::new(c.x, 0.0),
            1 => Point::new(self.w, c.y),
            2 => Point::new(c.x, self.h),
            _ => Point::new(0.0, c.y),
        };
        self.clear_of_corners(self.along(side, x), self.length(side))
            .then_some((x, Some(side)))
    }

    /// A distance from `p` far enough that a ray's far end is off the
    /// pane, metres.
    pub fn reach(&self, p: Point) -> f64 {
        2.0 * (p.distance(Point::new(0.5 * self.w, 0.5 * self.h)) + self.w + self.h)
    }

    /// Liang–Barsky: where segment `p q` enters and leaves the rectangle,
    /// or `None` when it misses.
    pub fn clip(&self, p: Point, q: Point) -> Option<(ClipEnd, ClipEnd)> {
        let d = q - p;
        let (mut t0, mut s0) = (0.0f64, None);
        let (mut t1, mut s1) = (1.0f64, None);
        // Inward-normal form: for each side, f(t) = a + b·t ≥ 0 inside.
        for (side, a, b) in [
            (3usize, p.x, d.x),
            (1, self.w - p.x, -d.x),
            (0, p.y, d.y),
            (2, self.h - p.y, -d.y),
        ] {
            if b == 0.0 {
                if a < 0.0 {
                    return None;
                }
                continue;
            }
            let t = -a / b;
            if b > 0.0 {
                // Entering.
                if t > t0 {
                    t0 = t;
                    s0 = Some(side);
                }
            } else if t < t1 {
                t1 = t;
                s1 = Some(side);
            }
        }
        (t0 < t1).then_some(((t0, s0), (t1, s1)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BORDER: Border = Border {
        w: 2.0,
        h: 1.0,
        band: 0.01,
    };

    #[test]
    fn a_crossing_segment_is_clipped_at_the_sides_it_crosses() {
        let (enter, leave) = BORDER
            .clip(Point::new(-1.0, 0.5), Point::new(3.0, 0.5))
            .expect("crosses");
        assert_eq!(enter, (0.25, Some(3)));
        assert_eq!(leave, (0.75, Some(1)));
        assert!(BORDER
            .clip(Point::new(-1.0, 2.0), Point::new(3.0, 2.0))
            .is_none());
    }

    #[test]
    fn corners_near_the_border_snap_onto_it_but_not_near_a_pane_corner() {
        let (x, side) = BORDER.place(Point::new(1.0, 0.995)).expect("placed");
        assert_eq!((x, side), (Point::new(1.0, 1.0), Some(2)));
        let (x, side) = BORDER.place(Point::new(1.0, 0.5)).expect("placed");
        assert_eq!((x, side), (Point::new(1.0, 0.5), None));
        assert!(BORDER.place(Point::new(1.995, 0.995)).is_none());
        assert_eq!(BORDER.along(2, Point::new(0.5, 1.0)), 1.5);
    }
}
