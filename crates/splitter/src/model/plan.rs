//! The crack plan: how many radial cracks, their angles and energies, and
//! where their rings sit. Pure numbers, no geometry yet.

use super::Model;
use crate::rng::Random;
use core::f64::consts::PI;

/// One radial crack of the plan.
#[derive(Clone, Debug, PartialEq)]
pub struct RadialPlan {
    /// Direction, radians counter-clockwise from +x, in `[0, 2π)`.
    pub angle: f64,
    /// Impact energy of this crack (drives its rings).
    pub impact_energy: f64,
    /// Bending energy of this crack (drives its wandering tail).
    pub bending_energy: f64,
    /// Distances of its rings from the impact, units, increasing.
    pub rings: Vec<f64>,
}

/// Everything decided about a breaking strike before any crack is drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct CrackPlan {
    /// Radials sorted by angle (counter-clockwise); always an even count,
    /// every crack with its opposite.
    pub radials: Vec<RadialPlan>,
}

impl CrackPlan {
    /// Plans the cracks of a strike with crack energy `energy > 0`.
    pub fn new(model: &Model, energy: f64, rng: &mut Random) -> Self {
        let count = radial_count(model, energy);
        let angles = radial_angles(model, count, rng);
        let (impact_total, bending_total) = split_energy(model, energy);
        let mut radials: Vec<RadialPlan> = angles
            .into_iter()
            .map(|angle| {
                let impact_energy = jittered(impact_total / count as f64, model, rng);
                let bending_energy = jittered(bending_total / count as f64, model, rng);
                RadialPlan {
                    angle,
                    impact_energy,
                    bending_energy,
                    rings: ring_distances(model, impact_energy),
                }
            })
            .collect();
        radials.sort_by(|a, b| a.angle.total_cmp(&b.angle));
        CrackPlan { radials }
    }

    /// The straight length of radial `i`, units: far enough to carry its own
    /// rings and the rings arriving from its counter-clockwise neighbour,
    /// and at least one step.
    pub fn radial_length(&self, model: &Model, i: usize) -> f64 {
        let n = self.radials.len();
        let last = |r: &RadialPlan| r.rings.last().copied().unwrap_or(0.0);
        let carry = last(&self.radials[i]).max(last(&self.radials[(i + 1) % n]));
        (carry + model.radial_overshoot).max(model.step_length)
    }

    /// A good grid cell for this plan's cracks, units: two bending steps,
    /// or a third of the nearest ring distance where rings are denser.
    pub fn grid_cell(&self, model: &Model) -> f64 {
        let nearest_ring = self
            .radials
            .iter()
            .filter_map(|r| r.rings.first().copied())
            .fold(f64::INFINITY, f64::min);
        (2.0 * model.step_length).min(nearest_ring / 3.0)
    }

    /// True when rings of radial `i` join its clockwise neighbour: the two
    /// are at most `max_ring_gap_deg` apart.
    pub fn rings_join_clockwise(&self, model: &Model, i: usize) -> bool {
        let n = self.radials.len();
        let prev = &self.radials[(i + n - 1) % n];
        let gap = (self.radials[i].angle - prev.angle).rem_euclid(2.0 * PI);
        gap <= model.max_ring_gap_deg.to_radians() && n > 1
    }
}

/// Number of radial cracks: `2·⌊E·radials_per_energy⌋`, at least one pair
/// (a strike that breaks the glass makes at least one crack), at most
/// `max_radials`.
pub fn radial_count(model: &Model, energy: f64) -> usize {
    let pairs = (energy * model.radials_per_energy).floor().max(1.0);
    let max_pairs = (model.max_radials / 2).max(1) as f64;
    2 * pairs.min(max_pairs) as usize
}

