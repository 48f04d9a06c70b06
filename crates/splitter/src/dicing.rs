//! Tempered glass: the whole pane dices into small blunt pieces.
//!
//! Seed points sit on a jittered square grid of spacing `s` (the piece
//! size far from the origin), pulled towards the origin by the radial warp
//! `g(ρ) = ρ − (1 − c)·R·(1 − e^(−ρ/R))`: near the origin distances shrink
//! by `c` (pieces `c` times the size, and squeezed along the radius in the
//! transition, as real tempered glass dices), far away they are unchanged.
//! The pieces are the seeds' Voronoi cells, from `spade`'s Delaunay
//! triangulation. The cells go into the arrangement in one piece (see
//! [`bulk`]: corners shared bit for bit, exact convexity and tiling
//! checks), and the fragments are made from them directly, as
//! [`crate::fragments::build`] would make them. Should a check fail (a
//! near-degenerate corner at the frame), every Voronoi edge goes through
//! [`Arrangement::extend`] instead, like any crack.

mod border;
mod bulk;
mod cells;
mod sweep;

use crate::arrangement::{Arrangement, Front, Step, VertexId};
use crate::fragments::Faces;
use crate::frame_box::FrameBox;
use crate::geometry::Point;
use crate::model::Model;
use crate::rng::Random;
use spade::{DelaunayTriangulation, Point2, Triangulation};

/// Largest jitter of a seed point, as a share of the grid spacing either
/// way: cells stay blunt (no seed too close to another).
const JITTER: f64 = 0.35;

/// The piece size far from the origin, metres: [`Model::dice_size`]
/// thicknesses, or larger if the pane would exceed
/// [`Model::max_dice_pieces`].
pub(crate) fn spacing(model: &Model, arrangement: &Arrangement) -> f64 {
    let pane = arrangement.pane();
    let s = model.dice_size * pane.thickness;
    let pieces = pane.area() / (s * s);
    s * (pieces / model.max_dice_pieces as f64).sqrt().max(1.0)
}

/// Dices the whole pane around `origin` (metres), strike number `strike`'s
/// impact: the break spreads from there, reaching each point at its
/// distance. Returns the pieces (face key and fragment, as
/// [`crate::fragments::build`] would give them, triangles not yet filled)
/// when they were built directly; `None` when the cracks went in one by one
/// and the caller must build the faces.
pub(crate) fn dice(
    arrangement: &mut Arrangement,
    (strike, origin): (u32, Point),
    model: &Model,
    rng: &mut Random,
) -> Option<Faces> {
    let (s, seeds) = capped_seeds(arrangement, origin, model, rng);
    let seeds = sweep::order(seeds);
    let Ok(delaunay) = DelaunayTriangulation::<Point2<f64>>::bulk_load(seeds) else {
        return None;
    };
    arrangement.refine_grid(s);
    // The bulk path clips cells to the rectangle; a shaped pane's cells
    // go in through `extend`, clipped to its outline.
    if arrangement.pane().is_rectangle() {
        if let Some(pieces) = bulk::dice(arrangement, &delaunay, (strike, origin)) {
            return Some(pieces);
        }
    }
    dice_by_extend(arrangement, &delaunay, (strike, origin));
    None
}

/// The seed points and their spacing, at most [`Model::max_dice_pieces`]
/// of them: each seed's cell is convex, so it makes at most one piece of
/// the pane. [`spacing`] aims at the limit, but the denser pieces near the
/// origin can overshoot it; then the spacing grows by the square root of
/// the overshoot and the seeds are drawn again from the same stream. (A
/// cap of a few pieces cannot be met: the seeds around a pane much
/// smaller than their spacing number about nine. After
/// [`MAX_RESPACINGS`] tries the last seeds are taken.)
fn capped_seeds(
    arrangement: &Arrangement,
    origin: Point,
    model: &Model,
    rng: &mut Random,
) -> (f64, Vec<Point2<f64>>) {
    let cap = model.max_dice_pieces as usize;
    let mut s = spacing(model, arrangement);
    for tries in 1.. {
        let mut drawn = rng.clone();
        let seeds = seed_points(arrangement, origin, model, s, &mut drawn);
        if seeds.len() <= cap || tries == MAX_RESPACINGS {
            *rng = drawn;
            return (s, seeds);
        }
        s *= (seeds.len() as f64 / cap as f64).sqrt() * 1.01;
    }
    unreachable!("the loop returns on its last try")
}

