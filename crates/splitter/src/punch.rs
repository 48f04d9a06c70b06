//! Laminated glass: a hard enough hit tears the interlayer and knocks out
//! a disc about the projectile's size.
//!
//! The disc is a regular polygon inscribed in the projectile's circle (kept
//! on the pane), cut into the arrangement as cracks; the pieces inside it
//! are the only ones laminated glass lets fall. Where the disc reaches into
//! an old hole, only the part of its outline over glass is cut (there is
//! nothing to tear in the hole), so a second punch beside the first
//! enlarges the hole: the glass pieces inside the new disc fall, and the
//! pieces that already fell keep their records.

use crate::arrangement::{Arrangement, Front, Step, VertexId};
use crate::fragments::Fragment;
use crate::geometry::{on_segment, orient, point_in_ring, Point};

/// Sides of the punched polygon.
const SIDES: usize = 16;

/// The punched polygon around `centre` of `radius` metres, counter-clockwise,
/// its corners moved onto the pane where they fall off a rectangular one
/// (a shaped pane's outline clips the sides instead, in [`cut`]).
pub(crate) fn polygon(arrangement: &Arrangement, centre: Point, radius: f64) -> Vec<Point> {
    let pane = arrangement.pane();
    (0..SIDES)
        .map(|k| {
            let angle = 2.0 * core::f64::consts::PI * k as f64 / SIDES as f64;
            let p = centre + Point::from_angle(angle) * radius;
            if !pane.is_rectangle() {
                // An outline clips the disc's sides when they are cut.
                return p;
            }
            Point::new(p.x.clamp(0.0, pane.width), p.y.clamp(0.0, pane.height))
        })
        .collect()
}

/// Cuts `ring` into the arrangement where it runs over glass: each side
/// runs from corner to corner, going on from wherever it meets an existing
/// crack, except across the pieces that already fell (`fallen`): the parts
/// of a side inside an old hole cut nothing (there is no glass there), so
/// the disc's outline there is the hole's own, and the hole's record stays
/// one face. A disc reaching into an old hole thus enlarges it.
///
/// `impact` is the strike's number and where it hit: the projectile tears
/// the outline from each corner (or the start of a span over glass) as it
/// gets there, straight from the impact, and the tear runs on along the
/// side.
pub(crate) fn cut(
    arrangement: &mut Arrangement,
    ring: &[Point],
    fallen: &[Fragment],
    (strike, centre): (u32, Point),
) {
    let reach = crate::tolerance::CLOSE * arrangement.tolerance();
    // The vertex the cut has reached at the end of the last side, when it
    // ran over glass up to that corner.
    let mut reached: Option<VertexId> = None;
    for k in 0..ring.len() {
        let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
        let mut at_corner = reached.take();
        let mut spans = glass_spans(fallen, a, b);
        if let Some(outline) = arrangement.pane().outline() {
            spans = crate::outline::intersect_spans(&spans, &outline.spans(a, b));
        }
        for (t0, t1) in spans {
            let (start, target) = (a + (b - a) * t0, a + (b - a) * t1);
            if t0 > 0.0 && t1 < 1.0 && start.distance(target) <= reach {
                continue; // A sliver between two holes: nothing to cut.
            }
            // A span that starts on a hole's outline starts afresh there.
            let from = match at_corner.take() {
                Some(v) if t0 == 0.0 => v,
                _ => match arrangement.insert_point(start) {
                    Some(v) => v,
                    None => continue,
                },
            };
            let front = Front::new(strike, arrangement.position(from).distance(centre));
            let end = if on_frame(arrangement, a, b) {
                reach_along_frame(arrangement, from, target, reach)
            } else {
                run(arrangement, (from, front), target, reach)
            };
            if t1 == 1.0 {
                reached = end;
            }
        }
    }
}

/// Cuts from vertex `from` (the tear's front there) towards `target`,
/// going on from each crack met on the way, until within `reach` metres of
/// it; returns the vertex reached, or `None` when the target cannot be put
/// in.
fn run(
    arrangement: &mut Arrangement,
    (mut from, mut front): (VertexId, Front),
    target: Point,
    reach: f64,
) -> Option<VertexId> {
    // Each crack met on the way splits the side; a side along an existing
    // crack adds nothing and jumps to the target.
    for _ in 0..256 {
        if arrangement.position(from).distance(target) <= reach {
            break;
        }
        let start = arrangement.position(from);
        match arrangement.extend_front(from, target, front) {
            Step::Open(v) | Step::Joined(v) if v != from => from = v,
            _ => from = arrangement.insert_point(target)?,
        }
        front = front.ahead(arrangement.position(from).distance(start));
    }
    Some(from)
}

