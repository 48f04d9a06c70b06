//! Tempered glass falling with physics: the dice as clusters.
//!
//! A tempered pane dices into tens of thousands of pieces
//! ([`splitter::Glass::Tempered`]); one rigid body each would cost far
//! more than a step's budget. So the dice fall as clusters: neighbouring
//! dice (sharing an edge) grown into groups of [`FIRST_SIZES`] dice from
//! seeds drawn from the breaking strike's seed, each group one rigid body
//! whose collider is the convex hull of its dice, drawn in by
//! [`crate::shape::INSET`] and extruded through the thickness (a cheap
//! stand-in for the compound of its dice's prisms: a grown cluster is
//! compact, so its hull is close to its true outline), and whose mass,
//! centre of mass and inertia are exactly its dice's ([`crate::mass`]).
//!
//! While falling a cluster ignores the other falling clusters: they start
//! tiled in the pane, where hulls of neighbours overlap a little, and fall
//! together. A cluster that touched anything (the room, or a landed
//! cluster) is *landed* and collides with every cluster. A landed or
//! falling cluster whose velocity changed in one step by more than
//! [`BREAK_SPEED`] besides gravity (an impact: `Δv` is the impulse it took
//! over its mass, so the criterion is the same deceleration for a big and
//! a small cluster) breaks: its dice are grown again into pieces of one
//! die to a third of the cluster (log-uniform), each a new body moving as
//! the cluster did at its place after the impact, plus a sideways scatter
//! of [`SCATTER`] times the speed the impact took, away from the cluster's
//! centre.
//!
//! The step cost is bounded two ways. A landed cluster that stayed still
//! (under [`FREEZE_SPEED`]) for [`FREEZE_STEPS`] joins the heap: it becomes
//! a fixed body, which the solver does not move (rapier sleeps whole
//! islands, and a heap of a thousand touching clusters is one island that
//! one jittering die keeps awake). And at most [`MAX_BODIES`] clusters move
//! at once: a cluster whose break would exceed it stays whole. The
//! trade-offs: a cluster of the heap is never pushed again (what lands on
//! it later lands as on the floor), and hard impacts in a big pane's
//! busiest moment leave some clusters unbroken (measured: 52 of 481 broke
//! on the default 1.4 m pane at 100 m/s). Everything is deterministic: the growth
//! order and sizes come from SplitMix64 seeded by the strike's seed, and
//! no hash map is iterated.

use std::collections::{HashMap, VecDeque};

use rapier3d::prelude::{
    ColliderBuilder, Group, InteractionGroups, InteractionTestMode, MassProperties, PhysicsWorld,
    Pose, RigidBodyBuilder, RigidBodyHandle, RigidBodyType, SharedShape, Vector,
};
use splitter::{Fragment, Point, Strike};

use crate::environment::PanePose;
use crate::floor;
use crate::mass::{centroid, prism_mass};
use crate::material::{GLASS_DENSITY, GLASS_FRICTION, GLASS_RESTITUTION, TIME_STEP};
use crate::push::pushes;
use crate::settings::Settings;
use crate::shape::{convex_prism, shrink, INSET, REACH};
use crate::world::{HELD, ROOM};

/// Dice in a cluster as the pane collapses: drawn log-uniformly between
/// these (a grown cluster can end smaller, boxed in by its neighbours; one
/// of fewer than the first bound joins a neighbour's).
pub const FIRST_SIZES: [usize; 2] = [40, 160];

/// Speed a cluster's velocity must change by in one step, besides
/// gravity, for it to break, m/s. A cluster dropped from the sill
/// (0.85 m) lands at about 4 m/s.
pub const BREAK_SPEED: f32 = 2.0;

/// Share of the speed an impact took that its pieces scatter sideways
/// with, away from the cluster's centre.
pub const SCATTER: f32 = 0.2;

/// Most moving cluster bodies at once (those that joined the heap do not
/// count): a break that would make more is skipped.
pub const MAX_BODIES: usize = 1000;

/// Speed under which a landed cluster counts as still, m/s: its centre's
/// and its farthest corner's about the centre.
pub const FREEZE_SPEED: f32 = 0.05;

/// How long a landed cluster must stay still before it joins the heap,
/// steps of [`TIME_STEP`] (0.25 s).
pub const FREEZE_STEPS: u32 = 15;

/// A velocity change above this (m/s, besides gravity) in one step means
/// a falling cluster touched something: it is landed from then on.
const TOUCH_SPEED: f32 = 0.05;

