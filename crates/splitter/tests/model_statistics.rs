//! Statistical tests of the fracture model, with fixed seeds.
//!
//! Every expected value here is derived from the model's definition
//! (`Model::splitter_2004()` and the formulas documented on `Model`,
//! `CrackPlan` and `break_limit`), never copied from an observed run. Bands
//! are generous (±4σ for binomial counts) so that a correct model passes
//! with any seeds, yet a wrong formula (a different modulus, a missing
//! `Γ` factor, the frame weakening in one axis only, …) fails.

use splitter::{break_limit, CrackPlan, Fracture, Model, Pane, Point, Random, Strike};
use std::f64::consts::PI;

// --------------------------------------------------------------------------
// The Weibull strength.

/// Γ(x) for x > 0: shifted up by the recurrence Γ(z + 1) = z·Γ(z) until
/// z ≥ 16, then Stirling's series for ln Γ(z) to the z⁻⁷ term (the next term,
/// 1/(1188·z⁹), is below 1e-14 there). Relative error about 1e-14.
fn gamma(x: f64) -> f64 {
    assert!(x > 0.0);
    let (mut z, mut product) = (x, 1.0);
    while z < 16.0 {
        product *= z;
        z += 1.0;
    }
    let ln_gamma = (z - 0.5) * z.ln() - z + 0.5 * (2.0 * PI).ln() + 1.0 / (12.0 * z)
        - 1.0 / (360.0 * z.powi(3))
        + 1.0 / (1260.0 * z.powi(5))
        - 1.0 / (1680.0 * z.powi(7));
    ln_gamma.exp() / product
}

/// Γ(1 + 1/6) = Γ(7/6) = Γ(1/6)/6 = 5.566316001780235…/6 = 0.92771933363…
/// (a Weibull variable of modulus m and scale λ has mean λ·Γ(1 + 1/m), so a
/// mean-one multiplier of modulus 6 has scale 1/Γ(7/6)).
const GAMMA_7_6: f64 = 0.927_719_333_630_039_4;

#[test]
fn gamma_matches_known_values() {
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    assert!(close(gamma(1.0), 1.0));
    assert!(close(gamma(2.0), 1.0));
    assert!(close(gamma(5.0), 24.0));
    assert!(close(gamma(0.5), PI.sqrt()));
    assert!(close(gamma(1.5), 0.5 * PI.sqrt()));
    assert!(close(gamma(7.0 / 6.0), GAMMA_7_6));
    assert!(close(gamma(1.0 / 6.0) / 6.0, GAMMA_7_6));
}

/// The probability that `v` m/s breaks the pane `distance` units from its
/// centre: the limit is `break_velocity·s − frame_weakening·distance` with
/// `P(s < x) = 1 − exp(−(x·Γ(1 + 1/m))^m)`, so the pane breaks when
/// `s < (v + frame_weakening·distance) / break_velocity`.
fn p_break(model: &Model, v: f64, distance: f64) -> f64 {
    let m = model.weibull_modulus;
    let x = (v + model.frame_weakening * distance) / model.break_velocity;
    1.0 - (-(x * gamma(1.0 + 1.0 / m)).powf(m)).exp()
}

/// Asserts that `k` successes in `n` trials fit probability `p` within ±4σ.
fn assert_binomial(what: &str, k: usize, n: usize, p: f64) {
    let mean = n as f64 * p;
    let sigma = (n as f64 * p * (1.0 - p)).sqrt();
    assert!(
        (k as f64 - mean).abs() <= 4.0 * sigma,
        "{what}: {k} of {n}, expected {mean:.1} ± {:.1} (4σ, p = {p:.4})",
        4.0 * sigma
    );
}

const SEEDS: u64 = 2000;

