//! A pane's outline: any simple polygon.
//!
//! An [`Outline`] is validated once ([`Outline::new`]) and then trusted:
//! 3 to [`MAX_OUTLINE_VERTICES`] vertices, finite, counter-clockwise, with
//! its bounding box's lower-left corner at the origin, simple (no two
//! edges cross or touch, exact predicates), and every vertex at least the
//! pane's length tolerance ([`crate::RELATIVE_TOLERANCE`] × its box's
//! diagonal) from every edge it is not on. Consecutive duplicate vertices
//! (bit-identical, e.g. a closing vertex equal to the first) are merged;
//! any other two vertices closer than the tolerance are refused.
//!
//! The outline's edges are the frame: [`crate::Arrangement`] starts with
//! them as its frame edges, and every clip of a crack, a Voronoi side or a
//! punch against the pane is a clip against them ([`Outline::spans`]).
//! The rectangle is not an `Outline`: a [`crate::Pane`] without one is its
//! `width × height` rectangle, handled by the engine's rectangle code,
//! bit-identical to the engine before outlines.

mod bands;
mod check;
mod error;
mod presets;

pub use error::OutlineError;
pub use presets::{Shape, CHORD_ERROR};

pub(crate) use bands::Place;

use crate::arrangement::RELATIVE_TOLERANCE;
use crate::geometry::{orient, ring_area2, Point};
use bands::Bands;

/// Most vertices an outline may have.
pub const MAX_OUTLINE_VERTICES: usize = 4096;

/// A validated simple polygon, metres, counter-clockwise, its bounding box
/// from the origin to (`width`, `height`). See the module docs.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    points: Vec<Point>,
    width: f64,
    height: f64,
    area: f64,
    perimeter: f64,
    bands: Bands,
}

impl Outline {
    /// Validates `points` (either orientation; shifted so that their
    /// bounding box starts at the origin) as an outline. The error names
    /// the problem and the vertices or edges involved, numbered as given.
    pub fn new(points: &[Point]) -> Result<Outline, OutlineError> {
        if points.len() > MAX_OUTLINE_VERTICES {
            return Err(OutlineError::TooManyVertices {
                count: points.len(),
            });
        }
        if let Some(vertex) = points.iter().position(|p| !p.is_finite()) {
            return Err(OutlineError::NotFinite { vertex });
        }
        let min_x = points.iter().map(|p| p.x).fold(f64::INFINITY, f64::min);
        let min_y = points.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
        let low = Point::new(min_x, min_y);
        // Shift, and merge consecutive duplicates (the last against the
        // first too), keeping each vertex's index as given.
        let mut kept: Vec<Point> = Vec::with_capacity(points.len());
        let mut origin: Vec<usize> = Vec::with_capacity(points.len());
        for (i, &p) in points.iter().enumerate() {
            let q = Point::new(p.x - low.x, p.y - low.y);
            if !q.is_finite() {
                // Finite, but the box is wider than a float holds.
                return Err(OutlineError::NotFinite { vertex: i });
            }
            if kept.last() != Some(&q) {
                kept.push(q);
                origin.push(i);
            }
        }
        while kept.len() > 1 && kept.first() == kept.last() {
            kept.pop();
            origin.pop();
        }
        if kept.len() < 3 {
            return Err(OutlineError::TooFewVertices { count: kept.len() });
        }
        let (a, b) = (kept[0], kept[1]);
        if kept.iter().all(|&p| orient(a, b, p) == 0.0) {
            return Err(OutlineError::ZeroArea);
        }
        let width = kept.iter().map(|p| p.x).fold(0.0, f64::max);
        let height = kept.iter().map(|p| p.y).fold(0.0, f64::max);
        let tolerance = RELATIVE_TOLERANCE * width.hypot(height);
        check::check_simple(&kept, &origin, tolerance)?;
        let twice = ring_area2(&kept);
        if twice == 0.0 {
            return Err(OutlineError::ZeroArea);
        }
        if twice < 0.0 {
            kept.reverse();
        }
        let n = kept.len();
        let perimeter = (0..n).map(|i| kept[i].distance(kept[(i + 1) % n])).sum();
        let bands = Bands::new(&kept, height);
        Ok(Outline {
            points: kept,
            width,
            height,
            area: 0.5 * twice.abs(),
            perimeter,
            bands,
        })
    }

