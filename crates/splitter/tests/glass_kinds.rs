//! Tempered and laminated glass: how they break, against the model's
//! stated rules and the standards they follow.

use splitter::{Fracture, Fragment, Glass, Hit, Model, Pane, Point, Strike};

fn tempered() -> Pane {
    Pane::default().with_glass(Glass::Tempered)
}

/// EN 12150's count in the square `[x, x + side] × [y, y + side]`: a piece
/// wholly inside counts one, a piece crossing the square's edge a half.
fn en12150_count<'a>(pieces: impl Iterator<Item = &'a Fragment>, x: f64, y: f64, side: f64) -> f64 {
    let inside = |p: &Point| p.x >= x && p.x <= x + side && p.y >= y && p.y <= y + side;
    pieces
        .map(|f| {
            let n = f.outer.iter().filter(|p| inside(p)).count();
            if n == f.outer.len() {
                1.0
            } else if n > 0 {
                0.5
            } else {
                0.0
            }
        })
        .sum()
}

/// The fewest pieces in any 50 × 50 mm square on a 10 mm lattice of
/// positions, away from the edges and the impact as EN 12150 asks (100 mm
/// from the edges, 100 mm from the impact).
fn fewest_in_a_square(fracture: &Fracture, impact: Point) -> f64 {
    let pane = fracture.pane();
    let side = 0.05;
    let step = 0.01;
    // Pieces by the 10 mm cell of their first corner (pieces are far
    // smaller than a cell, so a square's pieces lie in the cells it
    // covers and one ring around them).
    let cell = |p: &Point| ((p.x / step).floor() as i64, (p.y / step).floor() as i64);
    let mut buckets: std::collections::HashMap<(i64, i64), Vec<&Fragment>> = Default::default();
    for f in fracture.fragments().iter().chain(fracture.fallen()) {
        buckets.entry(cell(&f.outer[0])).or_default().push(f);
    }
    let mut fewest = f64::INFINITY;
    let cells = (side / step).round() as i64;
    let mut x = 0.1;
    while x + side <= pane.width - 0.1 {
        let mut y = 0.1;
        while y + side <= pane.height - 0.1 {
            let centre = Point::new(x + side / 2.0, y + side / 2.0);
            if centre.distance(impact) > 0.1 + side {
                let (i0, j0) = cell(&Point::new(x, y));
                let near = (i0 - 1..=i0 + cells + 1)
                    .flat_map(|i| (j0 - 1..=j0 + cells + 1).map(move |j| (i, j)))
                    .filter_map(|k| buckets.get(&k))
                    .flatten()
                    .copied();
                fewest = fewest.min(en12150_count(near, x, y, side));
            }
            y += step;
        }
        x += step;
    }
    fewest
}

#[test]
fn tempered_glass_dices_into_at_least_40_pieces_in_any_50_mm_square() {
    let pane = tempered();
    for (seed, at) in [(1, pane.center()), (2, Point::new(0.3, 1.0))] {
        let fracture =
            Fracture::of(&pane, &Strike::new(at, 100.0, seed), &Model::default()).unwrap();
        assert!(fracture.strikes()[0].broke);
        fracture.validate().unwrap();
        assert!(
            fracture.fragments().iter().all(|f| f.loose),
            "every piece is loose"
        );
        let fewest = fewest_in_a_square(&fracture, at);
        assert!(fewest >= 40.0, "a 50 mm square holds only {fewest} pieces");
    }
}

#[test]
fn tempered_pieces_are_smaller_near_where_it_broke() {
    let pane = tempered();
    let at = Point::new(0.8, 0.6);
    let fracture = Fracture::of(&pane, &Strike::new(at, 100.0, 3), &Model::default()).unwrap();
    let mean_area = |near: bool| {
        let pieces: Vec<f64> = fracture
            .fragments()
            .iter()
            .filter(|f| (f.outer[0].distance(at) < 0.04) == near)
            .map(|f| f.area)
            .collect();
        pieces.iter().sum::<f64>() / pieces.len() as f64
    };
    let (near, far) = (mean_area(true), mean_area(false));
    // Pieces at the origin are dice_centre_scale (0.4) times the size, so
    // about 0.16 times the area; within 4 cm the warp has not yet let go.
    assert!(near < 0.5 * far, "near {near} m², far {far} m²");
    // Far away, a piece is about dice_size² (7.5 mm squared).
    let s = Model::default().dice_size * pane.thickness;
    assert!(
        (far / (s * s) - 1.0).abs() < 0.15,
        "far pieces {far} m² for s = {s} m"
    );
}

