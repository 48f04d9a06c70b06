//! Breaks a few panes, lets them fall and prints what the fall tests check:
//! `cargo run --release -p splitter-sim --example fall_report`.
//! Settings from the environment for tuning (`common/knobs.rs`), and
//! MODE=strike|knock, BREAKS=n (how many of the list), ONLY=i (that break
//! alone), MAXS=s (longest run, seconds), TRACE=n (every n steps: the deepest
//! shard pair, how many are awake, the fastest). The last line counts the
//! breaks that hold the bounds (no shards overlapping > 1 mm at rest, all asleep within
//! 5 s of the last landing).

use splitter::{Fracture, Glass, Model, Pane, Point, Strike};
use splitter_sim::{Overlaps, Release, World};
use std::time::Instant;

#[path = "common/knobs.rs"]
mod knobs;
use knobs::env;

fn main() {
    let mut s = knobs::settings();
    let only: Option<usize> = env("ONLY");
    // TRACE=n: every n steps, the deepest shard pair and the fastest awake body.
    let trace: usize = env("TRACE").unwrap_or(0);
    let knock = std::env::var("MODE").map(|m| m == "knock").unwrap_or(false);
    if knock {
        s.release = Release::OnKnockOut;
    }
    let breaks: &[(f64, u64, Glass, usize)] = &[
        (20.0, 2, Glass::Annealed, 1),
        (30.0, 1, Glass::Annealed, 1),
        (60.0, 3, Glass::Annealed, 1),
        (40.0, 5, Glass::Annealed, 1),
        (25.0, 11, Glass::Annealed, 2),
        (45.0, 13, Glass::Annealed, 1),
        (35.0, 6, Glass::Annealed, 3),
        (50.0, 9, Glass::Laminated, 1),
        (60.0, 4, Glass::Laminated, 2),
        (40.0, 8, Glass::Laminated, 3),
        (30.0, 7, Glass::Annealed, 2),
        (55.0, 10, Glass::Laminated, 1),
    ];
    let n = env("BREAKS").unwrap_or(breaks.len());
    let mut all_ms = Vec::new();
    // The bounds, counted over the breaks run.
    let (mut runs, mut overlapping, mut settled, mut worst) = (0, 0, 0, Overlaps::default());
    for (index, &(v, seed, glass, strikes)) in breaks[..n].iter().enumerate() {
        if only.is_some_and(|o| o != index) {
            continue;
        }
        let pane = Pane::default().with_glass(glass);
        let model = Model::splitter_2004();
        let at = |k: usize| {
            let c = pane.center();
            Point::new(c.x + 0.17 * k as f64, c.y - 0.11 * k as f64)
        };
        let first = Strike::new(at(0), v, seed);
        let mut fracture = Fracture::of(&pane, &first, &model).unwrap();
        let mut world = World::with_settings(&pane, s).unwrap();
        let mut falling = world.struck(&mut fracture, &first);
        let mut ms = Vec::new();
        let mut lowest = f64::INFINITY;
        let mut landed: Vec<Option<usize>> = Vec::new();
        let mut step = 0;
        let mut all_asleep_at = None;
        let max = env::<usize>("MAXS").unwrap_or(40) * 60;
        while step < max {
            if step % 30 == 0 && step / 30 >= 1 && step / 30 < strikes {
                let k = step / 30;
                let strike = Strike::new(at(k), v, seed + k as u64);
                if fracture.strike(&strike).is_ok() {
                    falling += world.struck(&mut fracture, &strike);
                }
            }
            if knock && step == 30 * strikes {
                falling += world.knock_out(&mut fracture, [0.0, 0.0, -1.5]);
            }
            let t = Instant::now();
            world.step();
            ms.push(t.elapsed().as_secs_f64() * 1e3);
            step += 1;
            landed.resize(world.body_count(), None);
            for (i, l) in landed.iter_mut().enumerate() {
                let m = world.motion(i).unwrap();
                let y = m.translation[1] as f64;
                if l.is_none() && (m.sleeping || y < 0.6) {
                    *l = Some(step);
                }
            }
            let o = world.overlaps();
            lowest = lowest.min(-o.floor);
            if trace > 0 && step % trace == 0 {
                // The fastest awake body: its index, speed and spin.
                let fastest = (0..world.body_count())
                    .filter_map(|i| world.motion(i).map(|m| (i, m)))
                    .filter(|(_, m)| !m.sleeping)
                    .map(|(i, m)| {
                        let len = |v: [f32; 3]| v.iter().map(|c| c * c).sum::<f32>().sqrt();
                        (i, len(m.linvel), len(m.angvel))
                    })
                    .max_by(|a, b| a.1.total_cmp(&b.1));
                // The deepest pair's speeds, m/s (centre of mass).
                let pair_speeds = o.deepest_pair.map(|(a, b)| {
                    [a, b].map(|i| {
                        let v = world.motion(i).unwrap().linvel;
                        v.iter().map(|c| c * c).sum::<f32>().sqrt()
                    })
                });
                println!(
                    "  step {step}: shard {:.4} m pair {:?} at {pair_speeds:?} m/s, awake {}, fastest {fastest:?}",
                    o.shard,
                    o.deepest_pair,
                    world.body_count() - world.sleeping_count()
                );
            }
            if step > 30 * strikes + 1 && world.sleeping_count() == world.body_count() {
                all_asleep_at = Some(step);
                break;
            }
        }
        let o = world.overlaps();
        runs += 1;
        overlapping += usize::from(o.shard > 1e-3);
        settled +=
            usize::from(all_asleep_at.is_some_and(|at| at <= last_landing(&landed) + 5 * 60));
        worst.shard = worst.shard.max(o.shard);
        worst.floor = worst.floor.max(o.floor);
        worst.wall = worst.wall.max(o.wall);
        worst.frame = worst.frame.max(o.frame);
        worst.held = worst.held.max(o.held);
        let last_land = last_landing(&landed);
        ms.sort_by(f64::total_cmp);
        all_ms.extend_from_slice(&ms);
        println!(
            "{v} m/s seed {seed} {glass:?} x{strikes}: {} bodies ({falling}), {} asleep, asleep at {:?} s, last landing {:.2} s, deepest under floor during fall {:.4} m; at rest: shard {:.4} floor {:.4} wall {:.4} frame {:.4} held {:.4} (pair {:?}); step median {:.2} p90 {:.2} max {:.1} ms",
            world.body_count(),
            world.sleeping_count(),
            all_asleep_at.map(|s| s as f64 / 60.0),
            last_land as f64 / 60.0,
            -lowest.max(-1.0),
            o.shard,
            o.floor,
            o.wall,
            o.frame,
            o.held,
            o.deepest_pair,
            ms[ms.len() / 2],
            ms[ms.len() * 9 / 10],
            ms[ms.len() - 1],
        );
    }
    println!(
        "{runs} breaks: {overlapping} with shards overlapping > 1 mm at rest, {settled} all asleep within 5 s of the last landing; worst at rest: shard {:.4} floor {:.4} wall {:.4} frame {:.4} held {:.4} m",
        worst.shard, worst.floor, worst.wall, worst.frame, worst.held
    );
}

/// The step at which the last body landed (0 if none has).
fn last_landing(landed: &[Option<usize>]) -> usize {
    landed.iter().flatten().max().copied().unwrap_or(0)
}
