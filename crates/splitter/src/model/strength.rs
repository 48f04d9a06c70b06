//! Will the glass break? Weibull strength, weaker towards the frame.

use super::Model;
use crate::geometry::Point;
use crate::glass::Glass;
use crate::pane::Pane;
use crate::rng::Random;

/// The outcome of the break decision for one strike.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BreakDecision {
    /// The velocity this strike had to exceed, m/s.
    pub limit: f64,
    /// Crack energy `E = velocity − limit` (m/s); the pane breaks when `> 0`.
    pub energy: f64,
}

impl BreakDecision {
    /// True when the strike breaks the pane.
    pub fn broke(&self) -> bool {
        self.energy > 0.0
    }
}

/// The break limit (m/s) at `at` for a pane whose strength multiplier at the
/// centre is `strength` (mean 1): the centre's limit minus
/// `frame_weakening` per unit of distance from the centre, never below 0.
///
/// Distance towards the frame is measured, for every outline, as the
/// straight distance from the centre of the pane's bounding box
/// ([`Pane::center`]), in units of [`Model::unit_length`] (which uses the
/// box too). For a rectangle that is the engine's measure before outlines,
/// bit for bit; for a circle, an ellipse or a rounded rectangle the box's
/// centre is the shape's; on a strongly concave outline it may lie off the
/// glass, and the weakening still grows with the distance from it.
/// Why not the distance to the nearest frame edge: on a rectangle it is
/// a different function (corners weaker than the middle of a side), so it
/// could not give today's limits.
pub fn break_limit(model: &Model, pane: &Pane, at: Point, strength: f64) -> f64 {
    let distance_units = at.distance(pane.center()) / model.unit_length(pane);
    (model.break_velocity * strength - model.frame_weakening * distance_units).max(0.0)
}

/// Draws a Weibull strength multiplier with modulus `m`, scaled to mean 1.
///
/// `P(multiplier < s) = 1 − exp(−(s·Γ(1 + 1/m))^m)`.
pub(crate) fn weibull_multiplier(m: f64, rng: &mut Random) -> f64 {
    let u = rng.unit();
    let scale = 1.0 / libm::tgamma(1.0 + 1.0 / m);
    scale * libm::pow(-libm::log1p(-u), 1.0 / m)
}

/// The share of the intact break limit that glass keeps: 1 while the pane
/// is intact; once cracked, [`Model::cracked_strength`] times the struck
/// fragment's share of the pane's area to the power
/// [`Model::cracked_size_exponent`].
pub fn strength_left(model: &Model, cracked: Option<f64>) -> f64 {
    match cracked {
        None => 1.0,
        Some(share) => {
            let share = share.clamp(0.0, 1.0);
            model.cracked_strength * libm::pow(share, model.cracked_size_exponent)
        }
    }
}

/// Decides whether `velocity` (m/s) at `at` breaks the glass (tempered
/// glass is [`Model::tempered_strength`] times as strong). `cracked`:
/// `None` for an intact pane, else the struck fragment's share of the
/// pane's area.
pub(crate) fn decide(
    model: &Model,
    pane: &Pane,
    at: Point,
    velocity: f64,
    cracked: Option<f64>,
    rng: &mut Random,
) -> BreakDecision {
    let strength = weibull_multiplier(model.weibull_modulus, rng);
    let kind = match pane.glass {
        Glass::Tempered => model.tempered_strength,
        Glass::Annealed | Glass::Laminated => 1.0,
    };
    let limit = break_limit(model, pane, at, strength) * kind * strength_left(model, cracked);
    BreakDecision {
        limit,
        energy: velocity - limit,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weibull_multiplier_has_mean_one_and_the_right_spread() {
        let mut rng = Random::new(3);
        let n = 200_000;
        let draws: Vec<f64> = (0..n).map(|_| weibull_multiplier(6.0, &mut rng)).collect();
        let mean = draws.iter().sum::<f64>() / n as f64;
        assert!((mean - 1.0).abs() < 0.005, "mean {mean}");
        // Quantiles of Weibull(m = 6) scaled to mean 1:
        // q(P) = (−ln(1 − P))^(1/6) / Γ(7/6). The report's 20-step table
        // runs from 0.55 (lowest 5%) to 1.30 (highest 5%).
        let mut sorted = draws;
        sorted.sort_by(f64::total_cmp);
        let q = |p: f64| sorted[(p * n as f64) as usize];
        let gamma = libm::tgamma(7.0 / 6.0);
        let expected = |p: f64| libm::pow(-libm::log1p(-p), 1.0 / 6.0) / gamma;
        for p in [0.05, 0.5, 0.95] {
            assert!((q(p) - expected(p)).abs() < 0.01, "quantile {p}: {}", q(p));
        }
        assert!((0.6..0.7).contains(&q(0.05)) && (1.25..1.35).contains(&q(0.95)));
    }

    #[test]
    fn the_frame_is_weaker_than_the_centre() {
        let model = Model::splitter_2004();
        let pane = Pane::default();
        let centre = break_limit(&model, &pane, pane.center(), 1.0);
        let edge = break_limit(&model, &pane, Point::new(0.7, 0.01), 1.0);
        let corner = break_limit(&model, &pane, Point::new(0.0, 0.0), 1.0);
        assert_eq!(centre, 10.0);
        assert!(edge < centre && corner < edge);
        // The weakening follows distance from the centre in both axes (the
        // report's code used x twice).
        let left = break_limit(&model, &pane, Point::new(0.2, 0.7), 1.0);
        let low = break_limit(&model, &pane, Point::new(0.7, 0.2), 1.0);
        assert!((left - low).abs() < 1e-12);
    }
}
