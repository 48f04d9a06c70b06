//! The simulation: the room, the held glass as one fixed body, and the
//! loose shards as dynamic bodies, stepped at a fixed 1/60 s.

use rapier3d::prelude::{
    ColliderBuilder, ColliderHandle, Group, InteractionGroups, InteractionTestMode, PhysicsWorld,
    Pose, RigidBodyBuilder, RigidBodyHandle, SharedShape, Vector,
};
use splitter::{Error, Fracture, Fragment, Glass, Pane, Point, Strike};

use crate::clusters::Dice;

use crate::environment::{Environment, EnvironmentError, PanePose, MESH_SKIN};
use crate::floor;
use crate::mass::{centroid, prism_mass};
use crate::material::{
    GLASS_DENSITY, GLASS_FRICTION, GLASS_RESTITUTION, MAX_SPIN, ROOM_FRICTION, ROOM_RESTITUTION,
    TIME_STEP,
};
use crate::push::pushes;
use crate::room::{BoxKind, Room};
use crate::settings::{Release, Settings};
use crate::shape::{self, convex_prism, PANE_ORIGIN};

/// Overlap the solver leaves alone, metres: well under the glass's
/// thickness.
const ALLOWED_OVERLAP: f32 = 5e-4;

/// The room's boxes.
pub(crate) const ROOM: Group = Group::GROUP_1;
/// Falling shards.
const SHARD: Group = Group::GROUP_2;
/// The glass held in the frame.
pub(crate) const HELD: Group = Group::GROUP_3;
/// The groups of a shard still leaving the pane: it started touching the held glass (and
/// continuous collision detection would see that as an impact), so it
/// ignores the held glass until it is clear of the pane's slab.
fn leaving(settings: &Settings) -> InteractionGroups {
    InteractionGroups::new(
        SHARD,
        ROOM.union(shards(settings)),
        InteractionTestMode::And,
    )
}
/// How far beyond the pane's faces a leaving shard must be to count as
/// clear, metres.
const CLEARANCE: f64 = 1e-3;
/// A shard clear of the pane: it collides with everything (the other
/// shards only with [`Settings::shard_contacts`]).
fn clear(settings: &Settings) -> InteractionGroups {
    InteractionGroups::new(
        SHARD,
        ROOM.union(shards(settings)).union(HELD),
        InteractionTestMode::And,
    )
}

/// The shards' group when shards collide with each other, else none.
fn shards(settings: &Settings) -> Group {
    if settings.shard_contacts {
        SHARD
    } else {
        Group::NONE
    }
}

/// How fast a piece a strike frees leaves the pane at least, m/s (towards
/// −z, besides the projectile's push): it ignores the held glass until it
/// is clear of the pane's slab ([`leaving`]), so a piece dropping
/// straight down inside the slab would pass through the glass below it.
/// At 0.5 m/s it is clear of a 6 mm slab within a step.
const RELEASE_SPEED: f64 = 0.5;

/// One falling shard.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// The id of the fragment it was made from, as numbered by the fracture
    /// at the time it was knocked out.
    pub fragment_id: u32,
    /// Mass, kg (glass density × volume).
    pub mass: f64,
    /// Where the body's own origin lies in the pane frame, metres (its
    /// centre of mass): its collider and corners are relative to it, so
    /// that rapier's sleep and contact-recycling tests, which measure how
    /// far the body's origin moves, see the shard's own motion and not its
    /// spin carried out to the pane's origin.
    pub(crate) origin: Vector,
    pub(crate) handle: RigidBodyHandle,
    pub(crate) collider: ColliderHandle,
}

/// Where a body is and how it moves, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// Translation, metres: the world position of the pane frame's origin
    /// as carried by the body.
    pub translation: [f32; 3],
    /// Rotation, unit quaternion `[x, y, z, w]`.
    pub rotation: [f32; 4],
    /// Linear velocity of the centre of mass, m/s.
    pub linvel: [f32; 3],
    /// Angular velocity, rad/s.
    pub angvel: [f32; 3],
    /// True when rapier has put it to sleep.
    pub sleeping: bool,
}