#[test]
fn break_rate_at_the_centre_follows_the_weibull_strength() {
    let model = Model::splitter_2004();
    assert_eq!((model.weibull_modulus, model.break_velocity), (6.0, 10.0));
    assert!((gamma(1.0 + 1.0 / model.weibull_modulus) - GAMMA_7_6).abs() < 1e-12);
    let pane = Pane::default();
    let velocities = [7.0, 9.0, 10.0, 11.0, 13.0];
    // limits[seed]: the strength does not depend on the velocity.
    let mut limits = vec![f64::NAN; SEEDS as usize];
    let mut broke_before = vec![false; SEEDS as usize];
    for v in velocities {
        let mut broke = 0;
        for seed in 0..SEEDS {
            let f = Fracture::of(&pane, &Strike::new(pane.center(), v, seed), &model).unwrap();
            let outcome = &f.strikes()[0];
            let d = outcome.decision.unwrap();
            assert_eq!(d.energy, v - d.limit, "energy is velocity minus limit");
            assert_eq!(outcome.broke, d.energy > 0.0);
            let i = seed as usize;
            if limits[i].is_nan() {
                limits[i] = d.limit;
            }
            assert_eq!(
                d.limit, limits[i],
                "seed {seed}: the limit moved with velocity"
            );
            // A seed that broke at a lower velocity breaks at a higher one.
            assert!(!broke_before[i] || outcome.broke, "seed {seed} at {v} m/s");
            broke_before[i] = outcome.broke;
            broke += outcome.broke as usize;
        }
        // With m = 6: 7 m/s 0.072, 9 m/s 0.287, 10 m/s 0.471, 11 m/s 0.677,
        // 13 m/s 0.954.
        let p = 1.0 - (-(v * GAMMA_7_6 / 10.0).powi(6)).exp();
        assert!((p - p_break(&model, v, 0.0)).abs() < 1e-12);
        assert_binomial(&format!("breaks at {v} m/s"), broke, SEEDS as usize, p);
    }
}

#[test]
fn centre_limits_follow_the_weibull_distribution() {
    // Kolmogorov–Smirnov: the break limit at the centre is 10·s; its
    // empirical CDF over 2000 seeds must stay within D = 1.95/√n (the 0.1%
    // critical value) of F(L) = 1 − exp(−(L·Γ(7/6)/10)^6). A strike at
    // 0 m/s never breaks, so no cracks are grown.
    let model = Model::splitter_2004();
    let pane = Pane::default();
    let mut limits: Vec<f64> = (0..SEEDS)
        .map(|seed| {
            let f = Fracture::of(&pane, &Strike::new(pane.center(), 0.0, seed), &model).unwrap();
            assert!(!f.strikes()[0].broke);
            f.strikes()[0].decision.unwrap().limit
        })
        .collect();
    limits.sort_by(f64::total_cmp);
    let n = limits.len() as f64;
    let cdf = |l: f64| 1.0 - (-(l * GAMMA_7_6 / 10.0).powi(6)).exp();
    let d = limits
        .iter()
        .enumerate()
        .map(|(i, &l)| {
            let f = cdf(l);
            (f - i as f64 / n).abs().max(((i + 1) as f64 / n - f).abs())
        })
        .fold(0.0, f64::max);
    assert!(d < 1.95 / n.sqrt(), "KS distance {d}");
    let mean = limits.iter().sum::<f64>() / n;
    // The multiplier has mean 1 and standard deviation
    // sqrt(Γ(1 + 2/m)/Γ(1 + 1/m)² − 1) ≈ 0.1880 for m = 6.
    let sd = (gamma(1.0 + 2.0 / 6.0) / (GAMMA_7_6 * GAMMA_7_6) - 1.0).sqrt() * 10.0;
    assert!(
        (mean - 10.0).abs() < 4.0 * sd / n.sqrt(),
        "mean limit {mean}, sd {sd}"
    );
}

#[test]
fn the_frame_is_weaker_than_the_centre() {
    let model = Model::splitter_2004();
    let pane = Pane::default();
    let unit = model.unit_length(&pane);
    assert!((unit - 0.2).abs() < 1e-15);
    let centre = pane.center();
    let near_frame = Point::new(0.05, 0.7);
    // 0.65 m from the centre = 3.25 units: the limit drops by 3.25 m/s.
    let distance = near_frame.distance(centre) / unit;
    assert!((distance - 3.25).abs() < 1e-12);
    assert!((break_limit(&model, &pane, near_frame, 1.0) - 6.75).abs() < 1e-12);
    let v = 8.0;
    let (mut at_centre, mut at_frame) = (0, 0);
    for seed in 0..SEEDS {
        let c = Fracture::of(&pane, &Strike::new(centre, v, seed), &model).unwrap();
        let e = Fracture::of(&pane, &Strike::new(near_frame, v, seed), &model).unwrap();
        let (c, e) = (&c.strikes()[0], &e.strikes()[0]);
        // Same seed, same strength: the frame's limit is the centre's minus
        // 3.25 m/s (never below 0).
        let expected = (c.decision.unwrap().limit - 3.25).max(0.0);
        assert!(
            (e.decision.unwrap().limit - expected).abs() < 1e-12,
            "seed {seed}: frame limit {} vs centre {}",
            e.decision.unwrap().limit,
            c.decision.unwrap().limit
        );
        at_centre += c.broke as usize;
        at_frame += e.broke as usize;
    }
    // 8 m/s: P = 0.154 at the centre and 1 − exp(−(11.25·Γ(7/6)/10)^6)
    // = 0.725 near the frame.
    let (pc, pf) = (p_break(&model, v, 0.0), p_break(&model, v, distance));
    assert!(pf > pc + 0.5);
    assert_binomial("breaks at the centre", at_centre, SEEDS as usize, pc);
    assert_binomial("breaks near the frame", at_frame, SEEDS as usize, pf);
    assert!(at_frame > at_centre);
}

