//! Every parameter of the fracture model, with units and defaults.

use crate::error::{check_range, Error};
use crate::glass::Glass;
use crate::pane::Pane;

/// All parameters of the fracture model.
///
/// Lengths marked *units* are in the report's window units: its window is
/// [`Model::units_across`] = 7 units across, so on the default 1.4 m pane one
/// unit is 0.2 m, and every length scales with the pane's size (see
/// [`Model::unit_length`]). Energies are the report's dimensionless crack
/// energy `E = v − limit` (m/s above the break limit).
///
/// ```
/// use splitter::{Model, Pane};
/// let model = Model::splitter_2004();
/// assert!((model.unit_length(&Pane::default()) - 0.2).abs() < 1e-12);
/// assert!(model.validate().is_ok());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Mean velocity that breaks the pane at its centre, m/s. Default 10.
    pub break_velocity: f64,
    /// Weibull modulus of the strength scatter (glass: 5–8). Default 6.
    pub weibull_modulus: f64,
    /// How much weaker the glass is per unit of distance from the centre,
    /// m/s per unit. Default 1 (the report's intent: distance from centre).
    pub frame_weakening: f64,
    /// How many units span the pane (the geometric mean of its sides).
    /// Default 7.
    pub units_across: f64,

    /// Radial cracks per unit of crack energy: count = 2·⌊E·this⌋.
    /// Default 1.
    pub radials_per_energy: f64,
    /// Most radial cracks. Default 30.
    pub max_radials: u32,
    /// Least angle between neighbouring radial cracks, degrees. Default 12.
    pub min_radial_gap_deg: f64,

    /// Energy below which a strike makes bending cracks only. Default 5.
    pub bending_only_energy: f64,
    /// Width of the energy ramp from all-bending to all-impact: the impact
    /// share is `(E − bending_only_energy) / this`, clamped to `[0, 1]`.
    /// Default 20 (all impact from E = 25, about 35 m/s).
    pub impact_ramp: f64,
    /// Half-width of the uniform jitter on each crack's energy. Default 0.05.
    pub energy_jitter: f64,

    /// Ring strength per unit of a radial's impact energy: k = this·e.
    /// Default 20.
    pub ring_factor: f64,
    /// Most rings per radial. Default 10.
    pub max_rings: u32,
    /// First ring distance times k, units (first ring at this/k). Default 3.
    pub ring_distance: f64,
    /// Farthest first ring, units. Default 2.5.
    pub max_first_ring: f64,
    /// Rings join two neighbouring radials only when they are at most this
    /// far apart, degrees. Default 90.
    pub max_ring_gap_deg: f64,
    /// How far a radial runs past the last ring it must carry, units.
    /// Default 0.01.
    pub radial_overshoot: f64,

    /// Length of one bending-crack step, units. Default 0.2.
    pub step_length: f64,
    /// Least turn of a bending crack per step, degrees. Default −6.
    pub turn_min_deg: f64,
    /// Greatest turn of a bending crack per step, degrees. Default 5.
    pub turn_max_deg: f64,
    /// Bending energy spent per step. Default 0.025.
    pub energy_per_step: f64,

    /// Chance per step that a bending crack meets an air bubble. Default 0.05.
    pub bubble_chance: f64,
    /// Least bending energy for a bubble to matter. Default 0.1.
    pub bubble_min_energy: f64,
    /// Least bending energy for a bubble to split the crack in two.
    /// Default 0.2.
    pub bubble_split_energy: f64,

    /// Break limit of glass that is already cracked, as a share of the
    /// intact limit at the same point, for a fragment as large as the pane.
    /// Default 0.5.
    pub cracked_strength: f64,
    /// A cracked fragment's limit also scales with its share of the pane's
    /// area to this power (smaller pieces, less support). Default 0.25.
    pub cracked_size_exponent: f64,
    /// Frame contact that carries the whole pane's weight, as a share of
    /// its perimeter; a fragment needs this share times its own share of
    /// the pane's weight (area). Default 0.25 (the frame is built to hold
    /// the intact pane four times over).
    pub weight_contact_share: f64,
    /// Least frame contact of a held fragment, as a share of the square
    /// root of its area. Default 0.2.
    pub min_frame_contact: f64,

    /// Tempered glass: its break limit as a multiple of annealed glass's.
    /// Default 4.5 (toughened glass is 4–5 times as strong).
    pub tempered_strength: f64,
    /// Tempered glass: the size of a piece far from where it broke, in pane
    /// thicknesses (the spacing of the dicing's seed points). Default 1.25
    /// (7.5 mm on a 6 mm pane: about 44 pieces in a 50 × 50 mm square; EN
    /// 12150 asks for at least 40).
    pub dice_size: f64,
    /// Tempered glass: pieces at the origin, as a share of `dice_size`.
    /// Default 0.4.
    pub dice_centre_scale: f64,
    /// Tempered glass: how far from the origin pieces are smaller, units.
    /// Default 0.4 (8 cm on the default pane).
    pub dice_centre_radius: f64,
    /// Tempered glass: most pieces a pane dices into; larger panes get
    /// larger pieces. Default 250 000.
    pub max_dice_pieces: u32,

    /// Laminated glass: ring strength as a multiple of `ring_factor`
    /// (the interlayer keeps the web tight: denser rings). Default 2.
    pub laminated_ring_density: f64,
    /// Laminated glass: least impact velocity that punches through the
    /// interlayer, m/s. Default 30.
    pub punch_velocity: f64,
    /// Laminated glass: the projectile's radius, metres: the size of the
    /// hole a punch leaves. Default 0.035 (a ball of 7 cm).
    pub projectile_radius: f64,

    /// Speed of a running crack, m/s: a crack forms where the break's
    /// front, running along the cracks from the impact at this speed, gets
    /// to (see [`crate::Fracture::crack_times`]). Default 1500 (soda-lime
    /// glass; published figures are 1400–1700).
    pub crack_speed: f64,
}