impl Motion {
    /// Maps a point from the pane frame (the shard's local frame) to the
    /// world, metres.
    pub fn apply(&self, local: [f64; 3]) -> [f64; 3] {
        let [qx, qy, qz, qw] = self.rotation.map(f64::from);
        let [x, y, z] = local;
        // v + 2 q × (q × v + w v)
        let (cx, cy, cz) = (
            qy * z - qz * y + qw * x,
            qz * x - qx * z + qw * y,
            qx * y - qy * x + qw * z,
        );
        let r = [
            x + 2.0 * (qy * cz - qz * cy),
            y + 2.0 * (qz * cx - qx * cz),
            z + 2.0 * (qx * cy - qy * cx),
        ];
        let t = self.translation.map(f64::from);
        [r[0] + t[0], r[1] + t[1], r[2] + t[2]]
    }
}

/// The physics of one window: a [`Room`], the held glass fixed in the
/// frame, and the shards knocked out of it falling under gravity.
///
/// ```
/// use splitter::{Fracture, Model, Pane, Strike};
/// use splitter_sim::World;
/// let pane = Pane::default();
/// let mut fracture = Fracture::of(&pane, &Strike::new(pane.center(), 30.0, 1), &Model::splitter_2004()).unwrap();
/// let mut world = World::new(&pane).unwrap();
/// world.sync(&fracture);
/// let falling = world.knock_out(&mut fracture, [0.0, 0.0, -1.5]);
/// assert_eq!(falling, world.body_count());
/// assert!(falling > 0);
/// world.step();
/// let mut transforms = Vec::new();
/// world.transforms_into(&mut transforms);
/// assert_eq!(transforms.len(), 7 * falling);
/// ```
pub struct World {
    physics: PhysicsWorld,
    room: Room,
    pane: Pane,
    settings: Settings,
    /// The room's box colliders, in [`Room::boxes`] order.
    room_colliders: Vec<ColliderHandle>,
    /// The fill's colliders and kinds, in [`Room::fill`] order (degenerate
    /// rings skipped).
    fill_colliders: Vec<(ColliderHandle, BoxKind)>,
    /// Where the pane frame lies in the world: the room's
    /// [`Room::pane_origin`], unrotated, or the user's pose.
    pose: PanePose,
    /// The user's environment and its static colliders, in
    /// [`Environment::colliders`] order; `None` in the room.
    environment: Option<(Environment, Vec<ColliderBuilder>)>,
    held: Option<SharedShape>,
    held_body: Option<RigidBodyHandle>,
    bodies: Vec<Body>,
    /// The corners of each body's true solid (its outline at both faces,
    /// uninset), in its local frame, in body order.
    outlines: Vec<Vec<Vector>>,
    /// Indices of the bodies still leaving the pane (see [`leaving`]).
    leaving: Vec<usize>,
    /// How many pieces of the fracture's fallen list have been dropped
    /// (see [`World::drop_fallen`]).
    dropped: usize,
    /// Scratch for [`World::step`]: every body's pose before the step.
    before: Vec<Pose>,
    /// Scratch for [`World::step`]: one collider's corners.
    corners: Vec<Vector>,
    /// A tempered pane's dice, falling as clusters (see [`crate::clusters`]).
    pub(crate) dice: Dice,
}

impl World {
    /// A world with the room for `pane`, [`Settings::default`] and nothing
    /// in the window yet (call [`World::sync`]). Fails when the pane is
    /// invalid.
    pub fn new(pane: &Pane) -> Result<World, Error> {
        World::with_settings(pane, Settings::default())
    }

    /// A world with the room for `pane` and `settings`. Fails when the pane
    /// or the settings are invalid.
    pub fn with_settings(pane: &Pane, settings: Settings) -> Result<World, Error> {
        pane.validate()?;
        settings.validate()?;
        let room = Room::for_pane(pane);
        let pose = PanePose::at(room.pane_origin);
        Ok(World::build(pane, settings, room, pose, None))
    }

