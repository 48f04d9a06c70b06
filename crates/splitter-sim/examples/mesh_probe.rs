//! Shards of a tilted pane falling onto triangle meshes (no plane, so no
//! floor guard): how deep a true corner goes under the mesh surface during
//! the fall and at the end, and how many shards fell through:
//! `cargo run --release -p splitter-sim --example mesh_probe`.
//! SCENE=floor (a two-triangle floor mesh) | box (a closed box mesh under
//! part of the pane over that floor mesh); V=m/s, SEED=n, SECONDS=s, and
//! the settings' knobs of `common/knobs.rs`; TRACE=1 prints every step a
//! corner is more than 0.5 mm under a mesh.

use splitter::{Fracture, Glass, Model, Pane, Point, Strike};
use splitter_sim::{Environment, PanePose, TriangleMesh, World};

#[path = "common/knobs.rs"]
mod knobs;
use knobs::env;

/// The box mesh: centre and half extents, metres.
const BOX: ([f64; 3], [f64; 3]) = ([-0.4, 0.15, -0.7], [0.5, 0.15, 0.4]);

fn main() {
    let s = knobs::settings();
    let scene = std::env::var("SCENE").unwrap_or_else(|_| "floor".into());
    let v: f64 = env("V").unwrap_or(30.0);
    let seed: u64 = env("SEED").unwrap_or(2);
    let seconds: usize = env("SECONDS").unwrap_or(6);
    let trace = env::<u8>("TRACE").is_some_and(|t| t != 0);
    let glass = match std::env::var("GLASS").as_deref() {
        Ok("tempered") => Glass::Tempered,
        Ok("laminated") => Glass::Laminated,
        _ => Glass::Annealed,
    };
    let mut env_ = Environment {
        meshes: vec![floor_mesh()],
        ..Environment::default()
    };
    if scene == "box" {
        env_.meshes.push(box_mesh(BOX.0, BOX.1));
    }
    let pane = Pane::default().with_glass(glass);
    let mut world = World::in_environment(&pane, tilted(), &env_, s).unwrap();
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    let strike = Strike::new(Point::new(0.55, 0.8), v, seed);
    fracture.strike(&strike).unwrap();
    let n = world.struck(&mut fracture, &strike);
    let mut deepest = 0.0f64;
    let mut deepest_at = 0;
    for step in 1..=seconds * 60 {
        world.step();
        for i in 0..n {
            let d = depth(&world, &fracture, i, scene == "box");
            if trace && d > 5e-4 && d < 0.5 {
                let m = world.motion(i).unwrap();
                let c = world.center_of_mass(i).unwrap();
                println!(
                    "  step {step} body {i}: corner {d:.4} m under, centre y {:.4}, v {:?}, w {:?}, asleep {}",
                    c[1], m.linvel, m.angvel, m.sleeping
                );
            }
            if d > deepest {
                deepest = d;
                deepest_at = step;
            }
        }
    }
    let mut through = 0;
    let mut end_deepest = 0.0f64;
    for i in 0..n {
        let d = depth(&world, &fracture, i, scene == "box");
        end_deepest = end_deepest.max(d);
        if d > 1e-3 {
            let m = world.motion(i).unwrap();
            println!(
                "  at the end body {i}: corner {d:.4} m under, centre {:?}, v {:?}, w {:?}, asleep {}",
                world.center_of_mass(i).unwrap(),
                m.linvel,
                m.angvel,
                m.sleeping
            );
        }
        let c = world.center_of_mass(i).unwrap();
        if c[1] < -0.01 {
            through += 1;
        }
    }
    println!(
        "{scene} {v} m/s seed {seed}: {n} bodies, {} asleep, {through} fell through; deepest corner under a mesh during the fall {:.4} m (step {deepest_at}), at the end {:.4} m",
        world.sleeping_count(),
        deepest,
        end_deepest
    );
}

/// How deep body `i`'s deepest true corner lies under the floor mesh
/// (y = 0) or inside the box mesh, metres (0 when none is).
fn depth(world: &World, fracture: &Fracture, i: usize, with_box: bool) -> f64 {
    let id = world.bodies()[i].fragment_id;
    let f = fracture.fallen().iter().find(|f| f.id == id).unwrap();
    let motion = world.motion(i).unwrap();
    let h = 0.5 * fracture.pane().thickness;
    let mut deepest = 0.0f64;
    for p in &f.outer {
        for z in [-h, h] {
            let c = motion.apply([p.x, p.y, z]);
            deepest = deepest.max(-c[1]);
            if with_box {
                let (centre, half) = BOX;
                let inside = (0..3)
                    .map(|k| half[k] - (c[k] - centre[k]).abs())
                    .fold(f64::INFINITY, f64::min);
                deepest = deepest.max(inside);
            }
        }
    }
    deepest
}

/// The pane frame turned 35° about world y, then tilted back 20° about
/// its own x, at (−0.5, 0.9, 0.2).
fn tilted() -> PanePose {
    let (a, b) = (0.5 * 35f64.to_radians(), 0.5 * (-20f64).to_radians());
    let (qy, qx) = ([0.0, a.sin(), 0.0, a.cos()], [b.sin(), 0.0, 0.0, b.cos()]);
    let [ax, ay, az, aw] = qy;
    let [bx, by, bz, bw] = qx;
    PanePose {
        position: [-0.5, 0.9, 0.2],
        rotation: [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
    }
}

/// A 10 m square floor at y = 0 of two triangles facing +y.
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

/// A closed axis-aligned box of 12 triangles facing outwards.
fn box_mesh(c: [f64; 3], h: [f64; 3]) -> TriangleMesh {
    let vertices = (0..8)
        .map(|k| {
            let s = |bit: usize| if k >> bit & 1 == 1 { 1.0 } else { -1.0 };
            [c[0] + s(0) * h[0], c[1] + s(1) * h[1], c[2] + s(2) * h[2]]
        })
        .collect();
    // Corner k has x from bit 0, y from bit 1, z from bit 2.
    let vertices: Vec<[f64; 3]> = vertices;
    // Each face's two triangles, then turned to face outwards.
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
            let u = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
            let w = [r[0] - p[0], r[1] - p[1], r[2] - p[2]];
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
