//! A World in the user's environment: the room given as an environment
//! moves the shards exactly as the room does; a tilted pane struck over a
//! floor box and a plane drops every shard onto them; the same inputs give
//! the same poses twice; bad environments are errors; shards rest on
//! triangle meshes (a two-triangle floor, a box) as on a plane; a tilted
//! tempered pane's dice start on the posed pane and land on the floor.

use splitter::{Fracture, Glass, Model, Pane, Strike};
use splitter_sim::{
    Environment, EnvironmentError, PanePose, Plane, Settings, StaticBox, TriangleMesh, World,
};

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

#[test]
fn a_tilted_tempered_pane_drops_its_dice_from_the_pane_onto_the_floor() {
    let mut pane = Pane::new(0.6, 0.6, 0.006);
    pane.glass = Glass::Tempered;
    let floor = Environment {
        planes: vec![Plane {
            point: [0.0, 0.0, 0.0],
            normal: [0.0, 1.0, 0.0],
        }],
        ..Environment::default()
    };
    let pose = tilted();
    let mut world = World::in_environment(&pane, pose, &floor, Settings::default()).unwrap();
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    let strike = Strike::new(pane.center(), 100.0, 1);
    fracture.strike(&strike).unwrap();
    let dice = world.struck(&mut fracture, &strike);
    assert!(dice > 1000 && world.cluster_count() > 20, "{dice} dice");
    // The dice start in the posed pane, turned as it is, leave through its
    // back and spin about its in-plane axes only.
    let normal = rotate(pose.rotation, [0.0, 0.0, 1.0]);
    let dot = |a: [f64; 3], b: [f64; 3]| (0..3).map(|k| a[k] * b[k]).sum::<f64>();
    for i in 0..dice {
        let m = world.die_motion(i).unwrap();
        let t = m.translation.map(f64::from);
        let q = m.rotation.map(f64::from);
        let same_turn = (0..4).all(|k| (q[k] - pose.rotation[k]).abs() < 1e-5);
        assert!(
            same_turn,
            "die {i} turned {q:?}, the pane {:?}",
            pose.rotation
        );
        assert!(
            (0..3).all(|k| (t[k] - pose.position[k]).abs() < 1e-5),
            "die {i}'s pane frame at {t:?}"
        );
        let along = dot(m.linvel.map(f64::from), normal);
        assert!(
            along < -0.4,
            "die {i} leaves at {along} m/s along the normal"
        );
        let spin = dot(m.angvel.map(f64::from), normal);
        assert!(
            spin.abs() < 1e-3,
            "die {i} spins {spin} rad/s about the normal"
        );
    }
    for _ in 0..5 * 60 {
        world.step();
    }
    let (mut lowest, mut on_floor) = (f64::INFINITY, 0);
    for i in 0..dice {
        let (lo, hi) = world.die_extent(i).unwrap();
        lowest = lowest.min(lo[1]);
        if hi[1] < 0.1 {
            on_floor += 1;
        }
    }
    assert!(
        on_floor * 10 > dice * 9,
        "{on_floor} of {dice} dice on the floor"
    );
    // The floor guard's bound for dice (tests/dice.rs).
    assert!(lowest > -2.5e-3, "a die {lowest} m under the floor");
}

/// A 10 m square floor mesh at y = 0: two triangles facing +y.
fn floor_mesh() -> TriangleMesh {
    TriangleMesh {
        vertices: vec![
            [-5.0, 0.0, -5.0],
            [5.0, 0.0, -5.0],
            [5.0, 0.0, 5.0],
            [-5.0, 0.0, 5.0],
        ],
        indices: vec![[0, 2, 1], [0, 3, 2]],
    }
}

/// The box mesh of [`box_mesh`]: centre and half extents, metres (under
/// part of the tilted pane, 0.3 m high).
const BOX: ([f64; 3], [f64; 3]) = ([-0.4, 0.15, -0.7], [0.5, 0.15, 0.4]);