/// A falling cluster: collides with the room, the held glass and landed
/// clusters, not with other falling ones.
const FALLING: Group = Group::GROUP_4;
/// A landed cluster: collides with everything.
const LANDED: Group = Group::GROUP_5;

fn groups(landed: bool) -> InteractionGroups {
    let (member, filter) = if landed {
        (LANDED, ROOM.union(HELD).union(FALLING).union(LANDED))
    } else {
        (FALLING, ROOM.union(HELD).union(LANDED))
    };
    InteractionGroups::new(member, filter, InteractionTestMode::And)
}

/// The dice of a tempered pane and the clusters they fall in.
#[derive(Default)]
pub(crate) struct Dice {
    /// Each die's fragment id, in the order they fell.
    ids: Vec<u32>,
    /// Each die's outline, pane frame, metres.
    rings: Vec<Vec<Point>>,
    /// Each die's neighbours (sharing an edge), by die index, ascending.
    neighbours: Vec<Vec<u32>>,
    /// The cluster each die is in.
    owner: Vec<u32>,
    clusters: Vec<Cluster>,
    thickness: f64,
    /// Draws growth orders and sizes.
    rng: SplitMix,
    /// Scratch: each cluster's linear velocity and pose before the step.
    before: Vec<(Vector, Pose)>,
    /// Scratch for growing: a stamp per die.
    stamp: Vec<u32>,
    generation: u32,
    /// How many clusters broke so far.
    breaks: usize,
    /// How many clusters joined the heap (fixed bodies).
    frozen: usize,
}

/// One cluster: a rigid body of neighbouring dice.
struct Cluster {
    dice: Vec<u32>,
    /// The body's origin in the pane frame (the dice's centre of mass).
    origin: Point,
    handle: RigidBodyHandle,
    landed: bool,
    /// How far its collider's farthest corner lies from its centre of
    /// mass, metres (see [`floor::reach`]).
    reach: f32,
    /// For how many steps in a row it has been still.
    still: u32,
}

impl Dice {
    /// Forgets every die (their bodies go with the rapier world).
    pub(crate) fn clear(&mut self) {
        *self = Dice::default();
    }

    /// How many dice there are.
    pub(crate) fn count(&self) -> usize {
        self.ids.len()
    }

    /// How many cluster bodies there are.
    pub(crate) fn cluster_count(&self) -> usize {
        self.clusters.len()
    }

    /// How many clusters broke so far.
    pub(crate) fn breaks(&self) -> usize {
        self.breaks
    }