/// Most times [`capped_seeds`] draws the seeds.
const MAX_RESPACINGS: u32 = 8;

/// The careful path, for the rare pane the bulk path refuses (a Voronoi
/// corner within two tolerances of the frame, a crossing near a pane
/// corner): every Voronoi edge goes through [`Arrangement::extend`], its
/// front reaching its start straight from the impact (`impact`: strike
/// number and origin).
fn dice_by_extend(
    arrangement: &mut Arrangement,
    delaunay: &DelaunayTriangulation<Point2<f64>>,
    impact: (u32, Point),
) {
    // Each seed's cell has about six corners, each shared by three cells,
    // and six sides, each shared by two.
    let cells = delaunay.num_vertices();
    arrangement.reserve(2 * cells, 3 * cells);
    // The Voronoi corner of each Delaunay triangle, and its vertex once made.
    let mut centres = vec![Point::default(); delaunay.num_all_faces()];
    for face in delaunay.inner_faces() {
        let c = face.circumcenter();
        centres[face.fix().index()] = Point::new(c.x, c.y);
    }
    let mut corner: Vec<Option<VertexId>> = vec![None; delaunay.num_all_faces()];
    for edge in delaunay.undirected_edges() {
        // Two seeds off the pane can still part two cells on it: every
        // edge is clipped (and most dropped) in `add_voronoi_edge`.
        let edge = edge.as_directed();
        let (left, right) = (edge.face(), edge.rev().face());
        if left.is_outer() || right.is_outer() {
            continue;
        }
        let (left, right) = (left.fix().index(), right.fix().index());
        add_voronoi_edge(
            arrangement,
            [(left, centres[left]), (right, centres[right])],
            &mut corner,
            impact,
        );
    }
}

/// The seed points: a jittered grid over the warp's preimage of the pane,
/// warped, kept within `1.5·s` of the pane (the outer ones close the cells
/// along the frame).
fn seed_points(
    arrangement: &Arrangement,
    origin: Point,
    model: &Model,
    s: f64,
    rng: &mut Random,
) -> Vec<Point2<f64>> {
    let pane = arrangement.pane().clone();
    let c = model.dice_centre_scale;
    let r = model.dice_centre_radius * model.unit_length(&pane);
    let margin = 1.5 * s;
    // g(ρ) ≥ ρ − (1 − c)·R: the preimage reaches at most that much farther.
    let reach = (1.0 - c) * r + margin + s;
    let (x0, y0) = (-reach, -reach);
    let columns = ((pane.width + 2.0 * reach) / s).ceil() as usize;
    let rows = ((pane.height + 2.0 * reach) / s).ceil() as usize;
    let mut seeds = Vec::with_capacity(columns * rows);
    for row in 0..rows {
        for column in 0..columns {
            let jx = rng.range(-JITTER, JITTER);
            let jy = rng.range(-JITTER, JITTER);
            let q = Point::new(
                x0 + (column as f64 + 0.5 + jx) * s,
                y0 + (row as f64 + 0.5 + jy) * s,
            );
            let p = warp(q, origin, c, r);
            let near_pane = p.x >= -margin
                && p.x <= pane.width + margin
                && p.y >= -margin
                && p.y <= pane.height + margin;
            if near_pane {
                seeds.push(Point2::new(p.x, p.y));
            }
        }
    }
    seeds
}

/// Pulls `q` towards `origin`: distance ρ becomes `ρ − (1 − c)·R·(1 − e^(−ρ/R))`.
fn warp(q: Point, origin: Point, c: f64, r: f64) -> Point {
    let d = q - origin;
    let rho = d.length();
    if rho == 0.0 || r == 0.0 {
        return q;
    }
    let g = rho - (1.0 - c) * r * (1.0 - libm::exp(-rho / r));
    origin + d * (g / rho)
}

