//! Drops a diced tempered pane and prints how its clusters fall, break and
//! pile up: `cargo run --release -p splitter-sim --example dice_probe [velocity seed seconds]`.
use splitter::{Fracture, Glass, Model, Pane, Strike};
use splitter_sim::World;
use std::time::Instant;

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let velocity = args.first().copied().unwrap_or(100.0);
    let seed = args.get(1).copied().unwrap_or(1.0) as u64;
    let seconds = args.get(2).copied().unwrap_or(6.0);
    let side = args.get(3).copied().unwrap_or(1.4);
    let mut pane = Pane::new(side, side, 0.006);
    pane.glass = Glass::Tempered;
    let strike = Strike::new(pane.center(), velocity, seed);
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    fracture.strike(&strike).unwrap();
    let mut world = World::new(&pane).unwrap();
    let t = Instant::now();
    let n = world.struck(&mut fracture, &strike);
    println!(
        "{n} dice in {} clusters ({:?})",
        world.cluster_count(),
        t.elapsed()
    );
    let mut ms = Vec::new();
    let steps = (seconds * 60.0) as usize;
    for i in 1..=steps {
        let t = Instant::now();
        world.step();
        ms.push(t.elapsed().as_secs_f64() * 1e3);
        if i % 30 == 0 {
            let mut w: Vec<f64> = ms[i - 30..].to_vec();
            w.sort_by(f64::total_cmp);
            println!(
                "t={:.1}s clusters {} breaks {} asleep {} step median {:.2} ms max {:.2}",
                i as f64 / 60.0,
                world.cluster_count(),
                world.cluster_breaks(),
                world.clusters_sleeping(),
                w[15],
                w[29]
            );
        }
    }
    let floor = world.room().inner_min[1];
    let t = pane.thickness;
    let (mut lowest, mut highest, mut raised) = (f64::INFINITY, f64::NEG_INFINITY, 0);
    let (mut x0, mut x1, mut z0, mut z1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for i in 0..world.dice_count() {
        let (lo, hi) = world.die_extent(i).unwrap();
        lowest = lowest.min(lo[1] - floor);
        highest = highest.max(hi[1] - floor);
        if lo[1] - floor > t {
            raised += 1;
        }
        x0 = x0.min(lo[0]);
        x1 = x1.max(hi[0]);
        z0 = z0.min(lo[2]);
        z1 = z1.max(hi[2]);
    }
    let mut under = 0;
    let mut speeds = Vec::new();
    for i in 0..world.dice_count() {
        let (lo, _) = world.die_extent(i).unwrap();
        if lo[1] - floor < -1e-3 {
            under += 1;
            if lo[1] - floor < -5e-3 {
                let m = world.die_motion(i).unwrap();
                println!(
                    "under die {i} depth {:.4} at x {:.2} z {:.2} rot {:?} v {:?} sleeping {}",
                    lo[1] - floor,
                    lo[0],
                    lo[2],
                    m.rotation,
                    m.linvel,
                    m.sleeping
                );
            }
        }
        let m = world.die_motion(i).unwrap();
        if !m.sleeping {
            speeds.push((
                m.linvel.iter().map(|v| v * v).sum::<f32>().sqrt(),
                m.angvel.iter().map(|v| v * v).sum::<f32>().sqrt(),
            ));
        }
    }
    speeds.sort_by(|a, b| a.0.total_cmp(&b.0));
    let k = speeds.len();
    if k > 0 {
        println!("dice under floor-1mm {under}; awake dice {k}, linvel median {:.3} p90 {:.3} max {:.3}; angvel max {:.2}", speeds[k/2].0, speeds[k*9/10].0, speeds[k-1].0, speeds.iter().map(|s| s.1).fold(0.0, f32::max));
    }
    let sizes = world.cluster_sizes();
    let singles = sizes.iter().filter(|&&s| s == 1).count();
    println!("lowest {:.4} m highest {:.4} m above floor; {raised} dice lie above one thickness; footprint x {x0:.2}..{x1:.2} z {z0:.2}..{z1:.2}; singles {singles}, largest {}", lowest, highest, sizes.iter().max().unwrap());
    let floor_z = world.room().pane_origin;
    println!("pane origin {:?}", floor_z);
}