/// True when the side `a b` lies along one edge of the pane: its corners
/// were moved onto the frame, and the frame is already a crack's end there.
fn on_frame(arrangement: &Arrangement, a: Point, b: Point) -> bool {
    let pane = arrangement.pane();
    if !pane.is_rectangle() {
        return false;
    }
    let border = |u: f64, v: f64, far: f64| u == v && (u == 0.0 || u == far);
    border(a.x, b.x, pane.width) || border(a.y, b.y, pane.height)
}

/// A side along the frame cuts nothing: the outline goes on from its far
/// corner, put on the frame. Returns the vertex there (`from` when within
/// `reach` metres of `target`), or `None` when it cannot be put in.
///
/// The side is not cut even when `from` (the vertex the last side reached,
/// within `reach` of this side's start) lies a little off the frame: a
/// tear from there would run within a few tolerances of the frame for the
/// whole side, through whatever lies along it, a hole's piece included.
fn reach_along_frame(
    arrangement: &mut Arrangement,
    from: VertexId,
    target: Point,
    reach: f64,
) -> Option<VertexId> {
    if arrangement.position(from).distance(target) <= reach {
        return Some(from);
    }
    let end = arrangement.insert_point(target)?;
    Some(end)
}

/// The parts of the side `a b` that lie over glass, outside every piece in
/// `fallen`, as parameter intervals `(t0, t1)` of `[0, 1]` along it, in
/// order. The whole side, `[(0, 1)]`, when it passes no fallen piece.
fn glass_spans(fallen: &[Fragment], a: Point, b: Point) -> Vec<(f64, f64)> {
    if a == b {
        return vec![(0.0, 1.0)];
    }
    let side = Bounds::of(&[a, b]);
    let near: Vec<&Fragment> = fallen
        .iter()
        .filter(|f| Bounds::of(&f.outer).overlaps(&side))
        .collect();
    let mut cuts = vec![0.0, 1.0];
    for f in &near {
        for ring in std::iter::once(&f.outer).chain(&f.holes) {
            for i in 0..ring.len() {
                crossings(a, b, ring[i], ring[(i + 1) % ring.len()], &mut cuts);
            }
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut spans: Vec<(f64, f64)> = Vec::new();
    for w in cuts.windows(2) {
        let mid = a + (b - a) * (0.5 * (w[0] + w[1]));
        let fell = near.iter().any(|f| {
            point_in_ring(&f.outer, mid) && !f.holes.iter().any(|h| point_in_ring(h, mid))
        });
        match spans.last_mut() {
            _ if fell => {}
            Some(last) if last.1 == w[0] => last.1 = w[1],
            _ => spans.push((w[0], w[1])),
        }
    }
    spans
}

/// Pushes onto `cuts` the parameters along `a b` where the segment `r s`
/// crosses or touches it (exact signs; the parameter itself is rounded).
fn crossings(a: Point, b: Point, r: Point, s: Point, cuts: &mut Vec<f64>) {
    let (o1, o2) = (orient(a, b, r), orient(a, b, s));
    let along = |p: Point| {
        let ab = b - a;
        ((p - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0)
    };
    if (o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0) {
        let (o3, o4) = (orient(r, s, a), orient(r, s, b));
        if (o3 >= 0.0 && o4 <= 0.0) || (o3 <= 0.0 && o4 >= 0.0) {
            cuts.push((o3 / (o3 - o4)).clamp(0.0, 1.0));
        }
    }
    for (p, o) in [(r, o1), (s, o2)] {
        if o == 0.0 && on_segment(a, b, p) {
            cuts.push(along(p));
        }
    }
}

/// An axis-aligned box.
struct Bounds([f64; 4]);

impl Bounds {
    fn of(points: &[Point]) -> Self {
        let init = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        Bounds(points.iter().fold(init, |[x0, y0, x1, y1], p| {
            [x0.min(p.x), y0.min(p.y), x1.max(p.x), y1.max(p.y)]
        }))
    }

    fn overlaps(&self, o: &Bounds) -> bool {
        let ([x0, y0, x1, y1], [u0, v0, u1, v1]) = (self.0, o.0);
        x0 <= u1 && u0 <= x1 && y0 <= v1 && v0 <= y1
    }
}

/// True when `fragment` lies inside one of the punched `rings` (tested at
/// the centre of its largest triangle).
pub(crate) fn is_punched(fragment: &Fragment, rings: &[Vec<Point>]) -> bool {
    let largest = fragment
        .triangles
        .iter()
        .max_by(|a, b| twice_area(a).total_cmp(&twice_area(b)));
    let Some([a, b, c]) = largest else {
        return false;
    };
    let inside = (a + b + c) * (1.0 / 3.0);
    rings.iter().any(|ring| point_in_ring(ring, inside))
}

fn twice_area([a, b, c]: &[Point; 3]) -> f64 {
    (*b - *a).cross(*c - *a)
}