// --------------------------------------------------------------------------
// The crack plan.

/// `2·⌊E⌋` radials, at least 2 and at most 30 (default model).
fn expected_radials(energy: f64) -> usize {
    if energy <= 0.0 {
        0
    } else {
        2 * (energy.floor() as usize).clamp(1, 15)
    }
}

#[test]
fn radial_counts_follow_the_crack_energy() {
    let model = Model::splitter_2004();
    let pane = Pane::default();
    let mut seen = std::collections::BTreeSet::new();
    for v in [6.0, 8.0, 10.0, 12.0, 14.0, 17.0, 20.0, 26.0, 40.0, 120.0] {
        for seed in 0..24 {
            let f = Fracture::of(&pane, &Strike::new(pane.center(), v, seed), &model).unwrap();
            let o = &f.strikes()[0];
            assert_eq!(o.radials % 2, 0);
            assert_eq!(
                o.radials,
                expected_radials(o.decision.unwrap().energy),
                "{v} m/s seed {seed}: E = {}",
                o.decision.unwrap().energy
            );
            seen.insert(o.radials);
        }
    }
    // The sweep covered no break, the least pair, the middle and the cap.
    for n in [0, 2, 10, 20, 30] {
        assert!(seen.contains(&n), "no strike gave {n} radials: {seen:?}");
    }
}

/// Crack energies spread over every regime: a lone pair, bending only,
/// the ramp, all impact, far past the radial cap.
fn energies() -> impl Iterator<Item = f64> {
    (0..400)
        .map(|i| 0.05 + i as f64 * 0.25)
        .chain([150.0, 1990.0])
}

#[test]
fn plans_pair_their_radials_and_keep_them_apart() {
    let model = Model::splitter_2004();
    let gap = model.min_radial_gap_deg.to_radians();
    for (k, energy) in energies().enumerate() {
        for seed in 0..8 {
            let seed = seed + 8 * k as u64;
            let plan = CrackPlan::new(&model, energy, &mut Random::new(seed));
            let a: Vec<f64> = plan.radials.iter().map(|r| r.angle).collect();
            let n = a.len();
            assert_eq!(n, expected_radials(energy), "E = {energy}");
            assert!(a.iter().all(|&t| (0.0..2.0 * PI).contains(&t)));
            assert!(a.windows(2).all(|w| w[0] <= w[1]), "not sorted: {a:?}");
            // Every crack has its opposite.
            for &t in &a {
                let opposite = a.iter().any(|&u| {
                    let d = (u - t).rem_euclid(2.0 * PI);
                    (d - PI).abs() < 1e-12
                });
                assert!(opposite, "E = {energy} seed {seed}: {t} has no opposite");
            }
            // Sorted neighbours, round the circle, at least 12° apart.
            for i in 0..n {
                let d = (a[(i + 1) % n] - a[i]).rem_euclid(2.0 * PI);
                assert!(
                    d >= gap - 1e-9,
                    "E = {energy} seed {seed}: neighbours {}° apart",
                    d.to_degrees()
                );
            }
        }
    }
}

#[test]
fn radial_directions_are_isotropic() {
    // A lone pair (E in [0, 2)): its direction modulo 180° is uniform.
    // Chi-square over 12 bins, 11 degrees of freedom: 37.4 is the 0.01%
    // critical value.
    let model = Model::splitter_2004();
    let (n, bins) = (2400, 12);
    let mut counts = vec![0usize; bins];
    for seed in 0..n {
        let plan = CrackPlan::new(&model, 1.5, &mut Random::new(seed));
        assert_eq!(plan.radials.len(), 2);
        let t = plan.radials[0].angle.rem_euclid(PI);
        counts[((t / PI * bins as f64) as usize).min(bins - 1)] += 1;
    }
    let expected = n as f64 / bins as f64;
    let chi2: f64 = counts
        .iter()
        .map(|&c| (c as f64 - expected).powi(2) / expected)
        .sum();
    assert!(chi2 < 37.4, "chi-square {chi2}: {counts:?}");
}

