//! The Voronoi cells straight into the arrangement and out as fragments.
//!
//! Every Delaunay triangle's circumcentre is computed once, so neighbouring
//! cells share their corners bit for bit. Corners closer than the
//! arrangement's tolerance are one corner (union-find over the Delaunay
//! edges whose Voronoi edge is that short; the group's lowest triangle
//! gives the position), and the Voronoi edges between them vanish. Each
//! remaining Voronoi edge is clipped to the pane once, from its endpoints
//! in a canonical order (lower group first), so both cells it parts see the
//! same frame crossing. The cells are then walked counter-clockwise around
//! their seeds (spade lists a vertex's out-edges in that order), going
//! along the frame between an exit and the next entry.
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

use crate::arrangement::Arrangement;
use crate::fragments::{FaceKey, Fragment};
use crate::geometry::{orient, ring_area, Point};
use crate::triangulate::Triangles;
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
/// arrangement is not intact.
pub(super) fn dice(
    arrangement: &mut Arrangement,
    delaunay: &Delaunay,
) -> Option<Vec<(FaceKey, Fragment)>> {
    if arrangement.vertices().len() != 4 || arrangement.edges().len() != 4 {
        return None;
    }
    let pane = *arrangement.pane();
    let (w, h) = (pane.width, pane.height);
    let tol = arrangement.tolerance();
    let band = 2.0 * tol;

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
        if centre[l as usize].distance(centre[r as usize]) <= tol {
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
    // Per undirected Delaunay edge: its crack, or NONE.
    let mut crack_of = vec![NONE; edges];
    // The lower group of each crack (its first endpoint's side).
    let mut crack_lo: Vec<u32> = Vec::with_capacity(cracks.capacity());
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
        let Some(((t0, s0), (t1, s1))) = clip(p, q, w, h) else {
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
        crack_of[e] = cracks.len() as u32;
        cracks.push([u, v]);
        crack_lo.push(lo);
    }

    // The frame: corner i, the crossings on side i in order, corner i + 1.
    // `frame_next[v]` = (next vertex counter-clockwise, frame edge id).
    let total = 4 + points.len();
    let mut frame_next = vec![(NONE, NONE); total];
    let mut sides: [Vec<u32>; 4] = Default::default();
    let mut next_edge = 4u32;
    for i in 0..4 {
        let list = &mut crossings[i];
        list.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        if list.windows(2).any(|p| p[1].0 - p[0].0 <= band) {
            return None;
        }
        sides[i] = list.iter().map(|&(_, v)| v).collect();
        let mut from = i as u32;
        let mut id = i as u32;
        for &v in sides[i].iter().chain([&(((i + 1) % 4) as u32)]) {
            frame_next[from as usize] = (v, id);
            from = v;
            id = next_edge;
            next_edge += 1;
        }
        next_edge -= 1;
    }
    let first_crack = next_edge;
    let edge_count = first_crack as usize + cracks.len();

    // The cells.
    let position = |v: u32| {
        if v < 4 {
            pane.corners()[v as usize]
        } else {
            points[v as usize - 4]
        }
    };
    let mut used = vec![0u8; edge_count];
    let mut pieces: Vec<(u32, u32, u32)> = Vec::with_capacity(16);
    let mut ring: Vec<(u32, u32)> = Vec::with_capacity(24);
    // Each cell's ring: (vertex, half-edge leaving it) in `rings`.
    let mut cells: Vec<Cell> = Vec::with_capacity(delaunay.num_vertices());
    let mut rings: Vec<(u32, u32)> = Vec::with_capacity(8 * delaunay.num_vertices());
    let mut scratch: Vec<Point> = Vec::with_capacity(24);
    let mut total_area = 0.0;
    let mut separated = true;
    for seed in delaunay.vertices() {
        pieces.clear();
        for d in seed.out_edges() {
            let e = d.as_undirected().fix().index();
            let k = crack_of[e];
            if k == NONE {
                continue;
            }
            let [u, v] = cracks[k as usize];
            let id = first_crack + k;
            // This cell's side runs from the right face's corner to the
            // left face's.
            let canonical = d.fix() == d.as_undirected().as_directed().fix();
            let right = groups[e][usize::from(canonical)];
            if right == crack_lo[k as usize] {
                pieces.push((u, v, 2 * id));
            } else {
                pieces.push((v, u, 2 * id + 1));
            }
        }
        if pieces.is_empty() {
            continue;
        }
        ring.clear();
        let n = pieces.len();
        for i in 0..n {
            let (from, to, half) = pieces[i];
            ring.push((from, half));
            let next = pieces[(i + 1) % n].0;
            if to == next {
                continue;
            }
            // `to` left the pane: follow the frame to where the next side
            // comes back in.
            let mut at = to;
            for _ in 0..6 {
                let (v, id) = frame_next[at as usize];
                if v == NONE {
                    return None;
                }
                ring.push((at, 2 * id));
                at = v;
                if at == next {
                    break;
                }
            }
            if at != next {
                return None;
            }
        }
        let k = ring.len();
        if k < 3 {
            return None;
        }
        // Strictly convex, counter-clockwise; each half-edge once.
        for i in 0..k {
            let (a, b, c) = (
                position(ring[i].0),
                position(ring[(i + 1) % k].0),
                position(ring[(i + 2) % k].0),
            );
            if orient(a, b, c) <= 0.0 {
                return None;
            }
            // Conservative separation: `c`'s distance to the line of the
            // side before it, and `a`'s to the side after it (for a convex
            // ring the nearest sides a vertex is not on).
            let ab = b - a;
            let bc = c - b;
            let cross = ab.cross(c - a);
            if cross < tol * ab.length() || cross < tol * bc.length() {
                separated = false;
            }
            let (half, bit) = (ring[i].1, 1u8 << (ring[i].1 & 1));
            let slot = &mut used[(half >> 1) as usize];
            if *slot & bit != 0 {
                return None;
            }
            *slot |= bit;
        }
        // The ring from the origin of its lowest half-edge, as the face
        // walk would give it; kept as vertex ids until the cells are in
        // key order.
        let start = (0..k).min_by_key(|&i| ring[i].1).unwrap_or(0);
        let key = ring[start].1;
        let offset = rings.len() as u32;
        scratch.clear();
        for j in 0..k {
            let (v, half) = ring[(start + j) % k];
            rings.push((v, half));
            scratch.push(position(v));
        }
        let area = ring_area(&scratch);
        total_area += area;
        cells.push(Cell {
            key,
            offset,
            len: k as u32,
            area,
        });
    }
    // Frame pieces on one side (counter-clockwise), cracks on both.
    let frame_ok = used[..first_crack as usize].iter().all(|&u| u == 1);
    let cracks_ok = used[first_crack as usize..].iter().all(|&u| u == 3);
    if !frame_ok || !cracks_ok || (total_area - pane.area()).abs() > 1e-9 * pane.area() {
        return None;
    }
    // Key order, as the face walk numbers faces.
    cells.sort_unstable_by_key(|c| c.key);
    let mut out = Vec::with_capacity(cells.len());
    for (face, cell) in cells.iter().enumerate() {
        let ring = &rings[cell.offset as usize..(cell.offset + cell.len) as usize];
        let outer: Vec<Point> = ring.iter().map(|&(v, _)| position(v)).collect();
        let mut frame_contact = 0.0;
        for (j, &(_, half)) in ring.iter().enumerate() {
            if (half >> 1) < first_crack {
                frame_contact += outer[j].distance(outer[(j + 1) % outer.len()]);
            }
        }
        let fragment = Fragment {
            id: face as u32,
            outer,
            holes: Vec::new(),
            cracks: Vec::new(),
            area: cell.area,
            frame_contact,
            loose: frame_contact == 0.0,
            triangles: Triangles::default(),
        };
        out.push((cell.key, fragment));
    }
    let sides = [&sides[0][..], &sides[1][..], &sides[2][..], &sides[3][..]];
    arrangement
        .insert_planar(&points, sides, &cracks, separated)
        .then_some(out)
}

/// A cell made: its face key, its ring in the shared buffer, its area.
struct Cell {
    key: FaceKey,
    offset: u32,
    len: u32,
    area: f64,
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
