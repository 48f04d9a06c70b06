//! The Voronoi cells straight into the arrangement and out as fragments.
//!
//! Every Delaunay triangle's circumcentre is computed once, so neighbouring
//! cells share their corners bit for bit. Corners closer than the
//! arrangement's tolerance are one corner (union-find over the Delaunay
//! edges whose Voronoi edge is that short; the group's lowest triangle
//! gives the position), and the Voronoi edges between them vanish. Each
//! remaining Voronoi edge is clipped to the pane once, from its endpoints
//! in a canonical order (lower group first), so both cells it parts see the
//! same frame crossing. Each crack is recorded as a side of the two seeds'
//! cells it parts, and the cells are chained from their sides (see
//! [`super::cells`]), going along the frame between an exit and the next
//! entry.
//!
//! A corner within two tolerances of the border is moved onto it (it is a
//! frame vertex then, and its sides beyond the frame vanish). A hull
//! edge's Voronoi ray is an edge to a point far off the pane, clipped like
//! the others, so a hull seed's open cell may reach into the pane too.
//!
//! Nothing is committed unless every check passes, each exact or
//! conservative (otherwise the caller dices by [`Arrangement::extend`]):
//! - no corner within two tolerances of a pane corner, no frame crossing
//!   within two tolerances of a pane corner or of another frame vertex, no
//!   side touching the frame two tolerances long or less, and interior
//!   sides longer than the tolerance (the merge): the one-tolerance rule
//!   holds without further snapping;
//! - every cell a strictly convex counter-clockwise ring (exact `orient`);
//! - every crack a side of exactly two cells, once each way, and every
//!   frame piece a side of exactly one;
//! - the cells' areas summing to the pane's.
//!
//! Separation ([`Arrangement::is_well_separated`]) is claimed only when
//! every ring vertex is a tolerance or more from the lines of the sides
//! next to its neighbours (for a convex cell the nearest sides it is not
//! on; a vertex near an edge is near a side of one of its own cells).
//!
//! The fragments are exactly those [`crate::fragments::build`] would find
//! on the same arrangement: same rings from the same first vertex (the
//! origin of the ring's lowest half-edge, which is also the face key), same
//! area and frame contact bits, in key order (a unit test compares them).

use super::cells::{self, Frame, Side, Sides};
use crate::arrangement::Arrangement;
use crate::fragments::Faces;
use crate::geometry::Point;
use spade::{DelaunayTriangulation, Point2, Triangulation};

const NONE: u32 = u32::MAX;

/// The group of the point at infinity a hull edge's Voronoi ray runs to.
const FAR: u32 = u32::MAX - 1;

type Delaunay = DelaunayTriangulation<Point2<f64>>;

/// Root of `f`'s group (the lowest face index in it), halving paths.
fn find(parent: &mut [u32], mut f: u32) -> u32 {
    while parent[f as usize] != f {
        let up = parent[parent[f as usize] as usize];
        parent[f as usize] = up;
        f = up;
    }
    f
}