/// The impact share of crack energy `E`: `(E − 5)/20` clamped to `[0, 1]`.
fn impact_share(model: &Model, energy: f64) -> f64 {
    ((energy - model.bending_only_energy) / model.impact_ramp).clamp(0.0, 1.0)
}

#[test]
fn plans_split_energy_and_place_rings_as_documented() {
    let model = Model::splitter_2004();
    let j = model.energy_jitter;
    for (k, energy) in energies().enumerate() {
        let plan = CrackPlan::new(&model, energy, &mut Random::new(1000 + k as u64));
        let n = plan.radials.len() as f64;
        let r = impact_share(&model, energy);
        let impact: f64 = plan.radials.iter().map(|c| c.impact_energy).sum();
        let bending: f64 = plan.radials.iter().map(|c| c.bending_energy).sum();
        // Each crack gets an equal share ± the jitter (clamped at 0).
        assert!((impact - energy * r).abs() <= n * j + 1e-9, "E = {energy}");
        assert!((bending - energy * (1.0 - r)).abs() <= n * j + 1e-9);
        for c in &plan.radials {
            assert!(c.impact_energy >= 0.0 && c.bending_energy >= 0.0);
            assert!(
                (c.impact_energy - energy * r / n).abs() <= j + 1e-12 || c.impact_energy == 0.0
            );
            // Rings: ⌊20e⌋ of them (at most 10), the first at 3/(20e) (at
            // most 2.5 units), each gap half the last: all within twice the
            // first.
            let kk = model.ring_factor * c.impact_energy;
            let count = (kk.floor().max(0.0) as usize).min(model.max_rings as usize);
            assert_eq!(c.rings.len(), count);
            if let Some(&first) = c.rings.first() {
                let expected_first = (model.ring_distance / kk).min(model.max_first_ring);
                assert!((first - expected_first).abs() <= 1e-12 * expected_first);
                assert!(c.rings.windows(2).all(|w| w[1] > w[0]));
                assert!(*c.rings.last().unwrap() < 2.0 * first);
            }
        }
    }
}

#[test]
fn no_bending_cracks_once_all_energy_is_impact() {
    // From E = bending_only_energy + impact_ramp = 25 all crack energy is
    // impact energy (the default pane reaches it at about 35 m/s).
    let model = Model::splitter_2004();
    assert_eq!(model.bending_only_energy + model.impact_ramp, 25.0);
    for (k, energy) in [25.0, 25.001, 27.5, 30.0, 40.0, 100.0, 1990.0]
        .iter()
        .enumerate()
    {
        for seed in 0..50 {
            let plan = CrackPlan::new(&model, *energy, &mut Random::new(seed + 50 * k as u64));
            assert!(
                plan.radials.iter().all(|r| r.bending_energy == 0.0),
                "E = {energy} seed {seed}"
            );
        }
    }
    // Half way up the ramp (E = 15) every crack bends: 7.5 of bending
    // energy over 30 cracks is 0.25 each, well above the 0.05 jitter.
    for seed in 0..50 {
        let plan = CrackPlan::new(&model, 15.0, &mut Random::new(seed));
        assert!(plan.radials.iter().all(|r| r.bending_energy > 0.2));
    }
}

// --------------------------------------------------------------------------
// Geometry against the plan.

/// The farthest crack vertex from `at`, metres.
fn reach(f: &Fracture, at: Point) -> f64 {
    f.cracks()
        .flatten()
        .map(|p| p.distance(at))
        .fold(0.0, f64::max)
}

/// For crack energy `E ≥ 25` (no bending cracks): every crack lies within
/// the longest radial, which carries rings no farther than twice the
/// largest first ring, plus the overshoot (units). With `n` radials each
/// crack's impact energy is at least `E/n − jitter`, so the first ring is at
/// most `3/(20·(E/n − jitter))`.
fn web_bound_units(model: &Model, energy: f64) -> f64 {
    let n = expected_radials(energy) as f64;
    let e_min = energy * impact_share(model, energy) / n - model.energy_jitter;
    let k_min = model.ring_factor * e_min;
    assert!(k_min >= 1.0, "E = {energy}: every radial has rings");
    let first_max = (model.ring_distance / k_min).min(model.max_first_ring);
    (2.0 * first_max + model.radial_overshoot).max(model.step_length)
}