#[test]
fn tempered_glass_is_four_and_a_half_times_as_strong() {
    // The same seed draws the same Weibull strength: the tempered limit is
    // exactly the annealed one times tempered_strength.
    let model = Model::default();
    let at = Point::new(0.5, 0.9);
    for seed in 0..200 {
        let limit = |glass| {
            let pane = Pane::default().with_glass(glass);
            let f = Fracture::of(&pane, &Strike::new(at, 1.0, seed), &model).unwrap();
            f.strikes()[0].decision.unwrap().limit
        };
        let (annealed, tempered) = (limit(Glass::Annealed), limit(Glass::Tempered));
        assert!((tempered - model.tempered_strength * annealed).abs() <= 1e-12 * tempered);
    }
    assert!((4.0..=5.0).contains(&model.tempered_strength));
}

#[test]
fn a_strike_on_diced_glass_knocks_out_a_piece_or_misses() {
    let pane = tempered();
    let mut fracture = Fracture::of(
        &pane,
        &Strike::new(pane.center(), 100.0, 4),
        &Model::default(),
    )
    .unwrap();
    let at = Point::new(1.0, 1.1);
    let first = fracture.strike(&Strike::new(at, 5.0, 5)).unwrap().hit;
    assert!(matches!(first, Hit::Loose { .. }), "{first:?}");
    let again = fracture.strike(&Strike::new(at, 5.0, 6)).unwrap().hit;
    assert_eq!(again, Hit::Hole);
    assert_eq!(fracture.fallen().len(), 1);
}

fn laminated() -> Pane {
    Pane::default().with_glass(Glass::Laminated)
}

#[test]
fn laminated_glass_loses_no_piece_below_its_punch_through_speed() {
    let model = Model::default();
    let pane = laminated();
    let mut broke = 0;
    for seed in 0..60u64 {
        let mut fracture = Fracture::new(&pane, &model).unwrap();
        // Up to four hits each, anywhere, all below the punch velocity.
        for k in 0..4 {
            let t = (seed * 4 + k) as f64;
            let at = Point::new(
                0.1 + 1.2 * ((t * 0.618) % 1.0),
                0.1 + 1.2 * ((t * 0.382) % 1.0),
            );
            let v = 10.0 + (model.punch_velocity - 10.0) * ((t * 0.7123) % 1.0);
            assert!(v < model.punch_velocity);
            let outcome = fracture.strike(&Strike::new(at, v, seed * 10 + k)).unwrap();
            broke += outcome.broke as usize;
            fracture.validate().unwrap();
            assert!(
                fracture.fragments().iter().all(|f| !f.loose),
                "a piece came loose"
            );
            assert!(fracture.fallen().is_empty());
        }
    }
    assert!(broke > 100, "only {broke} of 240 hits broke the glass");
}

#[test]
fn a_hard_hit_punches_a_hole_the_size_of_the_projectile() {
    let model = Model::default();
    let pane = laminated();
    let at = Point::new(0.6, 0.8);
    for seed in 0..10 {
        let fracture = Fracture::of(&pane, &Strike::new(at, 35.0, seed), &model).unwrap();
        fracture.validate().unwrap();
        let loose: Vec<&Fragment> = fracture.fragments().iter().filter(|f| f.loose).collect();
        assert!(!loose.is_empty(), "seed {seed}: no hole");
        let r = model.projectile_radius;
        let tolerance = 1e-6;
        for f in &loose {
            for p in &f.outer {
                assert!(
                    p.distance(at) <= r + tolerance,
                    "seed {seed}: a loose piece reaches {p:?}"
                );
            }
        }
        // The hole is the inscribed 16-gon: 16/(2π)·sin(2π/16) of the disc.
        let hole: f64 = loose.iter().map(|f| f.area).sum();
        let polygon = 0.5 * 16.0 * r * r * (2.0 * std::f64::consts::PI / 16.0).sin();
        assert!(
            (hole - polygon).abs() < 1e-9,
            "seed {seed}: hole {hole} m², polygon {polygon} m²"
        );
    }
}

#[test]
fn laminated_rings_are_denser_than_annealed() {
    let model = Model::default();
    let (mut annealed, mut laminated_cracks) = (0, 0);
    for seed in 0..20 {
        let strike = Strike::new(Point::new(0.7, 0.7), 25.0, seed);
        annealed += Fracture::of(&Pane::default(), &strike, &model)
            .unwrap()
            .fragments()
            .len();
        laminated_cracks += Fracture::of(&laminated(), &strike, &model)
            .unwrap()
            .fragments()
            .len();
    }
    assert!(
        laminated_cracks as f64 > 1.3 * annealed as f64,
        "laminated {laminated_cracks} pieces vs annealed {annealed}"
    );
}