/// Dices the intact `arrangement` along `delaunay`'s Voronoi cells, or
/// returns `None` (changing nothing) when a check fails or the
/// arrangement is not intact. `impact`: the strike's number and origin,
/// from which the break spreads (see [`Arrangement::insert_planar`]).
pub(super) fn dice(
    arrangement: &mut Arrangement,
    delaunay: &Delaunay,
    impact: (u32, Point),
) -> Option<Faces> {
    if arrangement.vertices().len() != 4 || arrangement.edges().len() != 4 {
        return None;
    }
    let pane = arrangement.pane().clone();
    let (w, h) = (pane.width, pane.height);
    let tol = arrangement.tolerance();
    let band = crate::tolerance::CLOSE * tol;

    // Corners, merged.
    let faces = delaunay.num_all_faces();
    let mut centre = vec![Point::default(); faces];
    for face in delaunay.inner_faces() {
        let c = face.circumcenter();
        centre[face.fix().index()] = Point::new(c.x, c.y);
    }
    let mut parent: Vec<u32> = (0..faces as u32).collect();
    let edges = delaunay.num_undirected_edges();
    // Per undirected Delaunay edge: both faces' groups, or NONE.
    let mut groups = vec![[NONE; 2]; edges];
    for edge in delaunay.undirected_edges() {
        let d = edge.as_directed();
        let inner = |f: spade::handles::FaceHandle<'_, _, _, _, _, _>| {
            f.as_inner().map(|f| f.fix().index() as u32)
        };
        let (l, r) = match (inner(d.face()), inner(d.rev().face())) {
            (Some(l), Some(r)) => (l, r),
            // A hull edge: its Voronoi edge is a ray from the inner face's
            // corner out to a point at infinity.
            (Some(l), None) => {
                groups[edge.fix().index()] = [l, FAR];
                continue;
            }
            (None, Some(r)) => {
                groups[edge.fix().index()] = [FAR, r];
                continue;
            }
            (None, None) => continue,
        };
        groups[edge.fix().index()] = [l, r];
        let gap = centre[l as usize] - centre[r as usize];
        if gap.dot(gap) <= tol * tol {
            let (a, b) = (find(&mut parent, l), find(&mut parent, r));
            let (lo, hi) = (a.min(b), a.max(b));
            parent[hi as usize] = lo;
        }
    }

    // Clipped Voronoi edges as cracks, in Delaunay edge order.
    let mut points: Vec<Point> = Vec::with_capacity(2 * delaunay.num_vertices());
    let mut vertex_of = vec![NONE; faces];
    // Frame crossings per side: (position along the side, vertex id).
    let mut crossings: [Vec<(f64, u32)>; 4] = Default::default();
    let mut cracks: Vec<[u32; 2]> = Vec::with_capacity(3 * delaunay.num_vertices());
    // Per crack: the seed whose cell has it as a side forwards, and the one
    // that has it backwards.
    let mut parted: Vec<[u32; 2]> = Vec::with_capacity(cracks.capacity());
    let mut sides = Sides::new(delaunay.num_vertices());
    let near_pane = |p: Point, q: Point| {
        p.x.max(q.x) >= -band
            && p.x.min(q.x) <= w + band
            && p.y.max(q.y) >= -band
            && p.y.min(q.y) <= h + band
    };
    // Distance from `p` to the pane's border.
    let to_border = |p: Point| {
        let (dx, dy) = ((-p.x).max(p.x - w), (-p.y).max(p.y - h));
        if dx <= 0.0 && dy <= 0.0 {
            -(dx.max(dy))
        } else {
            dx.max(0.0).hypot(dy.max(0.0))
        }
    };
    // Position along frame side `side` (counter-clockwise from its corner).
    let along = |side: usize, x: Point| match side {
        0 => x.x,
        1 => x.y,
        2 => w - x.x,
        _ => h - x.y,
    };
    // A corner within two tolerances of the border moves onto it (it is a
    // frame vertex then, and the sides it had beyond the frame vanish);
    // near a pane corner, the bulk path gives up.
    let place = |c: Point| -> Option<(Point, Option<usize>)> {
        if to_border(c) > band {
            return Some((c, None));
        }
        let gaps = [c.y.abs(), (c.x - w).abs(), (c.y - h).abs(), c.x.abs()];
        let side = (0..4).min_by(|&i, &j| gaps[i].total_cmp(&gaps[j]))?;
        let x = match side {
            0 => Point::new(c.x, 0.0),
            1 => Point::new(w, c.y),
            2 => Point::new(c.x, h),
            _ => Point::new(0.0, c.y),
        };
        let length = if side % 2 == 0 { w } else { h };
        let a = along(side, x);
        (a > band && a < length - band).then_some((x, Some(side)))
    };
    // Far enough out that a ray's far end is off the pane.
    let reach = |p: Point| 2.0 * (p.distance(Point::new(0.5 * w, 0.5 * h)) + w + h);
    for edge in delaunay.undirected_edges() {
        let e = edge.fix().index();
        let pair = &mut groups[e];
        if pair[0] == NONE {
            continue;
        }
        let root = |g: u32, parent: &mut [u32]| if g == FAR { FAR } else { find(parent, g) };
        let (a, b) = (root(pair[0], &mut parent), root(pair[1], &mut parent));
        *pair = [a, b];
        if a == b {
            continue;
        }
        // FAR is above every face index: a ray runs from its corner out.
        let (lo, hi) = (a.min(b), a.max(b));
        let p = centre[lo as usize];
        let q = if hi == FAR {
            // Outwards: to the right of the hull edge with the inner face
            // on its left.
            let d = edge.as_directed();
            let d = if a == FAR { d.rev() } else { d };
            let [u, v] = d.positions();
            let out = Point::new(v.y - u.y, u.x - v.x);
            let length = out.length();
            if length == 0.0 || !length.is_finite() {
                return None;
            }
            p + out * (reach(p) / length)
        } else {
            centre[hi as usize]
        };
        if !near_pane(p, q) {
            continue;
        }
        let ((p, sp), (q, sq)) = (place(p)?, place(q)?);
        if sp.is_some() && sp == sq {
            // Both ends on one side: the frame is already there.
            continue;
        }
        // Both ends more than two tolerances inside: nothing to clip (the
        // clip would give exactly this).
        let inside = |c: Point| c.x > 0.0 && c.x < w && c.y > 0.0 && c.y < h;
        let clipped = if sp.is_none() && sq.is_none() && inside(p) && inside(q) {
            Some(((0.0, None), (1.0, None)))
        } else {
            clip(p, q, w, h)
        };
        let Some(((t0, s0), (t1, s1))) = clipped else {
            continue;
        };
        let mut end =
            |t: f64, side: Option<usize>, group: u32, at: Point, snapped: Option<usize>| {
                let Some(side) = side else {
                    let v = &mut vertex_of[group as usize];
                    if *v == NONE {
                        *v = 4 + points.len() as u32;
                        points.push(at);
                        if let Some(side) = snapped {
                            crossings[side].push((along(side, at), *v));
                        }
                    }
                    return Some(*v);
                };
                let mut x = p + (q - p) * t;
                match side {
                    0 => (x.x, x.y) = (x.x.clamp(0.0, w), 0.0),
                    1 => (x.x, x.y) = (w, x.y.clamp(0.0, h)),
                    2 => (x.x, x.y) = (x.x.clamp(0.0, w), h),
                    _ => (x.x, x.y) = (0.0, x.y.clamp(0.0, h)),
                }
                let along = along(side, x);
                let length = if side % 2 == 0 { w } else { h };
                if along <= band || along >= length - band {
                    return None;
                }
                let v = 4 + points.len() as u32;
                points.push(x);
                crossings[side].push((along, v));
                Some(v)
            };
        let u = end(t0, s0, lo, p, sp)?;
        let v = end(t1, s1, hi, q, sq)?;
        let (pu, pv) = (points[u as usize - 4], points[v as usize - 4]);
        let on_frame = s0.or(s1).or(sp).or(sq).is_some();
        if on_frame && pu.distance(pv) <= band {
            return None;
        }
        cracks.push([u, v]);
        // A cell's side runs from the right face's corner to the left
        // face's: forwards (u to v, from the lower group) for the seed
        // whose right face is the lower group.
        let d = edge.as_directed();
        let (from, to) = (d.from().fix().index(), d.to().fix().index());
        parted.push(if b == lo {
            [from as u32, to as u32]
        } else {
            [to as u32, from as u32]
        });
        sides.count(from);
        sides.count(to);
    }

    // The frame: corner i, the crossings on side i in order, corner i + 1.
    // `frame_next[v]` = (next vertex counter-clockwise, frame edge id).
    let total = 4 + points.len();
    let mut frame_next = vec![(NONE, NONE); total];
    let mut sides_of: [Vec<u32>; 4] = Default::default();
    let mut next_edge = 4u32;
    for i in 0..4 {
        let list = &mut crossings[i];
        list.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        if list.windows(2).any(|p| p[1].0 - p[0].0 <= band) {
            return None;
        }
        sides_of[i] = list.iter().map(|&(_, v)| v).collect();
        let mut from = i as u32;
        let mut id = i as u32;
        for &v in sides_of[i].iter().chain([&(((i + 1) % 4) as u32)]) {
            frame_next[from as usize] = (v, id);
            from = v;
            id = next_edge;
            next_edge += 1;
        }
        next_edge -= 1;
    }
    let first_crack = next_edge;
    let edge_count = first_crack as usize + cracks.len();

    // The cells: each crack a side of the two cells it parts.
    sides.finish_counting();
    let mut fill = vec![0u32; sides.seeds()];
    for (k, &[forwards, backwards]) in parted.iter().enumerate() {
        let [u, v] = cracks[k];
        let half = 2 * k as u32;
        let forwards_side = Side {
            from: u,
            to: v,
            half,
        };
        let backwards_side = Side {
            from: v,
            to: u,
            half: half + 1,
        };
        sides.place(forwards as usize, forwards_side, &mut fill);
        sides.place(backwards as usize, backwards_side, &mut fill);
    }
    let position = |v: u32| {
        if v < 4 {
            pane.corners()[v as usize]
        } else {
            points[v as usize - 4]
        }
    };
    let frame = Frame {
        next: &frame_next,
        first_crack,
        edge_count,
    };
    let cells = cells::build(&sides, &frame, position, tol)?;
    if (cells.area - pane.area()).abs() > 1e-9 * pane.area() {
        return None;
    }
    let separated = cells.separated;
    let out = cells.fragments();
    let sides = [
        &sides_of[0][..],
        &sides_of[1][..],
        &sides_of[2][..],
        &sides_of[3][..],
    ];
    arrangement
        .insert_planar(&points, sides, &cracks, separated, impact)
        .then_some(out)
}

/// Liang–Barsky: the parameters where segment `p q` enters and leaves the
/// pane `[0, w] × [0, h]`, each with the side it crosses there (`None`
/// when that end is inside), or `None` when it misses.
#[allow(clippy::type_complexity)]
fn clip(
    p: Point,
    q: Point,
    w: f64,
    h: f64,
) -> Option<((f64, Option<usize>), (f64, Option<usize>))> {
    let d = q - p;
    let (mut t0, mut s0) = (0.0f64, None);
    let (mut t1, mut s1) = (1.0f64, None);
    // Inward-normal form: for each side, f(t) = a + b·t ≥ 0 inside.
    for (side, a, b) in [
        (3usize, p.x, d.x),
        (1, w - p.x, -d.x),
        (0, p.y, d.y),
        (2, h - p.y, -d.y),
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