    /// The vertices, counter-clockwise, metres.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The bounding box's width, metres.
    pub fn width(&self) -> f64 {
        self.width
    }

    /// The bounding box's height, metres.
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Enclosed area, square metres.
    pub fn area(&self) -> f64 {
        self.area
    }

    /// Length of the outline (the frame), metres.
    pub fn perimeter(&self) -> f64 {
        self.perimeter
    }

    /// True when this is the axis-aligned rectangle of its bounding box
    /// (four corners, any starting one).
    pub fn is_rectangle(&self) -> bool {
        let (w, h) = (self.width, self.height);
        let corners = [
            Point::new(0.0, 0.0),
            Point::new(w, 0.0),
            Point::new(w, h),
            Point::new(0.0, h),
        ];
        self.points.len() == 4
            && (0..4).any(|s| (0..4).all(|k| self.points[(s + k) % 4] == corners[k]))
    }

    /// True when `p` lies inside the outline or on it (exact).
    pub fn contains(&self, p: Point) -> bool {
        self.place(p) != Place::Outside
    }

    /// Where `p` lies against the outline (exact).
    pub(crate) fn place(&self, p: Point) -> Place {
        self.bands.locate(&self.points, p)
    }

    /// True when `p` and `q` both lie within `reach` metres of one and the
    /// same edge of the outline.
    pub(crate) fn along_one_edge(&self, p: Point, q: Point, reach: f64) -> bool {
        let n = self.points.len();
        let (y0, y1) = (p.y.min(q.y) - reach, p.y.max(q.y) + reach);
        self.bands.edges_between(y0, y1).into_iter().any(|i| {
            let (r, s) = (self.points[i as usize], self.points[(i as usize + 1) % n]);
            let near = |x: Point| crate::geometry::closest_on_segment(r, s, x).1 <= reach;
            near(p) && near(q)
        })
    }

    /// The parts of the segment `a b` inside the outline (its edge
    /// included), as parameter intervals `(t0, t1)` of `[0, 1]` along it,
    /// in order; empty when it misses. Crossings are found with exact
    /// signs (their parameters are rounded); each part between two is
    /// classified at its middle.
    pub(crate) fn spans(&self, a: Point, b: Point) -> Vec<(f64, f64)> {
        let n = self.points.len();
        let mut cuts = vec![0.0, 1.0];
        if a != b {
            let ab = b - a;
            let along = |p: Point| ((p - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
            let (x0, x1) = (a.x.min(b.x), a.x.max(b.x));
            for i in self.bands.edges_between(a.y, b.y) {
                let (r, s) = (self.points[i as usize], self.points[(i as usize + 1) % n]);
                if r.x.max(s.x) < x0 || r.x.min(s.x) > x1 {
                    continue;
                }
                let (o1, o2) = (orient(a, b, r), orient(a, b, s));
                if (o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0) {
                    let (o3, o4) = (orient(r, s, a), orient(r, s, b));
                    if (o3 >= 0.0 && o4 <= 0.0) || (o3 <= 0.0 && o4 >= 0.0) {
                        cuts.push((o3 / (o3 - o4)).clamp(0.0, 1.0));
                    }
                }
                for (p, o) in [(r, o1), (s, o2)] {
                    if o == 0.0 && crate::geometry::on_segment(a, b, p) {
                        cuts.push(along(p));
                    }
                }
            }
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let mut spans: Vec<(f64, f64)> = Vec::new();
        for w in cuts.windows(2) {
            let mid = a + (b - a) * (0.5 * (w[0] + w[1]));
            let inside = self.contains(mid);
            match spans.last_mut() {
                _ if !inside => {}
                Some(last) if last.1 == w[0] => last.1 = w[1],
                _ => spans.push((w[0], w[1])),
            }
        }
        spans
    }
}

/// The parts common to two ordered lists of disjoint intervals.
pub(crate) fn intersect_spans(p: &[(f64, f64)], q: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let (mut i, mut j) = (0, 0);
    while i < p.len() && j < q.len() {
        let lo = p[i].0.max(q[j].0);
        let hi = p[i].1.min(q[j].1);
        if lo < hi {
            out.push((lo, hi));
        }
        if p[i].1 < q[j].1 {
            i += 1;
        } else {
            j += 1;
        }
    }
    out
}
