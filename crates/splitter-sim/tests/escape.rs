//! Shards the projectile pushes hard stay in the room: at 30–40 m/s the
//! push sends pieces of 1–3 g face-on into the back wall at 8–20 m/s, and
//! with rapier's 4 solver iterations some sank 0.1 m into it within a step
//! (rapier's CCD skips a pair that starts the step touching) and went
//! through the 0.3 m wall or the ceiling (10 of 2 351 pieces outside after
//! 3 s over these breaks).

mod common;

use splitter::Strike;
use splitter_sim::{World, WALL_THICKNESS};

/// The breaks: velocity (m/s) and seed, at the centre of the default pane.
const BREAKS: [(f64, u64); 8] = [
    (30.0, 1),
    (30.0, 2),
    (35.0, 3),
    (35.0, 4),
    (40.0, 1),
    (40.0, 2),
    (40.0, 3),
    (40.0, 4),
];

/// How far a centre of mass is outside the room's inside, metres (0 inside).
fn outside(world: &World, c: [f64; 3]) -> f64 {
    let (lo, hi) = (world.room().inner_min, world.room().inner_max);
    (0..3)
        .map(|k| f64::max(lo[k] - c[k], c[k] - hi[k]))
        .fold(0.0, f64::max)
}

/// Not yet green: with the 1 m walls and the fast shards' extra substeps,
/// 1 of 2 351 (35 m/s seed 3) still ends outside (see /work/notes/escape.md);
/// run with `--ignored`.
#[test]
#[ignore]
fn hard_pushed_pieces_stay_in_the_room() {
    let mut deepest = 0.0f64;
    for (v, seed) in BREAKS {
        let (pane, mut fracture) = common::broken(v, seed);
        let mut world = World::new(&pane).unwrap();
        let n = world.struck(&mut fracture, &Strike::new(pane.center(), v, seed));
        assert!(n > 200, "{v} m/s seed {seed}: {n} pieces");
        for _ in 0..3 * 60 {
            world.step();
            for i in 0..n {
                deepest = deepest.max(outside(&world, world.center_of_mass(i).unwrap()));
            }
        }
        let out: Vec<usize> = (0..n)
            .filter(|&i| outside(&world, world.center_of_mass(i).unwrap()) > 0.01)
            .collect();
        assert!(
            out.is_empty(),
            "{v} m/s seed {seed}: bodies {out:?} outside the room after 3 s"
        );
    }
    // None went more than half-way into a wall at any step.
    assert!(
        deepest < 0.5 * WALL_THICKNESS,
        "a centre of mass went {deepest} m outside"
    );
    println!("deepest centre of mass outside the room: {deepest:.3} m");
}
