//! The rectangle's border as the bulk path sees it: the pane's
//! [`FrameBox`] and the band of two tolerances along it where Voronoi
//! corners snap onto the frame.

use crate::frame_box::{FrameBox, Side};
use crate::geometry::Point;

/// The rectangle and its snapping band.
pub(super) struct Border {
    /// The pane's bounding box.
    pub frame: FrameBox,
    /// Width of the band along the border where a corner is moved onto
    /// it, metres ([`crate::tolerance::CLOSE`] tolerances).
    pub band: f64,
}

impl Border {
    /// True when `along` (metres along `side`) is more than the band from
    /// both of the side's corners.
    pub fn clear_of_corners(&self, side: Side, along: f64) -> bool {
        along > self.band && along < self.frame.length(side) - self.band
    }

    /// True when the box of `p q` reaches within the band of the
    /// rectangle.
    pub fn near(&self, p: Point, q: Point) -> bool {
        let (w, h, band) = (self.frame.w, self.frame.h, self.band);
        p.x.max(q.x) >= -band
            && p.x.min(q.x) <= w + band
            && p.y.max(q.y) >= -band
            && p.y.min(q.y) <= h + band
    }

    /// Distance from `p` to the border, metres (inside or out).
    fn distance(&self, p: Point) -> f64 {
        let (w, h) = (self.frame.w, self.frame.h);
        let (dx, dy) = ((-p.x).max(p.x - w), (-p.y).max(p.y - h));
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
    pub fn place(&self, c: Point) -> Option<(Point, Option<Side>)> {
        if self.distance(c) > self.band {
            return Some((c, None));
        }
        let (w, h) = (self.frame.w, self.frame.h);
        let gaps = [c.y.abs(), (c.x - w).abs(), (c.y - h).abs(), c.x.abs()];
        let side = Side::ALL
            .into_iter()
            .min_by(|&i, &j| gaps[i.index()].total_cmp(&gaps[j.index()]))?;
        let x = self.frame.project(side, c);
        self.clear_of_corners(side, self.frame.along(side, x))
            .then_some((x, Some(side)))
    }

    /// A distance from `p` far enough that a ray's far end is off the
    /// pane, metres.
    pub fn reach(&self, p: Point) -> f64 {
        let (w, h) = (self.frame.w, self.frame.h);
        2.0 * (p.distance(Point::new(0.5 * w, 0.5 * h)) + w + h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BORDER: Border = Border {
        frame: FrameBox { w: 2.0, h: 1.0 },
        band: 0.01,
    };

    #[test]
    fn corners_near_the_border_snap_onto_it_but_not_near_a_pane_corner() {
        let (x, side) = BORDER.place(Point::new(1.0, 0.995)).expect("placed");
        assert_eq!((x, side), (Point::new(1.0, 1.0), Some(Side::Top)));
        let (x, side) = BORDER.place(Point::new(1.0, 0.5)).expect("placed");
        assert_eq!((x, side), (Point::new(1.0, 0.5), None));
        assert!(BORDER.place(Point::new(1.995, 0.995)).is_none());
        assert!(!BORDER.clear_of_corners(Side::Top, 1.995));
    }
}