    /// A world made of the user's `environment` instead of the room, with
    /// the pane frame at `pose` in it: the held glass is a fixed body
    /// there, each shard starts at `pose` × its place in the pane, and the
    /// projectile's push and the release speed point along the pane's
    /// −z turned by `pose`. There is no frame, wall or fill: what holds
    /// the pane, if anything, is the environment's. Gravity is the
    /// environment's.
    ///
    /// The floor guard ([`Settings::floor_guard`]) keeps the shards above
    /// one horizontal floor plane, as it does the room's floor: here the
    /// environment's [`Environment::guarded_floor`], the highest plane
    /// with normal +y under gravity along −y. Without such a plane it is
    /// off (a box's top, a mesh or a sloping plane is left to rapier's
    /// contacts and continuous collision detection).
    /// [`World::room`] is then a room with no boxes and no fill, whose
    /// `pane_origin` is `pose.position` and whose `inner_min` and
    /// `inner_max` are `pose.position` with y the guarded floor's height
    /// (if any) in `inner_min`.
    ///
    /// Fails when the pane, the settings, the pose or the environment are
    /// invalid (see [`Environment::validate`]).
    pub fn in_environment(
        pane: &Pane,
        pose: PanePose,
        environment: &Environment,
        settings: Settings,
    ) -> Result<World, EnvironmentError> {
        pane.validate()?;
        settings.validate()?;
        let pose = pose.validate()?;
        let environment = environment.validate()?;
        let colliders = environment.colliders()?;
        let floor = environment.guarded_floor();
        let settings = Settings {
            floor_guard: settings.floor_guard && floor.is_some(),
            ..settings
        };
        let [x, y, z] = pose.position;
        let room = Room {
            pane_origin: pose.position,
            boxes: Vec::new(),
            inner_min: [x, floor.unwrap_or(y), z],
            inner_max: pose.position,
            fill: Vec::new(),
        };
        Ok(World::build(
            pane,
            settings,
            room,
            pose,
            Some((environment, colliders)),
        ))
    }

    fn build(
        pane: &Pane,
        settings: Settings,
        room: Room,
        pose: PanePose,
        environment: Option<(Environment, Vec<ColliderBuilder>)>,
    ) -> World {
        let mut world = World {
            physics: PhysicsWorld::new(),
            room,
            pane: pane.clone(),
            settings,
            room_colliders: Vec::new(),
            fill_colliders: Vec::new(),
            pose,
            environment,
            held: None,
            held_body: None,
            bodies: Vec::new(),
            outlines: Vec::new(),
            leaving: Vec::new(),
            dropped: 0,
            before: Vec::new(),
            corners: Vec::new(),
            dice: Dice::default(),
        };
        world.rebuild();
        world
    }

    /// The room (for a world in a user environment, one with no boxes:
    /// see [`World::in_environment`]).
    pub fn room(&self) -> &Room {
        &self.room
    }

    /// The user's environment, validated (quaternions and normals
    /// normalised); `None` for a world in the room.
    pub fn environment(&self) -> Option<&Environment> {
        self.environment.as_ref().map(|(e, _)| e)
    }

    /// Where the pane frame lies in the world (in the room: at
    /// [`Room::pane_origin`], unrotated).
    pub fn pose(&self) -> PanePose {
        self.pose
    }

    /// The pane this world was made for.
    pub fn pane(&self) -> &Pane {
        &self.pane
    }

    /// The settings this world was made with.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Rebuilds the fixed glass held in the frame from `fracture`'s held
    /// (not loose) fragments; call it after each strike. `fracture` should
    /// be of this world's pane. Falling shards are left as they are.
    pub fn sync(&mut self, fracture: &Fracture) {
        let held = fracture.fragments().iter().filter(|f| !f.loose);
        self.held = shape::compound(held, fracture.pane().thickness);
        if let Some(old) = self.held_body.take() {
            self.physics.remove_body(old);
        }
        self.held_body = self.insert_held();
    }

    /// Follows `strike`, just made on `fracture` (`fracture.strike(strike)`
    /// returned): the held glass is rebuilt ([`World::sync`]) and, with
    /// [`Release::OnStrike`], every loose piece leaves the pane now
    /// ([`Fracture::knock_out_loose`]); with [`Release::OnKnockOut`] only
    /// what the strike itself knocked out does. Whatever falls is pushed
    /// by the projectile ([`Settings::projectile_mass`] at the strike's
    /// velocity into the pane, towards the pane frame's −z, shared as
    /// [`Settings::push_radius`] and [`Settings::push_fraction`] say) and
    /// leaves at 0.5 m/s at least. Returns how many started to fall.
    pub fn struck(&mut self, fracture: &mut Fracture, strike: &Strike) -> usize {
        if self.settings.release == Release::OnStrike {
            fracture.knock_out_loose();
        }
        self.sync(fracture);
        let release = self.pose.rotate([0.0, 0.0, -RELEASE_SPEED]);
        self.drop_new(fracture, release, Some(strike))
    }

