//! Minimal reproduction of big shards crossing when they land on each
//! other: a 30 × 20 cm glass plate, 6 mm thick, lies on the floor and an
//! equal plate falls onto it at 5 m/s (what a knocked-out shard reaches
//! from 1.3 m), tilted by a few angles. Each plate is a compound of two
//! triangular prisms (a shard's convex parts, with an inner edge) or
//! (`HULL=1`) one box. The rapier world has the `World`'s parameters
//! (1/60 s, length unit 0.5 m, 0.5 mm allowed error, 4 substeps).
//!
//! Prints, per angle, the deepest overlap of the two plates during the
//! fall and after 3 s, and whether both sleep. Knobs: `CCD=1` makes the
//! falling plate a bullet (rapier's full CCD: swept against moving
//! bodies too); `BOTH=1` makes both bullets; `SOFT_CCD=m`; `ITER=n`;
//! `SPEED=m/s`; `SKIN=m` (contact skin of every collider); `FREQ=Hz`
//! (rapier's `contact_softness` natural frequency); `DAMP`; `ERR=m`
//! (allowed overlap); `SUBSTEPS=n` (CCD); `POSE=1` prints the poses.

use rapier3d::parry::query;
use rapier3d::prelude::{
    ColliderBuilder, ColliderHandle, PhysicsWorld, Pose, RigidBodyBuilder, RigidBodyHandle,
    SharedShape, Vector,
};

fn env<T: std::str::FromStr>(name: &str) -> Option<T> {
    std::env::var(name).ok()?.parse().ok()
}

const THICK: f32 = 0.006;
const HALF: [f32; 2] = [0.15, 0.10];

/// The plate: two triangular prisms sharing the diagonal, or one box.
fn plate(hull: bool) -> SharedShape {
    let [hx, hz] = HALF;
    let t = 0.5 * THICK;
    if hull {
        return SharedShape::cuboid(hx, t, hz);
    }
    let prism = |tri: [[f32; 2]; 3]| {
        let pts: Vec<Vector> = tri
            .iter()
            .flat_map(|&[x, z]| [Vector::new(x, -t, z), Vector::new(x, t, z)])
            .collect();
        SharedShape::convex_hull(&pts).expect("prism")
    };
    let a = prism([[-hx, -hz], [hx, -hz], [hx, hz]]);
    let b = prism([[-hx, -hz], [hx, hz], [-hx, hz]]);
    SharedShape::compound(vec![(Pose::IDENTITY, a), (Pose::IDENTITY, b)])
}

struct Scene {
    world: PhysicsWorld,
    bodies: [RigidBodyHandle; 2],
    colliders: [ColliderHandle; 2],
}

fn scene(tilt_deg: f32, yaw_deg: f32, speed: f32) -> Scene {
    let hull = env::<u8>("HULL").unwrap_or(0) != 0;
    let ccd = env::<u8>("CCD").unwrap_or(0) != 0;
    let both = env::<u8>("BOTH").unwrap_or(0) != 0;
    let soft: f32 = env("SOFT_CCD").unwrap_or(0.0);
    let mut world = PhysicsWorld::new();
    let p = &mut world.integration_parameters;
    p.dt = 1.0 / 60.0;
    p.length_unit = 0.5;
    p.normalized_allowed_linear_error = 5e-4 / 0.5;
    p.num_solver_iterations = env("ITER").unwrap_or(4);
    p.max_ccd_substeps = env("SUBSTEPS").unwrap_or(1);
    if let Some(f) = env("FREQ") {
        p.contact_softness.natural_frequency = f;
    }
    if let Some(d) = env("DAMP") {
        p.contact_softness.damping_ratio = d;
    }
    if let Some(e) = env::<f32>("ERR") {
        p.normalized_allowed_linear_error = e / 0.5;
    }
    let skin: f32 = env("SKIN").unwrap_or(0.0);
    let floor = world.insert_body(RigidBodyBuilder::fixed());
    world.insert_collider(
        ColliderBuilder::cuboid(2.0, 0.15, 2.0)
            .translation(Vector::new(0.0, -0.15, 0.0))
            .friction(0.7)
            .restitution(0.1)
            .contact_skin(skin),
        Some(floor),
    );
    let glass = || {
        ColliderBuilder::new(plate(hull))
            .contact_skin(skin)
            .density(2500.0)
            .friction(0.6)
            .restitution(0.2)
    };
    let lying = RigidBodyBuilder::dynamic()
        .translation(Vector::new(0.0, 0.5 * THICK + 1e-4, 0.0))
        .ccd_enabled(both)
        .soft_ccd_prediction(soft);
    let (b0, c0) = world.insert(lying, glass());
    // The falling plate: tilted about x, turned about y, its lowest point
    // 2 cm above the lying plate, moving down at `speed`.
    let rot = rapier3d::math::Rotation::from_rotation_y(yaw_deg.to_radians())
        * rapier3d::math::Rotation::from_rotation_x(tilt_deg.to_radians());
    let drop = HALF[1] * tilt_deg.to_radians().sin().abs() + 0.5 * THICK;
    let falling = RigidBodyBuilder::dynamic()
        .pose(Pose::from_parts(
            Vector::new(0.03, THICK + 0.02 + drop, 0.02),
            rot,
        ))
        .linvel(Vector::new(0.0, -speed, 0.0))
        .ccd_enabled(ccd || both)
        .soft_ccd_prediction(soft);
    let (b1, c1) = world.insert(falling, glass());
    Scene {
        world,
        bodies: [b0, b1],
        colliders: [c0, c1],
    }
}

impl Scene {
    fn depth(&self) -> f32 {
        let w = &self.world;
        let [a, b] = self.bodies.map(|h| *w.bodies[h].position());
        let [ca, cb] = self.colliders.map(|h| &w.colliders[h]);
        match query::contact(&a, ca.shape(), &b, cb.shape(), 0.0) {
            Ok(Some(c)) if c.dist < 0.0 => -c.dist,
            _ => 0.0,
        }
    }
}

fn main() {
    let speed: f32 = env("SPEED").unwrap_or(5.0);
    println!("tilt yaw | deepest in fall mm | at 3 s mm | asleep");
    let mut worst = 0.0f32;
    for &tilt in &[0.0f32, 5.0, 15.0, 30.0, 60.0] {
        for &yaw in &[0.0f32, 40.0] {
            let mut s = scene(tilt, yaw, speed);
            let mut deepest = 0.0f32;
            for _ in 0..180 {
                s.world.step();
                deepest = deepest.max(s.depth());
            }
            let rest = s.depth();
            worst = worst.max(rest);
            let asleep = s
                .bodies
                .iter()
                .filter(|&&h| s.world.bodies[h].is_sleeping())
                .count();
            if env::<u8>("POSE").unwrap_or(0) != 0 {
                for h in s.bodies {
                    let rb = &s.world.bodies[h];
                    println!(
                        "  pose {:?} {:?}",
                        rb.position().translation,
                        rb.position().rotation
                    );
                }
            }
            println!(
                "{tilt:4} {yaw:4} | {:7.2} | {:7.2} | {asleep}/2",
                1e3 * deepest,
                1e3 * rest
            );
        }
    }
    println!("worst at rest {:.2} mm", 1e3 * worst);
}
