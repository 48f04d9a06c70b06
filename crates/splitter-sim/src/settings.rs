//! What a [`crate::World`] is asked to do beyond the glass itself: when
//! freed pieces fall, the projectile that pushes them, and rapier's solver
//! settings, each with its unit and default.

use splitter::Error;

/// When the loose pieces a strike frees leave the pane.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Release {
    /// Right after the strike that frees them, pushed by the projectile
    /// ([`crate::World::struck`]). The default.
    #[default]
    OnStrike,
    /// They stay in the pane until knocked out ([`crate::World::knock_out`]),
    /// as in the 2004 report; only a piece the strike hit (`Hit::Loose`)
    /// falls at once.
    OnKnockOut,
}

/// The settings of a [`crate::World`], with documented defaults
/// ([`Settings::default`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// When freed pieces fall. Default [`Release::OnStrike`].
    pub release: Release,
    /// Mass of the projectile, kg. Its momentum (mass × the strike's
    /// velocity, into the pane) is shared among the pieces a strike frees.
    /// Default 0.1 (a thrown stone; a ball is 0.05–0.5, an airgun pellet
    /// 0.0005).
    pub projectile_mass: f64,
    /// How fast the projectile's push falls off with a freed piece's
    /// distance from the impact, metres: a piece at this distance gets
    /// 1/e of the share of one at the impact. Default 0.1.
    pub push_radius: f64,
    /// Fraction of the projectile's momentum handed to the freed pieces,
    /// 0–1 (the projectile keeps the rest, or the held glass takes it).
    /// Default 0.5.
    pub push_fraction: f64,
    /// A loose shard collides as its own shape, a compound of its convex
    /// parts ([`splitter::convex_parts`]) extruded to the thickness; off,
    /// as the convex hull of its outline. Default false: with the parts,
    /// 1–4 of 300 knocked-out shards kept rocking at 3–4 rad/s for 30 s on
    /// the floor (`tests/fall.rs`; see ARCHITECTURE.md).
    pub convex_parts: bool,
    /// Shards collide with each other, not only with the room and the held
    /// glass. Default false: with it on, a knocked-out cluster of 300
    /// shards piling up costs 30–55 ms a step natively and its pile does
    /// not fall asleep (see ARCHITECTURE.md).
    pub shard_contacts: bool,
    /// After each step, a shard whose corner went more than 1 mm through
    /// the floor is moved back along its path ([`crate::World::step`],
    /// the floor guard). Default true: rapier alone left corners 4–25 mm
    /// under the floor during falls and up to 5 mm at rest (see
    /// ARCHITECTURE.md).
    pub floor_guard: bool,
    /// Rapier's solver iterations (substeps) a step. Default 4. A shard
    /// faster than [`crate::World::FAST`] gets [`crate::World::FAST_SUBSTEPS`]
    /// more (see ARCHITECTURE.md).
    pub solver_iterations: usize,
    /// Rapier's stabilization iterations within each solver iteration.
    /// Default 1.
    pub stabilization_iterations: usize,
    /// Rapier's velocity (PGS) iterations within each solver iteration
    /// (`num_internal_pgs_iterations`). Default 1.
    pub pgs_iterations: usize,
    /// Full ("bullet") continuous collision detection for the fast shards:
    /// each step, a shard whose farthest point moves faster than
    /// [`crate::World::BULLET_SPEED`] is a rapier bullet, swept against the
    /// slower shards and the held glass as well as the room, and the others
    /// are not. Rapier always sweeps fast bodies against fixed colliders; a
    /// bullet also sweeps moving bodies, but never other bullets, so with
    /// every shard a bullet (as this was before) no shard was ever swept
    /// against another (see ARCHITECTURE.md). Default false.
    pub ccd: bool,
    /// Rapier's largest number of CCD substeps a step (`max_ccd_substeps`;
    /// 0 turns every CCD off). Default 1.
    pub ccd_substeps: usize,
    /// Rapier's soft CCD prediction distance of each shard, metres: how
    /// far along its path predictive contacts are made (0 turns it off).
    /// Default 0.
    pub soft_ccd: f32,
    /// Contact skin of each collider, metres (the colliders act that much
    /// larger in contacts). Default 0.
    pub contact_skin: f32,
    /// Rapier's contact clustering: the contact manifolds of a pair of
    /// colliders that share (nearly) one normal, such as the convex parts
    /// of two compounds, are merged into one of at most 4 points before
    /// the solver. Default true (rapier's).
    pub contact_clustering: bool,
    /// Stiffness of the contacts between two moving bodies (shard on
    /// shard), Hz: the natural frequency of rapier's soft contact
    /// constraints (`contact_softness`, damping ratio 10). A shard resting
    /// on another sinks into it by about the allowed 0.5 mm plus g/ω² per
    /// shard it carries: 0.28 mm at rapier's 30 Hz. Default 30.
    pub contact_frequency: f32,
    /// Stiffness of the contacts with fixed bodies (the room, the held
    /// glass), Hz (rapier's `static_contact_softness`). Default 60.
    pub static_contact_frequency: f32,
    /// Rapier's length unit, metres: its prediction distance (2 %), CCD
    /// standoff (0.5 %), sleep threshold (5 % per second) and largest
    /// corrective velocity (3 per second) scale with it. Default 0.5.
    pub length_unit: f32,
    /// Farthest-point speed under which a body may fall asleep, m/s.
    /// Default 0.025 (rapier's 0.05 length units a second).
    pub sleep_speed: f32,
    /// How long a body must stay under [`Settings::sleep_speed`] before it
    /// sleeps, seconds. Default 0.5.
    pub time_until_sleep: f32,
    /// Angular damping of a falling shard, 1/s. Default 1.
    pub angular_damping: f32,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            release: Release::OnStrike,
            projectile_mass: 0.1,
            push_radius: 0.1,
            push_fraction: 0.5,
            convex_parts: false,
            shard_contacts: false,
            floor_guard: true,
            solver_iterations: 4,
            stabilization_iterations: 1,
            pgs_iterations: 1,
            ccd: false,
            ccd_substeps: 1,
            soft_ccd: 0.0,
            contact_skin: 0.0,
            contact_clustering: true,
            contact_frequency: 30.0,
            static_contact_frequency: 60.0,
            length_unit: 0.5,
            sleep_speed: 0.025,
            time_until_sleep: 0.5,
            angular_damping: 1.0,
        }
    }
}