/// `count` angles in `[0, 2π)`, in opposite pairs, neighbours at least
/// `min_radial_gap_deg` apart.
///
/// The half-circle directions are sampled uniformly among all spacings that
/// keep the gap: `count/2` points on a 180° circle with gaps `≥ g` are
/// `sorted(u_k) + k·g` for `u_k` uniform in the slack `180° − (count/2)·g`,
/// rotated by a uniform offset. Their opposites then keep the gap too.
pub fn radial_angles(model: &Model, count: usize, rng: &mut Random) -> Vec<f64> {
    let pairs = count / 2;
    let gap = model.min_radial_gap_deg.to_radians();
    let slack = (PI - pairs as f64 * gap).max(0.0);
    let mut offsets: Vec<f64> = (0..pairs).map(|_| rng.range(0.0, slack)).collect();
    offsets.sort_by(f64::total_cmp);
    let turn = rng.range(0.0, PI);
    let mut angles = Vec::with_capacity(count);
    for (k, u) in offsets.iter().enumerate() {
        let a = (turn + u + k as f64 * gap).rem_euclid(2.0 * PI);
        angles.push(a);
        angles.push((a + PI).rem_euclid(2.0 * PI));
    }
    angles
}

/// Splits crack energy `E` into (impact, bending) totals, linearly:
/// `r = (E − bending_only_energy) / impact_ramp` is the impact share.
pub fn split_energy(model: &Model, energy: f64) -> (f64, f64) {
    let r = ((energy - model.bending_only_energy) / model.impact_ramp).clamp(0.0, 1.0);
    (energy * r, energy * (1.0 - r))
}

fn jittered(per_crack: f64, model: &Model, rng: &mut Random) -> f64 {
    if per_crack <= 0.0 {
        // Keep the stream's length independent of the energy split.
        rng.unit();
        return 0.0;
    }
    let j = model.energy_jitter;
    (per_crack + rng.range(-j, j)).max(0.0)
}

/// Ring distances (units) of a radial with impact energy `e`:
/// `k = ring_factor·e`, `⌊k⌋` rings (at most `max_rings`), the first at
/// `ring_distance/k` (at most `max_first_ring`), then `d_j = d_{j−1} + d_1/2^j`.
pub fn ring_distances(model: &Model, e: f64) -> Vec<f64> {
    let k = model.ring_factor * e;
    let count = (k.floor().max(0.0) as u32).min(model.max_rings);
    if count == 0 {
        return Vec::new();
    }
    let first = (model.ring_distance / k).min(model.max_first_ring);
    let mut rings = Vec::with_capacity(count as usize);
    let mut d = first;
    rings.push(d);
    let mut step = first;
    for _ in 1..count {
        step *= 0.5;
        d += step;
        rings.push(d);
    }
    rings
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radial_count_follows_the_report() {
        let m = Model::splitter_2004();
        assert_eq!(radial_count(&m, 0.3), 2);
        assert_eq!(radial_count(&m, 3.7), 6);
        assert_eq!(radial_count(&m, 10.0), 20);
        assert_eq!(radial_count(&m, 200.0), 30);
    }

    #[test]
    fn energy_split_is_linear_between_5_and_25() {
        let m = Model::splitter_2004();
        assert_eq!(split_energy(&m, 4.0), (0.0, 4.0));
        let (i, b) = split_energy(&m, 15.0);
        assert!((i - 7.5).abs() < 1e-12 && (b - 7.5).abs() < 1e-12);
        assert_eq!(split_energy(&m, 30.0), (30.0, 0.0));
    }

    #[test]
    fn rings_come_closer_each_time() {
        let m = Model::splitter_2004();
        let rings = ring_distances(&m, 0.26);
        assert_eq!(rings.len(), 5);
        assert!((rings[0] - 3.0 / 5.2).abs() < 1e-12);
        for w in rings.windows(3) {
            assert!(w[2] - w[1] < w[1] - w[0]);
        }
        assert!(ring_distances(&m, 0.04).is_empty());
        assert_eq!(ring_distances(&m, 5.0).len(), 10);
    }

    #[test]
    fn angles_are_paired_and_spaced() {
        let m = Model::splitter_2004();
        for seed in 0..200 {
            let mut rng = Random::new(seed);
            for count in [2, 8, 20, 30] {
                let mut a = radial_angles(&m, count, &mut rng);
                assert_eq!(a.len(), count);
                a.sort_by(f64::total_cmp);
                for i in 0..count {
                    let gap = (a[(i + 1) % count] - a[i]).rem_euclid(2.0 * PI);
                    assert!(gap >= 12f64.to_radians() - 1e-9, "gap {gap}");
                }
            }
        }
    }
}
