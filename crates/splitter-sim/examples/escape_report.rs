//! Counts the shards whose centre of mass leaves the room's inside, and
//! prints, for each, the step it left, where and how fast:
//! `cargo run --release -p splitter-sim --example escape_report`.
//! Settings from the environment (`common/knobs.rs`), and SECONDS=s (default 3), BREAKS="v:seed,…" (default 30–40 m/s, seeds 1–4,
//! at the centre of the default pane).

use splitter::{Fracture, Model, Pane, Strike};
use splitter_sim::World;

#[path = "common/knobs.rs"]
mod knobs;
use knobs::env;

fn main() {
    let s = knobs::settings();
    let quiet = env::<u8>("QUIET") == Some(1);
    let seconds: f64 = env("SECONDS").unwrap_or(3.0);
    let breaks: Vec<(f64, u64)> = std::env::var("BREAKS")
        .unwrap_or_else(|_| "30:1,30:2,35:3,35:4,40:1,40:2,40:3,40:4".into())
        .split(',')
        .filter_map(|b| {
            let (v, seed) = b.split_once(':')?;
            Some((v.parse().ok()?, seed.parse().ok()?))
        })
        .collect();
    let (mut total, mut out, mut ended) = (0, 0, 0);
    for (v, seed) in breaks {
        let pane = Pane::default();
        let strike = Strike::new(pane.center(), v, seed);
        let mut fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
        let mut world = World::with_settings(&pane, s).unwrap();
        let n = world.struck(&mut fracture, &strike);
        let (lo, hi) = (world.room().inner_min, world.room().inner_max);
        let outside = |c: [f64; 3]| (0..3).any(|k| c[k] < lo[k] - 0.01 || c[k] > hi[k] + 0.01);
        let mut left = vec![false; n];
        let mut prev: Vec<[f64; 3]> = (0..n).map(|i| world.center_of_mass(i).unwrap()).collect();
        let mut prev_v: Vec<[f32; 3]> = (0..n).map(|i| world.motion(i).unwrap().linvel).collect();
        for step in 1..=(seconds * 60.0) as usize {
            world.step();
            for i in 0..n {
                let c = world.center_of_mass(i).unwrap();
                let m = world.motion(i).unwrap();
                if env::<usize>("TRACE") == Some(i) {
                    println!(
                        "  step {step}: com {c:.4?} v {:.2?} w {:.1?} asleep {}",
                        m.linvel, m.angvel, m.sleeping
                    );
                }
                if !left[i] && outside(c) {
                    left[i] = true;
                    if quiet {
                        continue;
                    }
                    let w = m.angvel.map(|x| x * x).iter().sum::<f32>().sqrt();
                    println!(
                        "{v} m/s seed {seed}: body {i} ({:.2} g) out at step {step}: com {:.3?} -> {:.3?}, v before {:.2?}, v after {:.2?}, |w| {w:.1}",
                        world.bodies()[i].mass * 1e3,
                        prev[i],
                        c,
                        prev_v[i],
                        m.linvel
                    );
                }
                prev[i] = c;
                prev_v[i] = m.linvel;
            }
        }
        let o = left.iter().filter(|&&l| l).count();
        let end = (0..n)
            .filter(|&i| outside(world.center_of_mass(i).unwrap()))
            .count();
        println!("{v} m/s seed {seed}: {o} of {n} left the room within {seconds} s, {end} outside at the end, {} asleep", world.sleeping_count());
        total += n;
        out += o;
        ended += end;
    }
    println!("all: {out} of {total} left the room, {ended} outside at the end");
}