/// Adds the Voronoi edge between two circumcentres (face, position),
/// clipped to the pane (its rectangle, or its outline: then perhaps in
/// several parts). `corner` caches the vertex made for each
/// circumcentre, so neighbouring cells share their corners.
fn add_voronoi_edge(
    arrangement: &mut Arrangement,
    ends: [(usize, Point); 2],
    corner: &mut [Option<VertexId>],
    (strike, origin): (u32, Point),
) {
    let [(fa, a), (fb, b)] = ends;
    let spans = match arrangement.pane().outline() {
        None => clip(arrangement, a, b).into_iter().collect(),
        Some(outline) => outline.spans(a, b),
    };
    for (ta, tb) in spans {
        add_voronoi_span(
            arrangement,
            [(fa, a), (fb, b)],
            (ta, tb),
            corner,
            (strike, origin),
        );
    }
}

/// Adds the part `[ta, tb]` of the Voronoi edge between two circumcentres
/// (face, position) that lies on the pane.
fn add_voronoi_span(
    arrangement: &mut Arrangement,
    ends: [(usize, Point); 2],
    (ta, tb): (f64, f64),
    corner: &mut [Option<VertexId>],
    (strike, origin): (u32, Point),
) {
    let [(fa, a), (fb, b)] = ends;
    let (pa, pb) = (a + (b - a) * ta, a + (b - a) * tb);
    let start = if ta == 0.0 {
        cached(arrangement, corner, fa, pa)
    } else {
        arrangement.insert_point(pa)
    };
    let Some(mut from) = start else {
        return;
    };
    let tolerance = arrangement.tolerance();
    // A straight Voronoi edge meets nothing on its way; should rounding
    // make it touch a neighbour first, it goes on from there.
    for _ in 0..4 {
        let start = arrangement.position(from);
        let front = Front::new(strike, start.distance(origin));
        let end = match arrangement.extend_front(from, pb, front) {
            Step::Open(v) | Step::Joined(v) => v,
            Step::Blocked => from,
        };
        if arrangement.position(end).distance(pb) <= crate::tolerance::CLOSE * tolerance {
            if tb == 1.0 {
                corner[fb].get_or_insert(end);
            }
            return;
        }
        if end == from {
            return;
        }
        from = end;
    }
}

/// The vertex at circumcentre `face` (position `p`), made on first use.
fn cached(
    arrangement: &mut Arrangement,
    corner: &mut [Option<VertexId>],
    face: usize,
    p: Point,
) -> Option<VertexId> {
    if let Some(v) = corner[face] {
        return Some(v);
    }
    let v = arrangement.insert_point(p)?;
    corner[face] = Some(v);
    Some(v)
}