impl Default for Model {
    fn default() -> Self {
        Model::splitter_2004()
    }
}

impl Model {
    /// The 2004 report's model, in SI units.
    pub fn splitter_2004() -> Self {
        Model {
            break_velocity: 10.0,
            weibull_modulus: 6.0,
            frame_weakening: 1.0,
            units_across: 7.0,
            radials_per_energy: 1.0,
            max_radials: 30,
            min_radial_gap_deg: 12.0,
            bending_only_energy: 5.0,
            impact_ramp: 20.0,
            energy_jitter: 0.05,
            ring_factor: 20.0,
            max_rings: 10,
            ring_distance: 3.0,
            max_first_ring: 2.5,
            max_ring_gap_deg: 90.0,
            radial_overshoot: 0.01,
            step_length: 0.2,
            turn_min_deg: -6.0,
            turn_max_deg: 5.0,
            energy_per_step: 0.025,
            bubble_chance: 0.05,
            bubble_min_energy: 0.1,
            bubble_split_energy: 0.2,
            cracked_strength: 0.5,
            cracked_size_exponent: 0.25,
            weight_contact_share: 0.25,
            min_frame_contact: 0.2,
            tempered_strength: 4.5,
            dice_size: 1.25,
            dice_centre_scale: 0.4,
            dice_centre_radius: 0.4,
            max_dice_pieces: 250_000,
            laminated_ring_density: 2.0,
            punch_velocity: 30.0,
            projectile_radius: 0.035,
            crack_speed: 1500.0,
        }
    }

    /// The same model with bending-crack steps `scale` times as long
    /// (`0.5`: finer cracks, about twice the segments). Energy per step and
    /// bubble chance per step scale with it, so crack lengths keep their
    /// statistics; the turn per step scales with `√scale`.
    pub fn with_step_scale(mut self, scale: f64) -> Self {
        self.step_length *= scale;
        self.energy_per_step *= scale;
        self.bubble_chance *= scale;
        let root = scale.sqrt();
        self.turn_min_deg *= root;
        self.turn_max_deg *= root;
        self
    }

    /// The crack-growth model of `glass`: laminated glass grows
    /// [`Model::laminated_ring_density`] times as many rings; the others
    /// use this model as it is.
    pub fn for_glass(&self, glass: Glass) -> Model {
        let mut model = self.clone();
        if glass == Glass::Laminated {
            model.ring_factor *= self.laminated_ring_density;
        }
        model
    }

    /// Metres per model unit on `pane`.
    pub fn unit_length(&self, pane: &Pane) -> f64 {
        (pane.width * pane.height).sqrt() / self.units_across
    }