#[test]
fn hard_hits_stay_in_a_small_web_soft_hits_reach_far() {
    let model = Model::splitter_2004();
    let pane = Pane::default();
    let unit = model.unit_length(&pane);
    let centre = pane.center();
    let slack = 1e-9;
    let mut hard_bound: f64 = 0.0;
    let mut hard = 0;
    for seed in 0..30 {
        let f = Fracture::of(&pane, &Strike::new(centre, 40.0, seed), &model).unwrap();
        let o = &f.strikes()[0];
        let energy = o.decision.unwrap().energy;
        if energy < 25.0 {
            // Only a multiplier above 1.5 does this: P ≈ 7e-4 per seed.
            continue;
        }
        hard += 1;
        let bound = web_bound_units(&model, energy) * unit;
        hard_bound = hard_bound.max(bound);
        let r = reach(&f, centre);
        assert!(
            r <= bound + slack,
            "40 m/s seed {seed}: reach {r} m > {bound} m"
        );
        assert!(r > 0.0);
    }
    assert!(hard >= 25);
    // At E = 25 (the largest 40 m/s web) the bound is about 0.39 units.
    assert!(hard_bound < 0.4 * unit);

    // At 20 m/s (E ≈ 10 for a mean pane): a quarter of the energy is
    // impact, 0.125 per radial over 20 radials, so 2 rings, the first at
    // 3/2.5 = 1.2 units and the radial 1.8 units long; three quarters bend,
    // 0.375 per crack, 15 steps of 0.2 units. Demand, on average, at least
    // one unit (well below the ≈ 1.8 expected) and each strike past the
    // hard web.
    let mut total = 0.0;
    let soft = 30;
    for seed in 0..soft {
        let f = Fracture::of(&pane, &Strike::new(centre, 20.0, seed), &model).unwrap();
        if !f.strikes()[0].broke {
            continue;
        }
        let r = reach(&f, centre);
        assert!(r > hard_bound, "20 m/s seed {seed}: reach {r} m");
        total += r;
    }
    let mean = total / soft as f64;
    assert!(mean > 1.0 * unit, "mean reach at 20 m/s {mean} m");
    assert!(mean > 3.0 * hard_bound);
}

/// The crack plan a strike made: the strike's stream first draws the
/// strength multiplier (one number), then the plan. This mirrors
/// `Fracture::strike`; if that order changes, the check on the radial
/// count below says so.
fn plan_of(model: &Model, seed: u64, energy: f64) -> CrackPlan {
    let mut rng = Random::new(seed);
    rng.unit();
    CrackPlan::new(model, energy, &mut rng)
}