/// The parameter range `[t0, t1]` of segment `a b` inside the pane's
/// bounding box, or `None` when it misses the box or is a point there.
fn clip(arrangement: &Arrangement, a: Point, b: Point) -> Option<(f64, f64)> {
    let ((t0, _), (t1, _)) = FrameBox::of(arrangement.pane()).clip(a, b)?;
    Some((t0, t1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arrangement::BroadPhase;
    use crate::glass::Glass;
    use crate::pane::Pane;

    /// The bulk path builds exactly the faces the generic face walk finds
    /// on the arrangement it made, and the arrangement validates.
    #[test]
    fn bulk_cells_are_the_faces_of_the_arrangement() {
        let model = Model::default();
        let mut bulk = 0;
        for (i, (w, h, t)) in [(0.4, 0.3, 0.006), (0.3, 0.5, 0.003), (0.35, 0.3, 0.012)]
            .into_iter()
            .enumerate()
        {
            for seed in 0..3u64 {
                let pane = Pane::new(w, h, t).with_glass(Glass::Tempered);
                let mut arrangement = Arrangement::new(&pane, 0.05, BroadPhase::Grid).unwrap();
                let mut rng = Random::new(seed + 10 * i as u64);
                let origin = Point::new(w * 0.3, h * (0.2 + 0.3 * seed as f64));
                let pieces = dice(&mut arrangement, (0, origin), &model, &mut rng);
                arrangement.validate().unwrap();
                if let Some(pieces) = pieces {
                    bulk += 1;
                    assert_eq!(pieces, crate::fragments::build(&arrangement));
                }
            }
        }
        assert!(bulk >= 7, "the bulk path ran only {bulk} times of 9");
    }

    /// The bulk path lists its edges in the grid only on first use: a crack
    /// grown afterwards still stops at the first cell side it meets.
    #[test]
    fn cracks_after_bulk_dicing_meet_the_cells() {
        let model = Model::default();
        let pane = Pane::new(0.3, 0.2, 0.006).with_glass(Glass::Tempered);
        let mut arrangement = Arrangement::new(&pane, 0.05, BroadPhase::Grid).unwrap();
        let mut rng = Random::new(3);
        let pieces = dice(
            &mut arrangement,
            (0, Point::new(0.1, 0.1)),
            &model,
            &mut rng,
        );
        assert!(pieces.is_some(), "the bulk path refused this pane");
        let s = spacing(&model, &arrangement);
        let from = arrangement.insert_point(Point::new(0.2, 0.15)).unwrap();
        let end = match arrangement.extend(from, Point::new(0.29, 0.01)) {
            Step::Joined(v) => v,
            other => panic!("the crack did not join a cell side: {other:?}"),
        };
        let start = arrangement.position(from);
        assert!(arrangement.position(end).distance(start) < 2.0 * s);
        arrangement.validate().unwrap();
    }

    /// The careful path (for panes the bulk path refuses) still dices into
    /// a valid arrangement whose faces tile the pane.
    #[test]
    fn the_careful_path_dices_too() {
        let model = Model::default();
        let pane = Pane::new(0.3, 0.25, 0.006).with_glass(Glass::Tempered);
        let mut arrangement = Arrangement::new(&pane, 0.05, BroadPhase::Grid).unwrap();
        let mut rng = Random::new(7);
        let s = spacing(&model, &arrangement);
        let seeds = seed_points(&arrangement, Point::new(0.1, 0.1), &model, s, &mut rng);
        let delaunay = DelaunayTriangulation::<Point2<f64>>::bulk_load(seeds).unwrap();
        arrangement.refine_grid(s);
        dice_by_extend(&mut arrangement, &delaunay, (0, Point::new(0.1, 0.1)));
        arrangement.validate().unwrap();
        let faces = crate::fragments::build(&arrangement);
        assert!(faces.fragments.len() > 500);
        let area: f64 = faces.fragments.iter().map(|f| f.area).sum();
        assert!((area - pane.area()).abs() <= 1e-9 * pane.area());
    }

    /// Spade numbers the pre-sorted seeds exactly as it numbers them
    /// unsorted.
    #[test]
    fn sweep_order_is_spades_order() {
        let model = Model::default();
        let positions = |seeds: Vec<Point2<f64>>| -> Vec<Point2<f64>> {
            let d = DelaunayTriangulation::<Point2<f64>>::bulk_load(seeds).unwrap();
            d.vertices().map(|v| v.position()).collect()
        };
        for seed in 0..4u64 {
            let pane = Pane::new(0.3, 0.2 + 0.05 * seed as f64, 0.006);
            let arrangement = Arrangement::new(&pane, 0.05, BroadPhase::Grid).unwrap();
            let s = spacing(&model, &arrangement);
            let mut rng = Random::new(seed);
            let origin = Point::new(0.1, 0.05 + 0.03 * seed as f64);
            let seeds = seed_points(&arrangement, origin, &model, s, &mut rng);
            let sorted = sweep::order(seeds.clone());
            assert_eq!(positions(sorted), positions(seeds));
        }
    }

    #[test]
    fn the_warp_shrinks_distances_near_the_origin_only() {
        let o = Point::new(0.0, 0.0);
        let (c, r) = (0.4, 0.1);
        let near = warp(Point::new(1e-4, 0.0), o, c, r);
        assert!((near.x / 1e-4 - c).abs() < 1e-3);
        let far = warp(Point::new(5.0, 0.0), o, c, r);
        assert!(((5.0 - far.x) - (1.0 - c) * r).abs() < 1e-12);
        // Monotone along a ray.
        let mut last = 0.0;
        for i in 1..1000 {
            let x = warp(Point::new(i as f64 * 1e-3, 0.0), o, c, r).x;
            assert!(x > last);
            last = x;
        }
    }
}