    /// The dice in the cluster of each body, in body order.
    pub(crate) fn cluster_sizes(&self) -> impl Iterator<Item = usize> + '_ {
        self.clusters.iter().map(|c| c.dice.len())
    }

    /// Die `i`'s fragment id and cluster body (handle, origin).
    pub(crate) fn die(&self, i: usize) -> Option<(u32, RigidBodyHandle, Point)> {
        let c = self.clusters.get(*self.owner.get(i)? as usize)?;
        Some((self.ids[i], c.handle, c.origin))
    }

    /// Die `i`'s outline, pane frame.
    pub(crate) fn ring(&self, i: usize) -> &[Point] {
        &self.rings[i]
    }

    /// The pane's thickness, metres.
    pub(crate) fn thickness(&self) -> f64 {
        self.thickness
    }

    /// The cluster bodies.
    pub(crate) fn handles(&self) -> impl Iterator<Item = RigidBodyHandle> + '_ {
        self.clusters.iter().map(|c| c.handle)
    }

    /// Adds `fallen` dice (a tempered pane's pieces, just knocked out) as
    /// clusters starting in the pane at `pose` (the pane frame in the
    /// world) with velocity `push` (m/s, world frame), pushed by `strike`'s
    /// projectile (along the pane's −z turned by `pose`) when given.
    /// `seed` seeds the clusters' growth. Returns how many dice fell.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn add(
        &mut self,
        physics: &mut PhysicsWorld,
        fallen: &[Fragment],
        thickness: f64,
        (push, strike): ([f64; 3], Option<&Strike>),
        seed: u64,
        settings: &Settings,
        pose: &PanePose,
    ) -> usize {
        let first = self.ids.len();
        let fresh: Vec<&Fragment> = fallen.iter().filter(|f| f.area > 0.0).collect();
        if fresh.is_empty() {
            return 0;
        }
        if first == 0 {
            self.rng = SplitMix(seed ^ 0x7465_6d70_6572_6564);
            self.thickness = thickness;
        }
        for f in &fresh {
            self.ids.push(f.id);
            self.rings.push(f.outer.clone());
            self.owner.push(u32::MAX);
            self.stamp.push(0);
        }
        self.link(first);
        let set: Vec<u32> = (first as u32..self.ids.len() as u32).collect();
        let groups = self.grow(&set, SplitMix::log_uniform(FIRST_SIZES), FIRST_SIZES[0]);
        let groups = self.solid(groups);
        let kicks = strike.map(|strike| {
            let masses: Vec<f64> = fresh
                .iter()
                .map(|f| GLASS_DENSITY * f.area * thickness)
                .collect();
            pushes(&fresh, &masses, strike, settings)
        });
        let placed = pose.to_rapier();
        for dice in groups {
            let velocity = Velocity {
                linear: Vector::new(push[0] as f32, push[1] as f32, push[2] as f32),
                angular: placed.rotation * self.rng.spin(),
            };
            let Some(index) = self.insert(physics, dice, &placed, velocity, false, settings) else {
                continue;
            };
            if let Some(kicks) = &kicks {
                let cluster = &self.clusters[index];
                let rb = &mut physics.bodies[cluster.handle];
                for &d in &cluster.dice {
                    let kick = kicks[d as usize - first];
                    let at = pose.apply([kick.at.x, kick.at.y, 0.0]);
                    let impulse = pose.rotate([0.0, 0.0, -kick.impulse]);
                    rb.apply_impulse_at_point(vec3(impulse), vec3(at), true);
                }
            }
        }
        fresh.len()
    }

    /// Records every cluster's velocity before a step.
    pub(crate) fn before_step(&mut self, physics: &PhysicsWorld) {
        self.before.clear();
        self.before.extend(self.clusters.iter().map(|c| {
            let rb = &physics.bodies[c.handle];
            (rb.linvel(), *rb.position())
        }));
    }

    /// After a step: with `floor` (world y, metres, the floor guard on), a
    /// cluster that went through the floor is moved back as a shard is
    /// ([`crate::floor::keep_above`]) and one lying on it gets the rolling
    /// damping; a falling cluster that touched something is landed; one
    /// that took an impact above [`BREAK_SPEED`] breaks.
    pub(crate) fn after_step(
        &mut self,
        physics: &mut PhysicsWorld,
        settings: &Settings,
        floor: Option<f32>,
    ) {
        if let Some(floor) = floor {
            self.keep_above(physics, floor, settings.angular_damping);
        }
        let gravity = physics.gravity * TIME_STEP as f32;
        let mut breaking = Vec::new();
        let clusters = self.clusters.iter_mut().zip(&self.before).enumerate();
        for (i, (cluster, (before, _))) in clusters {
            let rb = &mut physics.bodies[cluster.handle];
            if rb.is_sleeping() || !rb.is_dynamic() {
                continue;
            }
            let change = (rb.linvel() - *before - gravity).length();
            let still = cluster.landed
                && rb
                    .linvel()
                    .length()
                    .max(rb.angvel().length() * cluster.reach)
                    < FREEZE_SPEED;
            cluster.still = if still { cluster.still + 1 } else { 0 };
            if cluster.still >= FREEZE_STEPS {
                rb.set_linvel(Vector::ZERO, false);
                rb.set_angvel(Vector::ZERO, false);
                rb.set_body_type(RigidBodyType::Fixed, false);
                self.frozen += 1;
                continue;
            }
            if change > TOUCH_SPEED && !cluster.landed {
                cluster.landed = true;
                if let Some(&co) = rb.colliders().first() {
                    physics.colliders[co].set_collision_groups(groups(true));
                }
            }
            if change > BREAK_SPEED && cluster.dice.len() > 1 {
                breaking.push((i, change));
            }
        }
        // Highest first: a break moves the last cluster into its place.
        for &(i, change) in breaking.iter().rev() {
            self.split(physics, i, change, settings);
        }
    }

    /// The floor guard on the awake clusters near the floor (see
    /// [`World::step`](crate::World::step)).
    fn keep_above(&self, physics: &mut PhysicsWorld, floor: f32, in_air: f32) {
        let (bodies, colliders) = (&mut physics.bodies, &physics.colliders);
        for (cluster, (_, before)) in self.clusters.iter().zip(&self.before) {
            let rb = &mut bodies[cluster.handle];
            if rb.is_sleeping()
                || !rb.is_dynamic()
                || rb.center_of_mass().y - cluster.reach > floor + floor::RESTING
            {
                continue;
            }
            let Some(poly) = rb
                .colliders()
                .first()
                .and_then(|&co| colliders[co].shape().as_convex_polyhedron())
            else {
                continue;
            };
            let corners = poly.points();
            floor::keep_above(rb, corners, before, floor, TIME_STEP as f32);
            let pose = *rb.position();
            let resting = corners
                .iter()
                .any(|&c| pose.transform_point(c).y < floor + floor::RESTING);
            let damping = if resting {
                floor::ROLLING_DAMPING
            } else {
                in_air
            };
            if rb.angular_damping() != damping {
                rb.set_angular_damping(damping);
            }
        }
    }

    /// Breaks cluster `index`, which took an impact of `change` m/s.
    fn split(&mut self, physics: &mut PhysicsWorld, index: usize, change: f32, s: &Settings) {
        let dice = self.clusters[index].dice.clone();
        let groups = self.grow(&dice, |rng| rng.piece_size(dice.len()), 1);
        let groups = self.solid(groups);
        let moving = self.clusters.len() - self.frozen;
        if groups.len() < 2 || moving + groups.len() - 1 > MAX_BODIES {
            return;
        }
        self.breaks += 1;
        let old = self.clusters.swap_remove(index);
        if index < self.clusters.len() {
            for &d in &self.clusters[index].dice {
                self.owner[d as usize] = index as u32;
            }
        }
        let rb = &physics.bodies[old.handle];
        let pose = pane_pose(rb.position(), old.origin);
        let centre = rb.center_of_mass();
        let motion = (rb.linvel(), rb.angvel());
        physics.remove_body(old.handle);
        for dice in groups {
            let Some((origin, _, _)) = self.shape_of(&dice) else {
                continue;
            };
            let at = pose.transform_point(Vector::new(origin.x as f32, origin.y as f32, 0.0));
            let mut away = at - centre;
            away.y = 0.0;
            let scatter = away.normalize_or_zero() * (SCATTER * change);
            let velocity = Velocity {
                linear: motion.0 + motion.1.cross(at - centre) + scatter,
                angular: motion.1,
            };
            self.insert(physics, dice, &pose, velocity, true, s);
        }
    }

    /// `groups` with each group that makes no solid (a sliver die at the
    /// frame, whose prism is degenerate) joined to the one before it, or
    /// the one after it for the first: every die then has a body.
    fn solid(&self, groups: Vec<Vec<u32>>) -> Vec<Vec<u32>> {
        let mut kept: Vec<Vec<u32>> = Vec::with_capacity(groups.len());
        let mut pending: Vec<u32> = Vec::new();
        for mut group in groups {
            if self.shape_of(&group).is_none() {
                match kept.last_mut() {
                    Some(last) => last.extend(group),
                    None => pending.extend(group),
                }
                continue;
            }
            group.append(&mut pending);
            kept.push(group);
        }
        if let (Some(first), false) = (kept.first_mut(), pending.is_empty()) {
            first.extend(pending);
        }
        kept
    }

    /// The centre of mass (pane frame), mass properties and collider shape
    /// of a body of `dice`; `None` when they make no solid.
    fn shape_of(&self, dice: &[u32]) -> Option<(Point, MassProperties, SharedShape)> {
        let rings: Vec<Vec<Point>> = dice
            .iter()
            .map(|&d| self.rings[d as usize].clone())
            .collect();
        // Every die's ring is counter-clockwise, so as the "holes" of the
        // first their moments add: the mass of their union.
        let origin = centroid(rings.first()?, &rings[1..])?;
        let mass = prism_mass(
            &rings[0],
            &rings[1..],
            self.thickness,
            GLASS_DENSITY,
            origin,
        );
        let hull = hull(rings.iter().flatten().copied());
        let shape = convex_prism(&shrink(&hull, INSET, REACH), self.thickness, origin)?;
        Some((origin, mass, shape))
    }

    /// Makes a body of `dice` (pane frame mapped to the world by
    /// `pane_pose`) moving at `velocity`; returns its cluster index.
    fn insert(
        &mut self,
        physics: &mut PhysicsWorld,
        dice: Vec<u32>,
        pane_pose: &Pose,
        velocity: Velocity,
        landed: bool,
        s: &Settings,
    ) -> Option<usize> {
        let (origin, mass, shape) = self.shape_of(&dice)?;
        let at = pane_pose.transform_point(Vector::new(origin.x as f32, origin.y as f32, 0.0));
        let mut body = RigidBodyBuilder::dynamic()
            .pose(Pose::from_parts(at, pane_pose.rotation))
            .linvel(velocity.linear)
            .angvel(velocity.angular)
            .angular_damping(s.angular_damping)
            .build();
        let activation = body.activation_mut();
        activation.normalized_linear_threshold = s.sleep_speed / s.length_unit;
        activation.time_until_sleep = s.time_until_sleep;
        let collider = ColliderBuilder::new(shape)
            .mass_properties(mass)
            .contact_skin(s.contact_skin)
            .friction(GLASS_FRICTION as f32)
            .restitution(GLASS_RESTITUTION as f32)
            .collision_groups(groups(landed));
        let (handle, co) = physics.insert(body, collider);
        let reach = floor::reach(
            physics.colliders[co].shape(),
            physics.bodies[handle].local_center_of_mass(),
        );
        let index = self.clusters.len();
        for &d in &dice {
            self.owner[d as usize] = index as u32;
        }
        self.clusters.push(Cluster {
            dice,
            origin,
            handle,
            landed,
            reach,
            still: 0,
        });
        Some(index)
    }

    /// Finds the neighbours of dice `first..` among themselves (two dice
    /// sharing an edge, its ends bit for bit as the arrangement gives
    /// them).
    fn link(&mut self, first: usize) {
        let mut edges: HashMap<[u64; 4], u32> = HashMap::new();
        let key = |a: Point, b: Point| [a.x.to_bits(), a.y.to_bits(), b.x.to_bits(), b.y.to_bits()];
        self.neighbours.resize(self.ids.len(), Vec::new());
        for d in first..self.ids.len() {
            let ring = &self.rings[d];
            for (i, &a) in ring.iter().enumerate() {
                let b = ring[(i + 1) % ring.len()];
                if let Some(&other) = edges.get(&key(b, a)) {
                    self.neighbours[d].push(other);
                    self.neighbours[other as usize].push(d as u32);
                } else {
                    edges.insert(key(a, b), d as u32);
                }
            }
        }
        for n in &mut self.neighbours[first..] {
            n.sort_unstable();
            n.dedup();
        }
    }

    /// Splits the dice of `set` into connected groups: from seeds in a
    /// random order, each grows breadth first through unclaimed neighbours
    /// in `set` up to a size drawn by `size`. A group smaller than `least`
    /// joins the group of its first neighbour in `set` that has one.
    fn grow(
        &mut self,
        set: &[u32],
        mut size: impl FnMut(&mut SplitMix) -> usize,
        least: usize,
    ) -> Vec<Vec<u32>> {
        self.generation += 2;
        let (free, claimed) = (self.generation, self.generation + 1);
        for &d in set {
            self.stamp[d as usize] = free;
        }
        let mut order = set.to_vec();
        self.rng.shuffle(&mut order);
        let mut group_of: HashMap<u32, usize> = HashMap::new();
        let mut groups: Vec<Vec<u32>> = Vec::new();
        let mut queue = VecDeque::new();
        for seed in order {
            if self.stamp[seed as usize] != free {
                continue;
            }
            let target = size(&mut self.rng).max(1);
            let mut group = vec![seed];
            self.stamp[seed as usize] = claimed;
            queue.clear();
            queue.push_back(seed);
            'grow: while let Some(d) = queue.pop_front() {
                for &n in &self.neighbours[d as usize] {
                    if group.len() >= target {
                        break 'grow;
                    }
                    if self.stamp[n as usize] == free {
                        self.stamp[n as usize] = claimed;
                        group.push(n);
                        queue.push_back(n);
                    }
                }
            }
            for &d in &group {
                group_of.insert(d, groups.len());
            }
            groups.push(group);
        }
        // Small groups join a neighbour's (in group order: deterministic).
        for g in 0..groups.len() {
            if groups[g].len() >= least || groups[g].is_empty() {
                continue;
            }
            let target = groups[g].iter().find_map(|&d| {
                self.neighbours[d as usize]
                    .iter()
                    .filter_map(|n| group_of.get(n).copied())
                    .find(|&h| h != g && !groups[h].is_empty())
            });
            if let Some(h) = target {
                let moved = std::mem::take(&mut groups[g]);
                for &d in &moved {
                    group_of.insert(d, h);
                }
                groups[h].extend(moved);
            }
        }
        groups.retain(|g| !g.is_empty());
        groups
    }
}

