//! Property tests on panes of any shape: random simple polygons (convex,
//! star-shaped, spiky, thin slivers, many vertices, deep notches) in all
//! three glass kinds, struck several times (a quarter of them first on a
//! frame vertex); after every strike the
//! fracture validates (no crossings, pieces tiling the outline, each
//! loose exactly when its glass's rule says), cracks stay inside the
//! outline and the frame contact adds up to its perimeter.
//!
//! Reproducible like `properties.rs`: a fixed generator seed unless
//! `PROPTEST_RNG_SEED` or `PROPTEST_CASES` say otherwise.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use splitter::{Fracture, Glass, Model, Pane, Point, Random, Strike};
use std::f64::consts::TAU;

fn config(cases: u32) -> ProptestConfig {
    let mut config = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = cases;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(0x0005_4a9e);
    }
    config
}

/// A family of simple polygons, each drawn from a seed.
#[derive(Clone, Copy, Debug)]
enum Family {
    /// Points on an ellipse at random sorted angles.
    Convex,
    /// Random radii at random sorted angles about the centre.
    Star,
    /// Radii alternating between long and short: sharp spikes.
    Spiky,
    /// A long thin lens, 40:1 (at least 1 m long: the short side stays
    /// above the pane's least 1 cm).
    Sliver,
    /// A star of 1000–4096 vertices.
    Many,
    /// A comb: a rectangle with deep slots cut from the top.
    Notched,
}

fn family() -> impl Strategy<Value = Family> {
    prop_oneof![
        Just(Family::Convex),
        Just(Family::Star),
        Just(Family::Spiky),
        Just(Family::Sliver),
        Just(Family::Many),
        Just(Family::Notched),
    ]
}

/// Sorted distinct angles, `n` of them, from `rng`.
fn angles(n: usize, rng: &mut Random) -> Vec<f64> {
    // Evenly spaced with a jitter below half a step: sorted and distinct.
    let step = TAU / n as f64;
    (0..n)
        .map(|k| (k as f64 + rng.range(-0.4, 0.4)) * step)
        .collect()
}

/// The polygon of `family` about `size` metres across, from `seed`.
fn polygon(family: Family, size: f64, seed: u64) -> Vec<Point> {
    let mut rng = Random::new(seed);
    let r = 0.5 * size;
    let around = |angle: f64, radius: f64, squash: f64| {
        Point::new(
            radius * libm::cos(angle),
            squash * radius * libm::sin(angle),
        )
    };
    match family {
        Family::Convex => {
            let n = 3 + (rng.unit() * 40.0) as usize;
            let squash = rng.range(0.3, 1.0);
            angles(n, &mut rng)
                .into_iter()
                .map(|a| around(a, r, squash))
                .collect()
        }
        Family::Star => {
            let n = 5 + (rng.unit() * 60.0) as usize;
            let a = angles(n, &mut rng);
            a.into_iter()
                .map(|a| around(a, r * rng.range(0.25, 1.0), 1.0))
                .collect()
        }
        Family::Spiky => {
            let n = 2 * (4 + (rng.unit() * 30.0) as usize);
            let inner = rng.range(0.05, 0.3);
            angles(n, &mut rng)
                .into_iter()
                .enumerate()
                .map(|(k, a)| around(a, if k % 2 == 0 { r } else { r * inner }, 1.0))
                .collect()
        }
        Family::Sliver => {
            let n = 6 + (rng.unit() * 30.0) as usize;
            let r = r.max(0.5);
            angles(n, &mut rng)
                .into_iter()
                .map(|a| around(a, r, 1.0 / 40.0))
                .collect()
        }
        Family::Many => {
            let n = 1000 + (rng.unit() * 3096.0) as usize;
            angles(n, &mut rng)
                .into_iter()
                .map(|a| around(a, r * rng.range(0.8, 1.0), 1.0))
                .collect()
        }
        Family::Notched => {
            // Teeth and slots across the top, slots 90 % deep.
            let teeth = 2 + (rng.unit() * 6.0) as usize;
            let (w, h) = (size, 0.8 * size);
            let pitch = w / (2 * teeth - 1) as f64;
            let depth = 0.9 * h;
            let mut points = vec![Point::new(0.0, 0.0), Point::new(w, 0.0)];
            for k in (0..2 * teeth - 1).rev() {
                let (x0, x1) = (k as f64 * pitch, (k + 1) as f64 * pitch);
                let top = if k % 2 == 0 { h } else { h - depth };
                points.push(Point::new(x1, top));
                points.push(Point::new(x0, top));
            }
            points.dedup();
            points
        }
    }
}

/// A point inside `pane`'s outline drawn from `rng` (rejection sampling in
/// its box; the centre of the box if none is found).
fn inside(pane: &Pane, rng: &mut Random) -> Option<Point> {
    (0..200)
        .map(|_| Point::new(rng.unit() * pane.width, rng.unit() * pane.height))
        .find(|&p| pane.contains(p))
}