    /// Knocks every loose piece still in place out of `fracture` (the
    /// engine's [`Fracture::knock_out_loose`]) and drops everything that
    /// has fallen out of it since the last drop ([`World::drop_fallen`]):
    /// the pieces a strike knocked out (`Hit::Loose`) fall with them.
    /// Returns how many started to fall.
    pub fn knock_out(&mut self, fracture: &mut Fracture, push: [f64; 3]) -> usize {
        fracture.knock_out_loose();
        self.drop_fallen(fracture, push)
    }

    /// Makes a dynamic body of each piece of [`Fracture::fallen`] that this
    /// world has not dropped yet (the fallen list only grows: the world
    /// remembers how much of it it has taken), starting at rest in the
    /// pane with linear velocity `push` (m/s, world frame; a non-finite
    /// component counts as zero, each is clamped to ±100) and a small spin
    /// derived from its id. Bodies are appended in the order the pieces
    /// fell; the pieces still in place, loose or not, stay. Returns how
    /// many started to fall.
    ///
    /// The fallen list is the engine's record of what left the pane, so a
    /// strike on a loose piece (`Hit::Loose`) followed by `drop_fallen`
    /// drops exactly that piece. `fracture` should be the one this world
    /// has followed since [`World::new`] or [`World::reset`]; a fracture
    /// with fewer fallen pieces than the world has taken (its pane was
    /// reset) is taken from its first fallen piece.
    pub fn drop_fallen(&mut self, fracture: &Fracture, push: [f64; 3]) -> usize {
        self.drop_new(fracture, push, None)
    }

    /// [`World::drop_fallen`], each piece also pushed by `strike`'s
    /// projectile when given.
    fn drop_new(&mut self, fracture: &Fracture, push: [f64; 3], strike: Option<&Strike>) -> usize {
        let fallen = fracture.fallen();
        if fallen.len() < self.dropped {
            self.dropped = 0;
        }
        let new = &fallen[self.dropped..];
        self.dropped = fallen.len();
        let push = push.map(|v| {
            if v.is_finite() {
                v.clamp(-100.0, 100.0)
            } else {
                0.0
            }
        });
        if fracture.pane().glass == Glass::Tempered {
            let seed = fracture.strikes().last().map_or(0, |s| s.strike.seed);
            let (physics, s, pose) = (&mut self.physics, &self.settings, &self.pose);
            let thickness = fracture.pane().thickness;
            return self
                .dice
                .add(physics, new, thickness, (push, strike), seed, s, pose);
        }
        let thickness = fracture.pane().thickness;
        let pieces: Vec<(&Fragment, Point, SharedShape)> = new
            .iter()
            .filter_map(|f| {
                let origin = centroid(&f.outer, &f.holes)?;
                let shape = shape::loose_shape(f, thickness, self.settings.convex_parts, origin)?;
                Some((f, origin, shape))
            })
            .collect();
        let masses: Vec<_> = pieces
            .iter()
            .map(|(f, origin, _)| prism_mass(&f.outer, &f.holes, thickness, GLASS_DENSITY, *origin))
            .collect();
        let kicks = strike.map(|strike| {
            let fragments: Vec<&Fragment> = pieces.iter().map(|(f, _, _)| *f).collect();
            let kg: Vec<f64> = masses.iter().map(|m| f64::from(m.mass())).collect();
            pushes(&fragments, &kg, strike, &self.settings)
        });
        let count = pieces.len();
        for (i, ((fragment, origin, shape), mass)) in pieces.into_iter().zip(masses).enumerate() {
            let collider = glass(shape, &self.settings).mass_properties(mass);
            let outline = shape::corners(fragment, thickness, origin);
            let index = self.add_shard(fragment.id, origin, collider, outline, push);
            if let Some(kick) = kicks.as_ref().map(|k| k[i]) {
                let at = vec3(self.pose.apply([kick.at.x, kick.at.y, 0.0]));
                let impulse = vec3(self.pose.rotate([0.0, 0.0, -kick.impulse]));
                let rb = &mut self.physics.bodies[self.bodies[index].handle];
                rb.apply_impulse_at_point(impulse, at, true);
            }
        }
        count
    }

