//! How deep released neighbours go into each other in the first steps
//! after a strike, and how fast the push spins them:
//! `cargo run --release -p splitter-sim --example release_report`.
//! Settings from the environment (`common/knobs.rs`; e.g. CONTACTS=0 for
//! the release's own kinematics), and STEPS=n (default 3), ONLY=i.
//! Per break: the largest spin after the strike (rad/s), how many spin
//! faster than 10 rad/s, and the deepest shard–shard overlap (mm, from the
//! poses and colliders, `World::overlaps`) after each step.

use splitter::{Fracture, Glass, Model, Pane, Strike};
use splitter_sim::World;

#[path = "common/knobs.rs"]
mod knobs;
use knobs::env;

fn main() {
    let s = knobs::settings();
    let steps: usize = env("STEPS").unwrap_or(3);
    let only: Option<usize> = env("ONLY");
    let breaks: &[(f64, u64, Glass)] = &[
        (20.0, 2, Glass::Annealed),
        (30.0, 1, Glass::Annealed),
        (60.0, 3, Glass::Annealed),
        (25.0, 11, Glass::Annealed),
        (50.0, 9, Glass::Laminated),
    ];
    for (index, &(v, seed, glass)) in breaks.iter().enumerate() {
        if only.is_some_and(|o| o != index) {
            continue;
        }
        let pane = Pane::default().with_glass(glass);
        let strike = Strike::new(pane.center(), v, seed);
        let mut fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
        let mut world = World::with_settings(&pane, s).unwrap();
        let n = world.struck(&mut fracture, &strike);
        let spins: Vec<f32> = (0..n)
            .map(|i| {
                let w = world.motion(i).unwrap().angvel;
                w.iter().map(|x| x * x).sum::<f32>().sqrt()
            })
            .collect();
        let fastest = spins.iter().copied().fold(0.0, f32::max);
        let fast = spins.iter().filter(|&&w| w > 10.0).count();
        let mut line =
            format!("{v} m/s seed {seed} {glass:?}: {n} pieces, spin max {fastest:.1} rad/s, {fast} over 10; overlap mm by step:");
        for k in 1..=steps {
            world.step();
            let o = world.overlaps();
            line += &format!(" {k}: {:.2} {:?}", o.shard * 1e3, o.deepest_pair);
        }
        println!("{line}");
    }
}