/// The closed box [`BOX`] as 12 triangles facing outwards.
fn box_mesh() -> TriangleMesh {
    let (c, h) = BOX;
    // Corner k takes x from bit 0, y from bit 1, z from bit 2.
    let vertices: Vec<[f64; 3]> = (0..8)
        .map(|k| [0, 1, 2].map(|a| c[a] + if k >> a & 1 == 1 { h[a] } else { -h[a] }))
        .collect();
    let faces = [
        [0, 2, 6, 4],
        [1, 3, 7, 5],
        [0, 1, 5, 4],
        [2, 3, 7, 6],
        [0, 1, 3, 2],
        [4, 5, 7, 6],
    ];
    let mut indices = Vec::new();
    for [a, b, d, e] in faces {
        for mut t in [[a, b, d], [a, d, e]] {
            let [p, q, r] = t.map(|k: u32| vertices[k as usize]);
            let (u, w) = (
                [0, 1, 2].map(|k| q[k] - p[k]),
                [0, 1, 2].map(|k| r[k] - p[k]),
            );
            let n = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            let out: f64 = (0..3)
                .map(|k| n[k] * (p[k] + q[k] + r[k] - 3.0 * c[k]))
                .sum();
            if out < 0.0 {
                t.swap(1, 2);
            }
            indices.push(t);
        }
    }
    TriangleMesh { vertices, indices }
}

/// How far point `c` lies under the floor mesh (y = 0) or, `with_box`,
/// inside the box mesh, metres (0 or less: outside both).
fn depth_under_meshes(c: [f64; 3], with_box: bool) -> f64 {
    let mut depth = -c[1];
    if with_box {
        let (centre, half) = BOX;
        let inside = (0..3)
            .map(|k| half[k] - (c[k] - centre[k]).abs())
            .fold(f64::INFINITY, f64::min);
        depth = depth.max(inside);
    }
    depth
}

/// The tilted pane struck over meshes only (no plane, so no floor guard):
/// after 6 s no true corner of a shard lies more than 1 mm under a mesh
/// surface, none fell through, and every shard lies on a mesh.
fn shards_rest_on(meshes: Vec<TriangleMesh>) {
    let with_box = meshes.len() > 1;
    let environment = Environment {
        meshes,
        ..Environment::default()
    };
    let pane = Pane::default();
    let mut world =
        World::in_environment(&pane, tilted(), &environment, Settings::default()).unwrap();
    assert!(!world.settings().floor_guard, "no plane: no guard");
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    let strike = Strike::new(splitter::Point::new(0.55, 0.8), 30.0, 2);
    fracture.strike(&strike).unwrap();
    let n = world.struck(&mut fracture, &strike);
    assert!(n > 50, "{n} pieces fell");
    let h = 0.5 * pane.thickness;
    let corners = |world: &World, i: usize| {
        let id = world.bodies()[i].fragment_id;
        let f = fracture.fallen().iter().find(|f| f.id == id).unwrap();
        let m = world.motion(i).unwrap();
        f.outer
            .iter()
            .flat_map(|p| [-h, h].map(|z| m.apply([p.x, p.y, z])))
            .collect::<Vec<_>>()
    };
    for _ in 0..6 * 60 {
        world.step();
    }
    let mut on_box = 0;
    for i in 0..n {
        let c = world.center_of_mass(i).unwrap();
        assert!(c[1] > 0.0, "body {i} fell through, now at {c:?}");
        assert!(c[1] < 0.32, "body {i} still up at {c:?}");
        let deepest = corners(&world, i)
            .into_iter()
            .map(|c| depth_under_meshes(c, with_box))
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(deepest < 1e-3, "body {i}'s corner {deepest} m under a mesh");
        if c[1] > 0.29 {
            on_box += 1;
        }
    }
    if with_box {
        assert!(on_box > 0 && on_box < n, "{on_box} of {n} on the box");
    }
}

#[test]
fn shards_rest_on_a_two_triangle_floor_mesh_as_on_a_plane() {
    shards_rest_on(vec![floor_mesh()]);
}

#[test]
fn shards_rest_on_a_box_mesh_and_a_floor_mesh() {
    shards_rest_on(vec![floor_mesh(), box_mesh()]);
}