    /// Speed above which a shard is stepped with [`World::FAST_SUBSTEPS`]
    /// more solver substeps, m/s. With rapier's 4, a shard of 1–3 g
    /// hitting a wall face-on at 8–20 m/s (the projectile's push at 30–40
    /// m/s) sank up to 0.1 m into it within one step (rapier's CCD skips a
    /// pair that starts the step touching), and some went through the
    /// wall or the ceiling (`tests/escape.rs`). Above what a knocked-out
    /// shard reaches falling from the top of a 1.4 m pane (6.8 m/s), so
    /// slower falls are stepped as before.
    pub const FAST: f32 = 8.0;
    /// Extra solver substeps of a shard faster than [`World::FAST`].
    pub const FAST_SUBSTEPS: usize = 4;
    /// With [`Settings::ccd`], the speed of a shard's farthest point
    /// (linear speed + spin × reach) above which it is a bullet for the
    /// step, m/s: a 6 mm plate moving half its thickness in a 1/60 s step
    /// (rapier's own test for a fast body) goes 0.18 m/s. Slower shards
    /// (a pile at rest) stay targets that the bullets are swept against.
    pub const BULLET_SPEED: f32 = 0.2;

    /// Advances the simulation by one fixed step of 1/60 s.
    pub fn step(&mut self) {
        self.substep_fast_shards();
        if self.settings.floor_guard {
            let bodies = &self.physics.bodies;
            self.before.clear();
            self.before
                .extend(self.bodies.iter().map(|b| *bodies[b.handle].position()));
        }
        self.dice.before_step(&self.physics);
        self.physics.step();
        let floor = self
            .settings
            .floor_guard
            .then_some(self.room.inner_min[1] as f32);
        self.dice
            .after_step(&mut self.physics, &self.settings, floor);
        self.clear_leaving();
        if self.settings.floor_guard {
            self.keep_above_floor();
        }
    }

    /// Gives the awake shards faster than [`World::FAST`] their extra
    /// solver substeps for this step (rapier runs an island's bodies with
    /// the largest of its bodies' extras), and the others none; with
    /// [`Settings::ccd`], makes the shards faster than
    /// [`World::BULLET_SPEED`] bullets and the others not.
    fn substep_fast_shards(&mut self) {
        let bodies = &mut self.physics.bodies;
        for body in &self.bodies {
            let rb = &mut bodies[body.handle];
            if rb.is_sleeping() {
                continue;
            }
            let extra = if rb.linvel().length() > Self::FAST {
                Self::FAST_SUBSTEPS
            } else {
                0
            };
            if rb.additional_solver_iterations() != extra {
                rb.set_additional_solver_iterations(extra);
            }
            if self.settings.ccd {
                // `user_data`: the shard's reach (see `add_shard`).
                let reach = f32::from_bits(rb.user_data as u32);
                let speed = rb.linvel().length() + rb.angvel().length() * reach;
                let bullet = speed > Self::BULLET_SPEED;
                if rb.is_ccd_enabled() != bullet {
                    rb.enable_ccd(bullet);
                }
            }
        }
    }

    /// Moves the awake shards that went through the floor during the step
    /// back along their path (see [`crate::floor`]), and gives the ones
    /// lying on the floor [`floor::ROLLING_DAMPING`].
    fn keep_above_floor(&mut self) {
        let floor = self.room.inner_min[1] as f32;
        let damping_in_air = self.settings.angular_damping;
        let (bodies, colliders) = (&mut self.physics.bodies, &self.physics.colliders);
        for (body, before) in self.bodies.iter().zip(&self.before) {
            let rb = &mut bodies[body.handle];
            // `user_data`: the shard's reach (see `add_shard`).
            let reach = f32::from_bits(rb.user_data as u32);
            if rb.is_sleeping() {
                continue;
            }
            if rb.center_of_mass().y - reach > floor + floor::RESTING {
                if rb.angular_damping() != damping_in_air {
                    rb.set_angular_damping(damping_in_air);
                }
                continue;
            }
            let shape = colliders[body.collider].shape();
            let corners = match shape.as_convex_polyhedron() {
                Some(poly) => poly.points(),
                None => {
                    self.corners.clear();
                    floor::compound_corners(shape, &mut self.corners);
                    &self.corners
                }
            };
            floor::keep_above(rb, corners, before, floor, TIME_STEP as f32);
            let pose = *rb.position();
            let resting = corners
                .iter()
                .any(|&c| pose.transform_point(c).y < floor + floor::RESTING);
            let damping = if resting {
                floor::ROLLING_DAMPING
            } else {
                damping_in_air
            };
            if rb.angular_damping() != damping {
                rb.set_angular_damping(damping);
            }
        }
    }

