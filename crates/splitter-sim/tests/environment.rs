//! A World in the user's environment: the room given as an environment
//! moves the shards exactly as the room does; a tilted pane struck over a
//! floor box and a plane drops every shard onto them; the same inputs give
//! the same poses twice; bad environments are errors. (Triangle meshes:
//! see `TriangleMesh`'s docs; a floor mesh still lets a few resting
//! shards sink through.)

use splitter::{Fracture, Model, Pane, Strike};
use splitter_sim::{Environment, EnvironmentError, PanePose, Plane, Settings, StaticBox, World};

const IDENTITY: [f64; 4] = [0.0, 0.0, 0.0, 1.0];

/// The pane frame turned 35° about world y, then tilted back 20° about
/// its own x (the quaternion product y · x), at (−0.5, 0.9, 0.2).
fn tilted() -> PanePose {
    let (a, b) = (0.5 * 35f64.to_radians(), 0.5 * (-20f64).to_radians());
    let (qy, qx) = ([0.0, a.sin(), 0.0, a.cos()], [b.sin(), 0.0, 0.0, b.cos()]);
    PanePose {
        position: [-0.5, 0.9, 0.2],
        rotation: multiply(qy, qx),
    }
}

fn multiply(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// The floor plane y = 0 and, on it, a 0.2 m high box turned 30° about y
/// under part of the pane.
fn floor_and_box() -> Environment {
    let h = 0.5 * 30f64.to_radians();
    Environment {
        boxes: vec![StaticBox {
            center: [-0.45, 0.1, -0.85],
            half_extents: [0.5, 0.1, 0.4],
            rotation: [0.0, h.sin(), 0.0, h.cos()],
        }],
        planes: vec![Plane {
            point: [0.0, 0.0, 0.0],
            normal: [0.0, 1.0, 0.0],
        }],
        ..Environment::default()
    }
}

/// The default pane struck at 30 m/s off centre, followed by `world`.
fn strike(world: &mut World, pane: &Pane) -> usize {
    let mut fracture = Fracture::new(pane, &Model::splitter_2004()).unwrap();
    let strike = Strike::new(splitter::Point::new(0.55, 0.8), 30.0, 2);
    fracture.strike(&strike).unwrap();
    world.struck(&mut fracture, &strike)
}

fn transforms_after(world: &mut World, steps: usize) -> Vec<f32> {
    for _ in 0..steps {
        world.step();
    }
    let mut t = Vec::new();
    world.transforms_into(&mut t);
    t
}

#[test]
fn the_room_given_as_an_environment_moves_the_shards_exactly_as_the_room_does() {
    let pane = Pane::default();
    let settings = Settings {
        floor_guard: false,
        ..Settings::default()
    };
    let mut room = World::with_settings(&pane, settings).unwrap();
    let environment = Environment {
        boxes: room
            .room()
            .boxes
            .iter()
            .map(|b| StaticBox {
                center: b.center,
                half_extents: b.half_extents,
                rotation: IDENTITY,
            })
            .collect(),
        ..Environment::default()
    };
    let pose = PanePose::at(room.room().pane_origin);
    let mut user = World::in_environment(&pane, pose, &environment, settings).unwrap();
    let n = strike(&mut room, &pane);
    assert!(n > 50, "{n} pieces fell");
    assert_eq!(strike(&mut user, &pane), n);
    assert_eq!(
        transforms_after(&mut room, 180),
        transforms_after(&mut user, 180)
    );
}

#[test]
fn a_tilted_pane_drops_every_shard_onto_the_floor_and_the_box() {
    let pane = Pane::default();
    let mut world =
        World::in_environment(&pane, tilted(), &floor_and_box(), Settings::default()).unwrap();
    assert!(
        world.settings().floor_guard,
        "the guard keeps to the plane y = 0"
    );
    let n = strike(&mut world, &pane);
    assert!(n > 50, "{n} pieces fell");
    // Every piece leaves through the pane's back, turned with the pane.
    let back = tilted().rotation;
    let normal = rotate(back, [0.0, 0.0, 1.0]);
    for i in 0..n {
        let v = world.motion(i).unwrap().linvel.map(f64::from);
        let along: f64 = (0..3).map(|k| v[k] * normal[k]).sum();
        assert!(
            along < -0.4,
            "body {i} leaves at {along} m/s along the normal"
        );
    }
    let (mut lowest, mut on_box) = (f64::INFINITY, 0);
    for _ in 0..6 * 60 {
        world.step();
        for i in 0..n {
            lowest = lowest.min(world.lowest_point(i).unwrap());
        }
    }
    for i in 0..n {
        let low = world.lowest_point(i).unwrap();
        // The room's bound (tests/fall.rs): the guard lets a corner 1 mm
        // deep alone, and the solver's overlap comes on top.
        assert!(low > -3e-3, "body {i} ends {low} m under the floor");
        let c = world.center_of_mass(i).unwrap();
        assert!(c[1] < 0.3, "body {i} still up at {c:?}");
        if (low - 0.2).abs() < 5e-3 {
            on_box += 1;
        }
    }
    assert!(lowest > -0.02, "a corner went {lowest} m under the floor");
    assert!(on_box > 0, "no piece lies on the box");
    assert!(on_box < n, "every piece lies on the box");
}

#[test]
fn the_same_inputs_give_the_same_poses() {
    let pane = Pane::default();
    let env = floor_and_box();
    let run = || {
        let mut world = World::in_environment(&pane, tilted(), &env, Settings::default()).unwrap();
        strike(&mut world, &pane);
        transforms_after(&mut world, 150)
    };
    let (a, b) = (run(), run());
    assert!(!a.is_empty());
    assert_eq!(
        a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

#[test]
fn bad_environments_and_poses_are_errors() {
    let pane = Pane::default();
    let ok = Settings::default();
    let bad_pose = PanePose {
        position: [0.0, f64::NAN, 0.0],
        rotation: IDENTITY,
    };
    let e = World::in_environment(&pane, bad_pose, &Environment::default(), ok);
    assert!(matches!(e, Err(EnvironmentError::NotFinite { .. })));
    let skew = PanePose {
        position: [0.0; 3],
        rotation: [0.0, 0.0, 0.0, 0.5],
    };
    let e = World::in_environment(&pane, skew, &Environment::default(), ok)
        .err()
        .unwrap();
    assert!(e.to_string().contains("pose.rotation"), "{e}");
    let mut env = floor_and_box();
    env.boxes[0].half_extents[2] = -0.1;
    let e = World::in_environment(&pane, tilted(), &env, ok)
        .err()
        .unwrap();
    assert!(e.to_string().contains("boxes[0].halfExtents[2]"), "{e}");
    let e = World::in_environment(&Pane::new(0.0, 1.0, 0.006), tilted(), &floor_and_box(), ok);
    assert!(matches!(e, Err(EnvironmentError::Invalid(_))));
}

fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let r = multiply(
        multiply(q, [v[0], v[1], v[2], 0.0]),
        [-q[0], -q[1], -q[2], q[3]],
    );
    [r[0], r[1], r[2]]
}