impl Settings {
    /// Checks every value: finite and in its range. The error names the
    /// field.
    pub fn validate(&self) -> Result<(), Error> {
        let ranges: [(&'static str, f64, f64, f64, &'static str); 15] = [
            (
                "ccd_substeps",
                self.ccd_substeps as f64,
                0.0,
                16.0,
                "0 to 16",
            ),
            (
                "projectile_mass",
                self.projectile_mass,
                0.0,
                1e3,
                "0 to 1000 kg",
            ),
            ("push_radius", self.push_radius, 1e-4, 1e3, "1e-4 to 1000 m"),
            ("push_fraction", self.push_fraction, 0.0, 1.0, "0 to 1"),
            (
                "solver_iterations",
                self.solver_iterations as f64,
                1.0,
                64.0,
                "1 to 64",
            ),
            (
                "stabilization_iterations",
                self.stabilization_iterations as f64,
                0.0,
                64.0,
                "0 to 64",
            ),
            (
                "pgs_iterations",
                self.pgs_iterations as f64,
                1.0,
                64.0,
                "1 to 64",
            ),
            ("soft_ccd", f64::from(self.soft_ccd), 0.0, 10.0, "0 to 10 m"),
            (
                "contact_skin",
                f64::from(self.contact_skin),
                0.0,
                0.01,
                "0 to 0.01 m",
            ),
            (
                "contact_frequency",
                f64::from(self.contact_frequency),
                1.0,
                1e4,
                "1 to 10000 Hz",
            ),
            (
                "static_contact_frequency",
                f64::from(self.static_contact_frequency),
                1.0,
                1e4,
                "1 to 10000 Hz",
            ),
            (
                "length_unit",
                f64::from(self.length_unit),
                1e-3,
                1e3,
                "1e-3 to 1000 m",
            ),
            (
                "sleep_speed",
                f64::from(self.sleep_speed),
                0.0,
                10.0,
                "0 to 10 m/s",
            ),
            (
                "time_until_sleep",
                f64::from(self.time_until_sleep),
                0.0,
                60.0,
                "0 to 60 s",
            ),
            (
                "angular_damping",
                f64::from(self.angular_damping),
                0.0,
                1e3,
                "0 to 1000 per second",
            ),
        ];
        for (what, value, min, max, allowed) in ranges {
            if !value.is_finite() {
                return Err(Error::NotFinite { what, value });
            }
            if value < min || value > max {
                return Err(Error::OutOfRange {
                    what,
                    value,
                    allowed,
                });
            }
        }
        Ok(())
    }
}