    /// Lets the shards that are clear of the pane's slab collide with the
    /// held glass: their bounding box in the pane frame lies beyond a
    /// face. (In the room, whose pane frame is the world's moved by
    /// (x, y, 0), that box's z is the world box's to the bit.)
    fn clear_leaving(&mut self) {
        let half = 0.5 * self.pane.thickness + CLEARANCE;
        let (lo, hi) = ((-half) as f32, half as f32);
        let to_pane = self.pose.to_rapier().inverse();
        let colliders = &mut self.physics.colliders;
        let bodies = &self.bodies;
        let groups = clear(&self.settings);
        self.leaving.retain(|&i| {
            let Some(co) = colliders.get_mut(bodies[i].collider) else {
                return false;
            };
            let aabb = co.shape().compute_aabb(&(to_pane * *co.position()));
            let clear = aabb.maxs.z < lo || aabb.mins.z > hi;
            if clear {
                co.set_collision_groups(groups);
            }
            !clear
        });
    }

    /// The falling shards, in the order they were knocked out.
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }

    /// How many shards are falling (or lying).
    pub fn body_count(&self) -> usize {
        self.bodies.len()
    }

    /// Where body `index` is and how it moves; `None` out of range.
    pub fn motion(&self, index: usize) -> Option<Motion> {
        let body = self.bodies.get(index)?;
        let rb = &self.physics.bodies[body.handle];
        let pose = pane_pose(rb.position(), body.origin);
        Some(Motion {
            translation: pose.translation.to_array(),
            rotation: pose.rotation.to_array(),
            linvel: rb.linvel().to_array(),
            angvel: rb.angvel().to_array(),
            sleeping: rb.is_sleeping(),
        })
    }

    /// Body `index`'s centre of mass, world frame, metres; `None` out of
    /// range.
    pub fn center_of_mass(&self, index: usize) -> Option<[f64; 3]> {
        let rb = &self.physics.bodies[self.bodies.get(index)?.handle];
        Some(rb.center_of_mass().to_array().map(f64::from))
    }

    /// Writes 7 floats per body, in body order, into `out` (cleared first):
    /// `tx, ty, tz, qx, qy, qz, qw`, mapping the body's local coordinates
    /// (= pane frame, metres) to the world: `world = q · local + t`.
    pub fn transforms_into(&self, out: &mut Vec<f32>) {
        out.clear();
        out.reserve(7 * self.bodies.len());
        for body in &self.bodies {
            let pose = pane_pose(self.physics.bodies[body.handle].position(), body.origin);
            out.extend_from_slice(&pose.translation.to_array());
            out.extend_from_slice(&pose.rotation.to_array());
        }
    }

    /// The height of body `index`'s lowest true corner (its outline at
    /// both faces, not the collider), world y, metres; `None` out of
    /// range.
    pub fn lowest_point(&self, index: usize) -> Option<f64> {
        let pose = self.physics.bodies[self.bodies.get(index)?.handle].position();
        let lowest = self.outlines[index]
            .iter()
            .map(|&c| f64::from(pose.transform_point(c).y))
            .fold(f64::INFINITY, f64::min);
        Some(lowest)
    }

    /// How many bodies are asleep.
    pub fn sleeping_count(&self) -> usize {
        let bodies = &self.physics.bodies;
        self.bodies
            .iter()
            .filter(|b| bodies[b.handle].is_sleeping())
            .count()
    }

    /// Removes every falling body; the held glass stays. The world starts
    /// over on the fallen list: the next [`World::drop_fallen`] drops
    /// every fallen piece of the fracture it is given (none, after the
    /// pane itself is reset).
    pub fn reset(&mut self) {
        self.bodies.clear();
        self.outlines.clear();
        self.dropped = 0;
        self.rebuild();
    }

    /// The rapier world (read-only): colliders, bodies, for measuring.
    pub(crate) fn physics(&self) -> &PhysicsWorld {
        &self.physics
    }

    /// The held glass's collider, if any glass is held.
    pub(crate) fn held_collider(&self) -> Option<ColliderHandle> {
        let body = self.held_body?;
        self.physics.bodies[body].colliders().first().copied()
    }

    /// The room's box colliders, in [`Room::boxes`] order.
    pub(crate) fn room_colliders(&self) -> &[ColliderHandle] {
        &self.room_colliders
    }

    /// The fill's colliders and kinds (a shaped pane's frame and the wall
    /// around it; see [`Room::fill`]).
    pub(crate) fn fill_colliders(&self) -> &[(ColliderHandle, BoxKind)] {
        &self.fill_colliders
    }

    /// The true corners of body `index`, local frame.
    pub(crate) fn outline(&self, index: usize) -> &[Vector] {
        &self.outlines[index]
    }

    /// A fresh rapier world with the room and the held glass.
    fn rebuild(&mut self) {
        self.dice.clear();
        self.bodies.clear();
        self.outlines.clear();
        self.leaving.clear();
        self.room_colliders.clear();
        self.fill_colliders.clear();
        let mut physics = PhysicsWorld::new();
        if let Some((environment, _)) = &self.environment {
            physics.gravity = vec3(environment.gravity);
        }
        let s = &self.settings;
        let p = &mut physics.integration_parameters;
        p.dt = TIME_STEP as f32;
        p.length_unit = s.length_unit;
        p.normalized_allowed_linear_error = ALLOWED_OVERLAP / s.length_unit;
        p.num_solver_iterations = s.solver_iterations;
        p.num_internal_stabilization_iterations = s.stabilization_iterations;
        p.num_internal_pgs_iterations = s.pgs_iterations;
        p.max_ccd_substeps = s.ccd_substeps;
        p.contact_clustering = s.contact_clustering;
        p.contact_softness.natural_frequency = s.contact_frequency;
        p.static_contact_softness.natural_frequency = s.static_contact_frequency;
        let fixed = physics.insert_body(RigidBodyBuilder::fixed());
        for b in &self.room.boxes {
            let [hx, hy, hz] = b.half_extents.map(|v| v as f32);
            let collider = room_collider(
                ColliderBuilder::cuboid(hx, hy, hz).translation(vec3(b.center)),
                s,
            );
            self.room_colliders
                .push(physics.insert_collider(collider, Some(fixed)));
        }
        for part in &self.room.fill {
            let ring: Vec<Point> = part.ring.iter().map(|&[x, y]| Point::new(x, y)).collect();
            let Some(prism) = convex_prism(&ring, 2.0 * part.half_depth, PANE_ORIGIN) else {
                continue;
            };
            let collider = room_collider(ColliderBuilder::new(prism), s);
            self.fill_colliders
                .push((physics.insert_collider(collider, Some(fixed)), part.kind));
        }
        for statics in self.environment.iter().flat_map(|(_, c)| c) {
            let mut collider = room_collider(statics.clone(), s);
            if collider.shape.as_compound().is_some() {
                collider = collider.contact_skin(s.contact_skin.max(MESH_SKIN));
            }
            physics.insert_collider(collider, Some(fixed));
        }
        self.physics = physics;
        self.held_body = self.insert_held();
    }

    /// The held glass as a fixed body at the pane's pose.
    fn insert_held(&mut self) -> Option<RigidBodyHandle> {
        let held = self.held.clone()?;
        let body = RigidBodyBuilder::fixed().pose(self.pose.to_rapier());
        let groups = InteractionGroups::new(HELD, Group::ALL, InteractionTestMode::And);
        let collider = glass(held, &self.settings).collision_groups(groups);
        Some(self.physics.insert(body, collider).0)
    }

    /// Adds a falling shard whose body origin is the pane's point `origin`
    /// and whose true corners are `outline` (local frame, relative to
    /// `origin`); returns its index.
    fn add_shard(
        &mut self,
        fragment_id: u32,
        origin: Point,
        collider: ColliderBuilder,
        outline: Vec<Vector>,
        push: [f64; 3],
    ) -> usize {
        let s = &self.settings;
        let at = vec3(self.pose.apply([origin.x, origin.y, 0.0]));
        let mut pose = self.pose.to_rapier();
        pose.translation = at;
        let mut body = RigidBodyBuilder::dynamic()
            .pose(pose)
            .linvel(vec3(push))
            .angvel(vec3(self.pose.rotate(spin(fragment_id))))
            .soft_ccd_prediction(s.soft_ccd)
            .angular_damping(s.angular_damping)
            .build();
        let activation = body.activation_mut();
        activation.normalized_linear_threshold = s.sleep_speed / s.length_unit;
        activation.time_until_sleep = s.time_until_sleep;
        let collider = collider.collision_groups(leaving(s));
        let (handle, collider) = self.physics.insert(body, collider);
        let rb = &mut self.physics.bodies[handle];
        let reach = floor::reach(
            self.physics.colliders[collider].shape(),
            rb.local_center_of_mass(),
        );
        rb.user_data = u128::from(reach.to_bits());
        let index = self.bodies.len();
        self.leaving.push(index);
        let mass = self.physics.bodies[handle].mass() as f64;
        self.bodies.push(Body {
            fragment_id,
            mass,
            origin: Vector::new(origin.x as f32, origin.y as f32, 0.0),
            handle,
            collider,
        });
        self.outlines.push(outline);
        index
    }
}