#[test]
fn harder_hits_make_a_smaller_central_web() {
    let model = Model::splitter_2004();
    let pane = Pane::default();
    let unit = model.unit_length(&pane);
    let centre = pane.center();
    let tol = 1e-9;
    let seeds = 40;
    let mut mean_outer = Vec::new();
    for v in [30.0, 40.0] {
        let mut sum = 0.0;
        for seed in 0..seeds {
            let f = Fracture::of(&pane, &Strike::new(centre, v, seed), &model).unwrap();
            let o = &f.strikes()[0];
            let energy = o.decision.unwrap().energy;
            let plan = plan_of(&model, seed, energy);
            assert_eq!(
                plan.radials.len(),
                o.radials,
                "the plan could not be reproduced: has the strike's random stream changed?"
            );
            // Every ring vertex is in the arrangement where the plan puts it
            // (nothing stops a radial this close to the centre).
            let vertices = f.arrangement().vertices();
            let mut outer: f64 = 0.0;
            for r in &plan.radials {
                let dir = Point::new(r.angle.cos(), r.angle.sin());
                for &d in &r.rings {
                    let p = centre + dir * (d * unit);
                    let found = vertices.iter().any(|q| q.distance(p) < tol);
                    assert!(found, "{v} m/s seed {seed}: no ring vertex at {p:?}");
                    outer = outer.max(d);
                }
            }
            // Analytically: 30 radials, 10 rings each (k = 20·e ≥ 10), the
            // outermost at first·(2 − 2⁻⁹) with first = 3/(20·e) and e the
            // smallest impact energy, within the jitter of E·r/30.
            let n = o.radials as f64;
            let e = energy * impact_share(&model, energy) / n;
            let j = model.energy_jitter;
            let outermost = |e: f64| 3.0 / (20.0 * e) * (2.0 - 0.5f64.powi(9));
            assert!(
                outer <= outermost(e - j) + 1e-12 && outer >= outermost(e + j) - 1e-12,
                "{v} m/s seed {seed}: outermost ring {outer}, E = {energy}"
            );
            sum += outer;
        }
        mean_outer.push(sum / seeds as f64);
    }
    // For a mean pane: 30 m/s → E = 20, e = 0.5, outermost ≈ 0.6–0.67
    // units; 40 m/s → E = 30, e = 1, outermost ≈ 0.29–0.32 units. Demand
    // at least 1.5× (about 2× expected).
    let (at30, at40) = (mean_outer[0], mean_outer[1]);
    assert!(
        at30 > 1.5 * at40,
        "mean outermost ring: {at30} at 30 m/s, {at40} at 40 m/s"
    );

    // At 40 m/s (no bending) the whole fracture is the web: its reach is
    // the plan's longest radial.
    for seed in 0..10 {
        let f = Fracture::of(&pane, &Strike::new(centre, 40.0, seed), &model).unwrap();
        let energy = f.strikes()[0].decision.unwrap().energy;
        if energy < 25.0 {
            continue;
        }
        let plan = plan_of(&model, seed, energy);
        let longest = (0..plan.radials.len())
            .map(|i| plan.radial_length(&model, i))
            .fold(0.0, f64::max)
            * unit;
        let r = reach(&f, centre);
        assert!(
            (r - longest).abs() < tol,
            "seed {seed}: reach {r}, longest radial {longest}"
        );
    }
}

#[test]
fn cracked_glass_breaks_at_the_lighter_limit_the_model_gives() {
    // A first strike cracks the pane into a few large held pieces; second
    // strikes on one of them break it when
    //   v > (break_velocity·s − frame_weakening·d) · cracked_strength · share^exponent,
    // with `share` the struck fragment's part of the pane's area.
    let model = Model::splitter_2004();
    let pane = Pane::default();
    let mut cracked = Fracture::new(&pane, &model).unwrap();
    let first = (0..)
        .map(|seed| Strike::new(pane.center(), 12.0, seed))
        .find(|s| {
            let f = Fracture::of(&pane, s, &model).unwrap();
            f.strikes()[0].broke && f.fragments().iter().filter(|f| !f.loose).count() >= 2
        })
        .unwrap();
    cracked.strike(&first).unwrap();
    let at = Point::new(0.3, 1.1);
    let target = cracked
        .fragments()
        .iter()
        .find(|f| f.outer.len() > 2 && !f.loose && contains(f, at))
        .expect("the second strike lands on held glass");
    let share = target.area / pane.area();
    let factor = model.cracked_strength * share.powf(model.cracked_size_exponent);
    assert!(
        factor < 0.5,
        "a cracked fragment keeps at most half the strength"
    );
    let distance = at.distance(pane.center()) / model.unit_length(&pane);
    for v in [1.0, 1.5, 2.0, 3.0] {
        let broke = (0..SEEDS)
            .filter(|&seed| {
                let mut f = cracked.clone();
                f.strike(&Strike::new(at, v, seed)).unwrap().broke
            })
            .count();
        // The limit is the intact limit times the factor, so the glass
        // breaks iff s < (v / factor + frame_weakening·d) / break_velocity.
        let p = p_break(&model, v / factor, distance);
        assert_binomial(
            &format!("{v} m/s on cracked glass"),
            broke,
            SEEDS as usize,
            p,
        );
        // The intact pane at the same point and speed breaks far less often.
        assert!(p > 2.0 * p_break(&model, v, distance) || p > 0.99);
    }
}

/// True when `p` is strictly inside `f`'s outer ring and no hole.
fn contains(f: &splitter::Fragment, p: Point) -> bool {
    let inside = |ring: &[Point]| {
        let mut odd = false;
        for i in 0..ring.len() {
            let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
            if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
                odd = !odd;
            }
        }
        odd
    };
    inside(&f.outer) && !f.holes.iter().any(|h| inside(h))
}