/// True when `p` is inside the ring (crossing count; `p` never on it here).
fn inside(ring: &[Point], p: Point) -> bool {
    let mut odd = false;
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            odd = !odd;
        }
    }
    odd
}

/// The punched 16-gon around `at` (away from the frame).
fn disc(at: Point, r: f64) -> Vec<Point> {
    (0..16)
        .map(|k| at + Point::from_angle(2.0 * std::f64::consts::PI * k as f64 / 16.0) * r)
        .collect()
}

#[test]
fn a_second_punch_beside_an_old_hole_enlarges_it() {
    let model = Model::default();
    let r = model.projectile_radius;
    let first = Point::new(0.6, 0.8);
    // Just outside the first 16-gon (its inradius is r·cos(π/16) ≈ 0.98 r),
    // so the second disc covers about half of the old hole.
    let second = Point::new(0.6 + 1.2 * r, 0.8 + 0.3 * r);
    for seed in 0..6 {
        let mut f = Fracture::new(&laminated(), &model).unwrap();
        f.strike(&Strike::new(first, 35.0, seed)).unwrap();
        f.knock_out_loose();
        f.validate().unwrap();
        let old_hole: f64 = f.fallen().iter().map(|p| p.area).sum();
        let before = f.fragments().to_vec();

        let outcome = f.strike(&Strike::new(second, 35.0, seed + 100)).unwrap();
        let Hit::Glass { fragment: struck } = outcome.hit else {
            panic!("seed {seed}: {:?}", outcome.hit)
        };
        assert!(outcome.broke, "seed {seed}");
        f.validate().unwrap();
        // Pieces away from the second hit keep their ids and areas.
        for old in before.iter().filter(|p| p.id != struck) {
            let mut outline = old.outer.iter().chain(old.holes.iter().flatten());
            if outline.all(|p| p.distance(second) > r + 1e-3) {
                let now = f.fragments().iter().find(|n| n.id == old.id);
                assert!(now.is_some_and(|n| (n.area - old.area).abs() < 1e-12));
            }
        }
        f.knock_out_loose();
        f.validate().unwrap();
        let hole: f64 = f.fallen().iter().map(|p| p.area).sum();
        assert!(hole > 1.3 * old_hole, "seed {seed}: {old_hole} → {hole} m²");
        assert!(hole < 2.0 * old_hole, "seed {seed}: {old_hole} → {hole} m²");

        // The hole is the union of the two 16-gons: sample a grid around
        // them (points within 0.1 mm of an outline skipped).
        let (one, two) = (disc(first, r), disc(second, r));
        let on_outline = |p: Point| {
            [&one, &two].iter().any(|ring| {
                (0..16).any(|i| {
                    let (a, b) = (ring[i], ring[(i + 1) % 16]);
                    let ab = b - a;
                    let t = ((p - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
                    (a + ab * t).distance(p) < 1e-4
                })
            })
        };
        for i in 0..60 {
            for j in 0..50 {
                let p = Point::new(
                    first.x - 1.2 * r + i as f64 * 0.0021,
                    first.y - 1.2 * r + j as f64 * 0.0021,
                );
                if on_outline(p) {
                    continue;
                }
                let expected = inside(&one, p) || inside(&two, p);
                let fell = f
                    .fallen()
                    .iter()
                    .any(|x| inside(&x.outer, p) && !x.holes.iter().any(|h| inside(h, p)));
                assert_eq!(fell, expected, "seed {seed}: {p:?}");
            }
        }
    }
}

#[test]
fn a_punch_inside_an_old_hole_is_a_miss() {
    let model = Model::default();
    let at = Point::new(0.6, 0.8);
    let mut f = Fracture::new(&laminated(), &model).unwrap();
    f.strike(&Strike::new(at, 35.0, 3)).unwrap();
    f.knock_out_loose();
    let (fragments, fallen) = (f.fragments().to_vec(), f.fallen().len());
    for (k, dx) in [0.0, 0.01, -0.02].into_iter().enumerate() {
        let strike = Strike::new(Point::new(at.x + dx, at.y), 40.0, k as u64);
        let outcome = f.strike(&strike).unwrap();
        assert_eq!(outcome.hit, Hit::Hole);
        assert!(!outcome.broke);
        assert_eq!(f.fragments(), &fragments[..]);
        assert_eq!(f.fallen().len(), fallen);
        f.validate().unwrap();
    }
}