fn glass(shape: SharedShape, settings: &Settings) -> ColliderBuilder {
    ColliderBuilder::new(shape)
        .density(GLASS_DENSITY as f32)
        .contact_skin(settings.contact_skin)
        .friction(GLASS_FRICTION as f32)
        .restitution(GLASS_RESTITUTION as f32)
}

/// The pose that maps the pane frame to the world, of a body whose own
/// origin is the pane's point `origin` and whose pose is `pose`.
fn pane_pose(pose: &Pose, origin: Vector) -> Pose {
    Pose::from_parts(pose.translation - pose.rotation * origin, pose.rotation)
}

fn vec3(v: [f64; 3]) -> Vector {
    Vector::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

/// A small spin, rad/s, from the fragment id alone (SplitMix64 bits),
/// about the pane's in-plane axes only: in the pane a piece is locked
/// among its neighbours, and a spin about the pane's normal (up to
/// [`MAX_SPIN`] as well, before) turned its edges into them: 20 m/s seed
/// 2, shard contacts off, neighbours 4.5 mm deep after the first step with
/// it, 0.7 mm without (`examples/release_report.rs`, push as before).
fn spin(id: u32) -> [f64; 3] {
    let mut z = u64::from(id).wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    let [x, y] = [0, 21].map(|s| {
        let unit = ((z >> s) & 0x1F_FFFF) as f64 / 0x1F_FFFF as f64;
        (2.0 * unit - 1.0) * MAX_SPIN
    });
    [x, y, 0.0]
}

/// A static collider of the room (a box or a fill prism): the room's
/// friction and restitution, the settings' contact skin, in the room's
/// collision group.
fn room_collider(shape: ColliderBuilder, s: &Settings) -> ColliderBuilder {
    shape
        .friction(ROOM_FRICTION as f32)
        .restitution(ROOM_RESTITUTION as f32)
        .contact_skin(s.contact_skin)
        .collision_groups(InteractionGroups::new(
            ROOM,
            Group::ALL,
            InteractionTestMode::And,
        ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spin_is_small_and_varies_with_the_id() {
        let a = spin(1);
        assert!(a.iter().all(|w| w.abs() <= MAX_SPIN));
        assert_ne!(a, spin(2));
        assert_eq!(a, spin(1));
        assert_eq!(a[2], 0.0, "no spin about the pane's normal");
    }

    #[test]
    fn motion_applies_the_rotation() {
        let h = std::f32::consts::FRAC_1_SQRT_2;
        // 90° about z: x → y.
        let m = Motion {
            translation: [1.0, 2.0, 3.0],
            rotation: [0.0, 0.0, h, h],
            linvel: [0.0; 3],
            angvel: [0.0; 3],
            sleeping: false,
        };
        let p = m.apply([1.0, 0.0, 0.0]);
        assert!(
            (p[0] - 1.0).abs() < 1e-6 && (p[1] - 3.0).abs() < 1e-6 && (p[2] - 3.0).abs() < 1e-6
        );
    }
}