fn glass() -> impl Strategy<Value = Glass> {
    prop_oneof![
        Just(Glass::Annealed),
        Just(Glass::Tempered),
        Just(Glass::Laminated)
    ]
}

proptest! {
    #![proptest_config(config(36))]

    #[test]
    fn shaped_panes_break_validly_strike_after_strike(
        family in family(),
        glass in glass(),
        size in 0.2f64..=1.5,
        seed in any::<u64>(),
        velocities in proptest::collection::vec(12.0f64..=90.0, 1..=3),
        knock in any::<bool>(),
    ) {
        // Tempered dicing fills the whole pane: keep it small.
        let size = if glass == Glass::Tempered { size.min(0.4) } else { size };
        let thickness = if glass == Glass::Tempered { 0.008 } else { 0.006 };
        let pane = Pane::with_outline(&polygon(family, size, seed), thickness)
            .unwrap_or_else(|e| panic!("{family:?} {seed}: {e}"))
            .with_glass(glass);
        prop_assert!(pane.outline().is_some());
        let model = Model::splitter_2004();
        let mut fracture = Fracture::new(&pane, &model).unwrap();
        let mut rng = Random::new(seed ^ 0x9e37);
        let corners = pane.outline().unwrap().points().to_vec();
        for (k, &v) in velocities.iter().enumerate() {
            // A quarter of the first strikes land exactly on a frame vertex
            // (cracks must leave it into the glass only).
            let on_corner = (k == 0 && seed % 4 == 0).then(|| corners[(seed / 4) as usize % corners.len()]);
            let Some(at) = on_corner.or_else(|| inside(&pane, &mut rng)) else { break };
            fracture.strike(&Strike::new(at, v, seed.wrapping_add(k as u64))).unwrap();
            if let Err(e) = fracture.validate() {
                panic!("{family:?} {glass} size {size} seed {seed} strike {k} at {at:?}: {e}");
            }
            if knock {
                fracture.knock_out_loose();
            }
            let outline = pane.outline().unwrap();
            for [a, b] in fracture.cracks() {
                let m = (a + b) * 0.5;
                let tol = 1e-6 * pane.width.hypot(pane.height);
                let near = |p: Point| outline.contains(p)
                    || outline.points().iter().any(|&q| q.distance(p) < tol)
                    || (0..outline.points().len()).any(|i| {
                        let n = outline.points().len();
                        let (u, w) = (outline.points()[i], outline.points()[(i + 1) % n]);
                        let t = ((p - u).dot(w - u) / (w - u).dot(w - u)).clamp(0.0, 1.0);
                        (u + (w - u) * t).distance(p) < tol
                    });
                prop_assert!(near(m), "crack middle {m:?} off the outline");
            }
            let contact: f64 = fracture
                .fragments()
                .iter()
                .chain(fracture.fallen())
                .map(|f| f.frame_contact)
                .sum();
            let perimeter = pane.perimeter();
            prop_assert!((contact - perimeter).abs() <= 1e-9 * perimeter,
                "frame contact {contact} against perimeter {perimeter}");
        }
    }
}

proptest! {
    #![proptest_config(config(400))]

    /// Arbitrary point lists on a coarse grid (so that collinear points,
    /// touching edges, duplicates and crossings are common): the outline
    /// is accepted or refused with an error, never a panic; an accepted
    /// one is simple, which the arrangement's own check (no two edges
    /// cross, no vertex inside an edge) confirms independently after a
    /// strike on one of its vertices and one inside.
    #[test]
    fn any_point_list_is_a_valid_outline_or_a_named_error(
        cells in proptest::collection::vec((0u8..5, 0u8..5), 0..12),
        seed in any::<u64>(),
    ) {
        let points: Vec<Point> = cells
            .iter()
            .map(|&(x, y)| Point::new(0.25 * x as f64, 0.25 * y as f64))
            .collect();
        let pane = match Pane::with_outline(&points, 0.006) {
            Ok(pane) => pane,
            Err(e) => {
                prop_assert!(!e.to_string().is_empty());
                return Ok(());
            }
        };
        let model = Model::splitter_2004();
        let mut fracture = Fracture::new(&pane, &model).unwrap();
        fracture.validate().unwrap();
        let frame = pane.frame();
        let mut rng = Random::new(seed);
        let corner = frame[(seed % frame.len() as u64) as usize];
        let spots = [Some(corner), inside(&pane, &mut rng)];
        for (k, at) in spots.into_iter().flatten().enumerate() {
            fracture.strike(&Strike::new(at, 40.0, seed.wrapping_add(k as u64))).unwrap();
            if let Err(e) = fracture.validate() {
                panic!("{points:?} strike {k} at {at:?}: {e}");
            }
        }
    }
}