/// A body's velocity at its creation.
struct Velocity {
    linear: Vector,
    angular: Vector,
}

/// The pose that maps the pane frame to the world, of a body whose origin
/// is the pane's point `origin`.
pub(crate) fn pane_pose(pose: &Pose, origin: Point) -> Pose {
    let o = Vector::new(origin.x as f32, origin.y as f32, 0.0);
    Pose::from_parts(pose.translation - pose.rotation * o, pose.rotation)
}

/// The convex hull of `points`, counter-clockwise, collinear points
/// dropped (Andrew's monotone chain, f64).
fn hull(points: impl Iterator<Item = Point>) -> Vec<Point> {
    let mut p: Vec<Point> = points.collect();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross =
        |o: Point, a: Point, b: Point| (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    let mut h: Vec<Point> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &Point>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// SplitMix64: a small, fast, portable stream of random bits.
#[derive(Default)]
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A whole number between `lo` and `hi`, log-uniform.
    fn log_uniform([lo, hi]: [usize; 2]) -> impl Fn(&mut SplitMix) -> usize {
        move |rng| {
            let (a, b) = (libm::log(lo as f64), libm::log(hi as f64 + 1.0));
            (libm::exp(a + (b - a) * rng.unit()) as usize).clamp(lo, hi)
        }
    }

    /// The size of a piece of a breaking cluster of `n` dice: log-uniform
    /// from a single die to a third of the cluster.
    fn piece_size(&mut self, n: usize) -> usize {
        Self::log_uniform([1, (n / 3).max(1)])(self)
    }

    /// A small spin about the pane's in-plane axes, rad/s.
    fn spin(&mut self) -> Vector {
        let mut w = || (2.0 * self.unit() - 1.0) as f32 * crate::material::MAX_SPIN as f32;
        Vector::new(w(), w(), 0.0)
    }

    /// Shuffles `v` (Fisher–Yates).
    fn shuffle(&mut self, v: &mut [u32]) {
        for i in (1..v.len()).rev() {
            let j = (self.next() % (i as u64 + 1)) as usize;
            v.swap(i, j);
        }
    }
}

fn vec3(v: [f64; 3]) -> Vector {
    Vector::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn hull_is_counter_clockwise_without_inner_or_collinear_points() {
        let h = hull(
            [
                p(0., 0.),
                p(1., 0.),
                p(0.5, 0.),
                p(1., 1.),
                p(0., 1.),
                p(0.5, 0.5),
            ]
            .into_iter(),
        );
        assert_eq!(h, vec![p(0., 0.), p(1., 0.), p(1., 1.), p(0., 1.)]);
    }

    #[test]
    fn the_mass_of_two_dice_is_the_sum_of_theirs() {
        let a = vec![p(0., 0.), p(0.01, 0.), p(0.01, 0.01), p(0., 0.01)];
        let b = vec![p(0.01, 0.), p(0.03, 0.), p(0.03, 0.01), p(0.01, 0.01)];
        let t = 0.006;
        let o = centroid(&a, std::slice::from_ref(&b)).unwrap();
        // The union is 0.03 × 0.01: centre (0.015, 0.005).
        assert!((o.x - 0.015).abs() < 1e-12 && (o.y - 0.005).abs() < 1e-12);
        let both = prism_mass(&a, std::slice::from_ref(&b), t, 2500.0, o);
        let union = vec![p(0., 0.), p(0.03, 0.), p(0.03, 0.01), p(0., 0.01)];
        let one = prism_mass(&union, &[], t, 2500.0, o);
        assert!((both.mass() - one.mass()).abs() < 1e-9);
        assert!((both.principal_inertia() - one.principal_inertia()).length() < 1e-12);
    }

    #[test]
    fn log_uniform_sizes_stay_in_their_bounds() {
        let mut rng = SplitMix(7);
        let draw = SplitMix::log_uniform(FIRST_SIZES);
        let sizes: Vec<usize> = (0..1000).map(|_| draw(&mut rng)).collect();
        assert!(sizes.iter().all(|s| (40..=160).contains(s)));
        assert!(sizes.contains(&40) && sizes.contains(&160));
    }
}