    /// Checks every parameter for finiteness and a sensible range.
    pub fn validate(&self) -> Result<(), Error> {
        let m = self;
        let pos = |what, v: f64| check_range(what, v, 1e-9, 1e6, "must be positive");
        let nonneg = |what, v: f64| check_range(what, v, 0.0, 1e6, "must be zero or positive");
        pos("model.break_velocity", m.break_velocity)?;
        check_range(
            "model.weibull_modulus",
            m.weibull_modulus,
            0.5,
            100.0,
            "must be between 0.5 and 100 (glass: 5-8)",
        )?;
        nonneg("model.frame_weakening", m.frame_weakening)?;
        pos("model.units_across", m.units_across)?;
        nonneg("model.radials_per_energy", m.radials_per_energy)?;
        check_range(
            "model.max_radials",
            m.max_radials as f64,
            2.0,
            60.0,
            "must be between 2 and 60",
        )?;
        check_range(
            "model.min_radial_gap_deg",
            m.min_radial_gap_deg,
            0.0,
            360.0 / m.max_radials as f64,
            "must be at least 0 and leave room for max_radials around the circle",
        )?;
        nonneg("model.bending_only_energy", m.bending_only_energy)?;
        pos("model.impact_ramp", m.impact_ramp)?;
        check_range(
            "model.energy_jitter",
            m.energy_jitter,
            0.0,
            1.0,
            "must be between 0 and 1",
        )?;
        nonneg("model.ring_factor", m.ring_factor)?;
        check_range(
            "model.max_rings",
            m.max_rings as f64,
            0.0,
            64.0,
            "must be at most 64",
        )?;
        pos("model.ring_distance", m.ring_distance)?;
        pos("model.max_first_ring", m.max_first_ring)?;
        check_range(
            "model.max_ring_gap_deg",
            m.max_ring_gap_deg,
            0.0,
            179.0,
            "must be between 0 and 179 degrees",
        )?;
        nonneg("model.radial_overshoot", m.radial_overshoot)?;
        check_range(
            "model.step_length",
            m.step_length,
            1e-3,
            10.0,
            "must be between 0.001 and 10 units",
        )?;
        check_range(
            "model.turn_min_deg",
            m.turn_min_deg,
            -90.0,
            90.0,
            "must be within ±90",
        )?;
        check_range(
            "model.turn_max_deg",
            m.turn_max_deg,
            m.turn_min_deg,
            90.0,
            "must be within [turn_min_deg, 90]",
        )?;
        check_range(
            "model.energy_per_step",
            m.energy_per_step,
            1e-6,
            1e3,
            "must be positive",
        )?;
        check_range(
            "model.bubble_chance",
            m.bubble_chance,
            0.0,
            1.0,
            "must be a probability",
        )?;
        nonneg("model.bubble_min_energy", m.bubble_min_energy)?;
        nonneg("model.bubble_split_energy", m.bubble_split_energy)?;
        check_range(
            "model.cracked_strength",
            m.cracked_strength,
            0.0,
            1.0,
            "must be between 0 and 1",
        )?;
        check_range(
            "model.cracked_size_exponent",
            m.cracked_size_exponent,
            0.0,
            4.0,
            "must be between 0 and 4",
        )?;
        check_range(
            "model.weight_contact_share",
            m.weight_contact_share,
            0.0,
            1.0,
            "must be between 0 and 1 (1: the intact pane needs all its edge)",
        )?;
        nonneg("model.min_frame_contact", m.min_frame_contact)?;
        pos("model.tempered_strength", m.tempered_strength)?;
        check_range(
            "model.dice_size",
            m.dice_size,
            0.1,
            100.0,
            "must be between 0.1 and 100 thicknesses",
        )?;
        check_range(
            "model.dice_centre_scale",
            m.dice_centre_scale,
            0.05,
            1.0,
            "must be between 0.05 and 1",
        )?;
        nonneg("model.dice_centre_radius", m.dice_centre_radius)?;
        check_range(
            "model.max_dice_pieces",
            m.max_dice_pieces as f64,
            1.0,
            2e6,
            "must be between 1 and 2 000 000",
        )?;
        pos("model.laminated_ring_density", m.laminated_ring_density)?;
        nonneg("model.punch_velocity", m.punch_velocity)?;
        check_range(
            "model.projectile_radius",
            m.projectile_radius,
            1e-4,
            10.0,
            "must be between 0.1 mm and 10 m",
        )?;
        check_range(
            "model.crack_speed",
            m.crack_speed,
            1.0,
            1e5,
            "must be between 1 and 100 000 m/s (soda-lime glass: about 1500)",
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_scale_keeps_the_energy_per_length() {
        let m = Model::splitter_2004();
        let fine = m.clone().with_step_scale(0.25);
        let per_length = |m: &Model| m.energy_per_step / m.step_length;
        assert!((per_length(&m) - per_length(&fine)).abs() < 1e-12);
        assert!(fine.validate().is_ok());
    }

    #[test]
    fn bad_parameters_are_rejected() {
        let mut m = Model::splitter_2004();
        m.weibull_modulus = f64::NAN;
        assert!(m.validate().is_err());
        let mut m = Model::splitter_2004();
        m.max_radials = 100;
        assert!(m.validate().is_err());
        for speed in [0.0, -1500.0, f64::NAN, f64::INFINITY] {
            let mut m = Model::splitter_2004();
            m.crack_speed = speed;
            assert!(m.validate().is_err(), "crack speed {speed} accepted");
        }
    }
}
