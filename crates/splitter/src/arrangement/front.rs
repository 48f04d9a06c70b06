//! When each crack edge formed, as distances along the crack tree.
//!
//! A crack front runs from the impact at the glass's crack speed, so the
//! time the front reached a point is the distance it ran to get there
//! divided by that speed. The arrangement keeps the distance (metres, no
//! model needed) at both ends of every crack edge, with the strike that
//! grew it; [`crate::Fracture::crack_times`] divides by the speed.
//!
//! Runs stay exact under the arrangement's edits: an edge split at a point
//! gives both pieces the run interpolated there (linear along a straight
//! crack that grew at one speed), so a crack cut by a later one keeps its
//! own times.

use crate::geometry::Point;

/// Where a growing crack's front is: the strike that grows it, and how far
/// it has run from that strike's impact along the crack tree, metres.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Front {
    /// Index of the strike (in [`crate::Fracture::strikes`]) growing the crack.
    pub strike: u32,
    /// Distance run from the impact along the cracks, metres.
    pub run: f64,
}

impl Front {
    /// The front of strike `strike` at distance `run` metres.
    pub fn new(strike: u32, run: f64) -> Self {
        Front { strike, run }
    }

    /// The same front `distance` metres farther on.
    pub fn ahead(self, distance: f64) -> Self {
        Front {
            run: self.run + distance,
            ..self
        }
    }
}

/// When an edge formed: the strike that grew it and the distance its front
/// had run, metres, when it reached the edge's first and second endpoint.
/// Frame edges carry [`Formation::FRAME`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Formation {
    /// Index of the strike that grew the crack (`u32::MAX` for the frame).
    pub strike: u32,
    /// Distance run at the edge's endpoints `a` and `b`, metres.
    pub run: [f64; 2],
}

impl Formation {
    /// The frame's edges: no strike, no run.
    pub const FRAME: Formation = Formation {
        strike: u32::MAX,
        run: [0.0, 0.0],
    };

    /// A crack that grew from `front` at its first endpoint over `length`
    /// metres to its second.
    pub(crate) fn grown(front: Front, length: f64) -> Self {
        Formation {
            strike: front.strike,
            run: [front.run, front.run + length],
        }
    }

    /// A crack reached straight from `origin` (an impact) by a front that
    /// spreads out from it: each end at its distance from the origin.
    pub(crate) fn spread(strike: u32, origin: Point, a: Point, b: Point) -> Self {
        Formation {
            strike,
            run: [a.distance(origin), b.distance(origin)],
        }
    }

    /// The run at `at`, a point on the segment `a b` this edge spans
    /// (linear along it; `at` is projected on the segment, no square root).
    pub(crate) fn run_at(&self, a: Point, b: Point, at: Point) -> f64 {
        let ab = b - a;
        let squared = ab.dot(ab);
        if squared == 0.0 {
            return self.run[0];
        }
        let t = ((at - a).dot(ab) / squared).clamp(0.0, 1.0);
        self.run[0] + (self.run[1] - self.run[0]) * t
    }

    /// This edge split at run `mid`: the part from `a` and the part to `b`.
    pub(crate) fn split(self, mid: f64) -> (Self, Self) {
        (
            Formation {
                run: [self.run[0], mid],
                ..self
            },
            Formation {
                run: [mid, self.run[1]],
                ..self
            },
        )
    }

    /// The front where this crack edge ends (its second endpoint).
    pub fn end(&self) -> Front {
        Front::new(self.strike, self.run[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_split_keeps_the_runs_linear() {
        let (a, b) = (Point::new(0.0, 0.0), Point::new(0.3, 0.4));
        let f = Formation::grown(Front::new(2, 0.1), 0.5);
        let mid = f.run_at(a, b, Point::new(0.15, 0.2));
        assert!((mid - 0.35).abs() < 1e-15);
        let (first, second) = f.split(mid);
        assert_eq!(first.run, [0.1, mid]);
        assert_eq!(second.run, [mid, 0.6]);
        assert_eq!(second.strike, 2);
        assert_eq!(second.end(), Front::new(2, 0.6));
    }

    #[test]
    fn a_spreading_front_reaches_each_end_at_its_distance() {
        let o = Point::new(1.0, 1.0);
        let f = Formation::spread(0, o, Point::new(1.0, 2.0), Point::new(4.0, 5.0));
        assert_eq!(f.run, [1.0, 5.0]);
    }
}
