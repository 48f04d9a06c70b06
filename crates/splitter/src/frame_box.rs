//! The pane's bounding box `[0, w] × [0, h]` (metres): its four sides,
//! numbered counter-clockwise from the bottom as [`crate::Pane::corners`]
//! runs (side `i` goes from corner `i` to corner `i + 1`), and the
//! Liang–Barsky clip of a segment to it. Every clipper to the rectangle
//! (a crack's growth, the dicing paths) uses these, so there is one
//! numbering of the frame's sides.

use crate::geometry::Point;

/// A side of the bounding box.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Side {
    /// `y = 0`, from `(0, 0)` to `(w, 0)`.
    Bottom = 0,
    /// `x = w`, from `(w, 0)` to `(w, h)`.
    Right = 1,
    /// `y = h`, from `(w, h)` to `(0, h)`.
    Top = 2,
    /// `x = 0`, from `(0, h)` to `(0, 0)`.
    Left = 3,
}

impl Side {
    /// The four sides in order.
    pub const ALL: [Side; 4] = [Side::Bottom, Side::Right, Side::Top, Side::Left];

    /// The side's number, 0–3.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// Where a clipped segment enters or leaves the box: its parameter along
/// the segment (0 at its start, 1 at its end), and the side crossed there
/// (`None`: that end is inside).
pub(crate) type Crossing = (f64, Option<Side>);

/// The bounding box of a pane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FrameBox {
    /// Width, metres.
    pub w: f64,
    /// Height, metres.
    pub h: f64,
}

impl FrameBox {
    /// The bounding box of `pane`.
    pub fn of(pane: &crate::Pane) -> Self {
        FrameBox {
            w: pane.width,
            h: pane.height,
        }
    }

    /// Length of `side`, metres.
    pub fn length(&self, side: Side) -> f64 {
        match side {
            Side::Bottom | Side::Top => self.w,
            Side::Right | Side::Left => self.h,
        }
    }

    /// Position of `x` (on `side`) along it from its first corner, metres.
    pub fn along(&self, side: Side, x: Point) -> f64 {
        match side {
            Side::Bottom => x.x,
            Side::Right => x.y,
            Side::Top => self.w - x.x,
            Side::Left => self.h - x.y,
        }
    }

    /// `x` put exactly on `side`'s line (the other coordinate unchanged).
    pub fn project(&self, side: Side, x: Point) -> Point {
        match side {
            Side::Bottom => Point::new(x.x, 0.0),
            Side::Right => Point::new(self.w, x.y),
            Side::Top => Point::new(x.x, self.h),
            Side::Left => Point::new(0.0, x.y),
        }
    }

    /// `x` moved into the box, each coordinate clamped.
    pub fn clamp(&self, x: Point) -> Point {
        Point::new(x.x.clamp(0.0, self.w), x.y.clamp(0.0, self.h))
    }

    /// `x` put exactly on `side`, clamped to the side's extent.
    pub fn onto(&self, side: Side, x: Point) -> Point {
        self.project(side, self.clamp(x))
    }

    /// True when `c` is strictly inside the box.
    pub fn inside(&self, c: Point) -> bool {
        c.x > 0.0 && c.x < self.w && c.y > 0.0 && c.y < self.h
    }

    /// Liang–Barsky: where segment `p q` enters and leaves the box, or
    /// `None` when it misses it or only touches it.
    pub fn clip(&self, p: Point, q: Point) -> Option<(Crossing, Crossing)> {
        let d = q - p;
        let (mut t0, mut s0) = (0.0f64, None);
        let (mut t1, mut s1) = (1.0f64, None);
        // Inward-normal form: for each side, f(t) = a + b·t ≥ 0 inside.
        for (side, a, b) in [
            (Side::Left, p.x, d.x),
            (Side::Right, self.w - p.x, -d.x),
            (Side::Bottom, p.y, d.y),
            (Side::Top, self.h - p.y, -d.y),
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

    const BOX: FrameBox = FrameBox { w: 2.0, h: 1.0 };

    #[test]
    fn a_crossing_segment_is_clipped_at_the_sides_it_crosses() {
        let (enter, leave) = BOX
            .clip(Point::new(-1.0, 0.5), Point::new(3.0, 0.5))
            .expect("crosses");
        assert_eq!(enter, (0.25, Some(Side::Left)));
        assert_eq!(leave, (0.75, Some(Side::Right)));
        let (enter, leave) = BOX
            .clip(Point::new(0.5, 0.5), Point::new(0.5, 3.0))
            .expect("leaves");
        assert_eq!(enter, (0.0, None));
        assert_eq!(leave, (0.2, Some(Side::Top)));
        assert!(BOX
            .clip(Point::new(-1.0, 2.0), Point::new(3.0, 2.0))
            .is_none());
    }

    #[test]
    fn sides_run_counter_clockwise_from_the_corners() {
        let pane = crate::Pane::new(2.0, 1.0, 0.006);
        let corners = pane.corners();
        for side in Side::ALL {
            let (from, to) = (corners[side.index()], corners[(side.index() + 1) % 4]);
            assert_eq!(BOX.along(side, from), 0.0);
            assert_eq!(BOX.along(side, to), BOX.length(side));
            assert_eq!(BOX.onto(side, from), from);
        }
    }
}
